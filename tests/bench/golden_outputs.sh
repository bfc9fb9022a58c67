#!/usr/bin/env bash
# Writes the outputs of the four reference commands into DIR, with report.json's timing fields
# removed, so that two builds can be compared byte for byte (a refactoring must not change them):
#   bash tests/bench/golden_outputs.sh DIR            (build first: cmake --build build)
#   diff -r DIR_BEFORE DIR_AFTER
# The commands: run helmet, run phone-cover, spiral dome, bend on a 3-turn helix (radius 60, pitch 20),
# and run helmet with the rotary-draw bender.
set -euo pipefail
cd "$(dirname "$0")/../.."
dest=$(realpath -m "${1:?usage: golden_outputs.sh DIR}")
exe=$(realpath "${SPIRALCOOL:-build/spiralcool}")
rm -rf "$dest"
mkdir -p "$dest"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/helix.csv" <<'PY'
import math, sys
R, c = 60.0, 20 / (2 * math.pi)
speed = math.hypot(R, c)
with open(sys.argv[1], "w") as f:
    f.write("channel,point,x,y,z\n")
    k, s = 0, 0.0
    while s <= 3 * 2 * math.pi * speed:
        t = s / speed
        f.write("h,%d,%.12g,%.12g,%.12g\n" % (k, R * math.cos(t), R * math.sin(t), c * t))
        k += 1
        s += 1.0
PY
printf '[bender]\nprocess = "rotary-draw"\n' >"$tmp/rotary.toml"
runs=(
  "run-helmet|run helmet"
  "run-phone-cover|run phone-cover"
  "spiral-dome|spiral dome --pitch 20"
  "bend-helix|bend $tmp/helix.csv --od 12"
  "run-helmet-rotary|run helmet --job $tmp/rotary.toml"
)
for entry in "${runs[@]}"; do
  name=${entry%%|*}
  cmd=${entry#*|}
  status=0
  # Not --quiet: the warnings and failed-check lines on stderr are compared too (progress lines
  # appear only on a terminal).
  (cd "$tmp" && $exe $cmd --out "$tmp/$name" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr") || status=$?
  mkdir -p "$dest/$name"
  echo "$status" >"$dest/$name/exit_status"
  cp "$tmp/$name.stdout" "$dest/$name/stdout"
  sed "s|$tmp|TMP|g" "$tmp/$name.stderr" >"$dest/$name/stderr"
  if [ -d "$tmp/$name" ]; then
    cp -r "$tmp/$name/." "$dest/$name/files/"
    if [ -f "$dest/$name/files/report.json" ]; then
      python3 - "$dest/$name/files/report.json" "$tmp" <<'PY'
import json, sys
path, tmp = sys.argv[1], sys.argv[2]
r = json.load(open(path))
r.pop("timing_ms", None)
def scrub(v):
    if isinstance(v, dict):
        return {k: scrub(x) for k, x in v.items()}
    if isinstance(v, list):
        return [scrub(x) for x in v]
    if isinstance(v, str):
        return v.replace(tmp, "TMP")
    return v
json.dump(scrub(r), open(path, "w"), indent=1, sort_keys=True)
PY
    fi
  fi
  echo "$name: exit $status"
done
