#!/usr/bin/env bash
# The layout of every embedded part as pictures: runs `spiralcool run PART` (default job) and
# renders its maps (maps/<surface>.svg: top and side view, boundary distance, regions, channels,
# standoff) to PNG in docs/images/layouts/, and the helmet's drawings to docs/images/drawings/.
# Needs rsvg-convert (Debian librsvg2-bin).
#   tests/bench/layout_pictures.sh [BUILD_DIR] [PART ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
shift || true
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(helmet phone-cover box filleted-box ribbed-box cup blob holed-plate)
out=docs/images/layouts
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for part in "${parts[@]}"; do
  set +e
  "$build/spiralcool" run "$part" --out "$work/$part" --quiet
  status=$?
  set -e
  [ $status -le 1 ] || { echo "$part: exit $status" >&2; exit 1; }
  for svg in "$work/$part"/maps/*.svg; do
    name=$(basename "$svg" .svg)
    rsvg-convert -w 1400 "$svg" -o "$out/$part-$name.png"
    echo "$out/$part-$name.png"
  done
done
# The helmet's shop drawing of its core tube and its core overview, for docs/drawings.md and
# docs/guide.md.
if [ -d "$work/helmet/drawings" ]; then
  mkdir -p docs/images/drawings
  for name in core-1 core-1-2 core; do
    rsvg-convert -w 1800 "$work/helmet/drawings/$name.svg" -o "docs/images/drawings/helmet-$name.png"
    echo "docs/images/drawings/helmet-$name.png"
  done
fi
