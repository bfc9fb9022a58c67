#!/usr/bin/env bash
# Times `spiralcool run PART` (default helmet) end to end: wall time and peak memory of each of N runs
# (default 3) by /usr/bin/time, then the stage timings of the last run's report.json.
#   bash tests/bench/time_run.sh [PART] [N]     (build first: cmake --build build)
set -euo pipefail
cd "$(dirname "$0")/../.."
part=${1:-helmet}
n=${2:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in $(seq "$n"); do
  # Exit 1 (written, a check failed) is a result like any other here.
  status=0
  /usr/bin/time -f "run $i: %e s wall, %M KB peak RSS" "${SPIRALCOOL:-build/spiralcool}" run "$part" \
    --out "$tmp/out" --quiet 2>"$tmp/err" || status=$?
  grep -v "^spiralcool: check" "$tmp/err" >&2 || true
  [ "$status" -le 1 ] || exit "$status"
done
python3 - "$tmp/out/report.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["timing_ms"]
for k in sorted(t, key=lambda k: (k == "total", k)):
    print(f"  {k:28s} {t[k]:9.1f} ms")
axes = sum(t[k] for k in ("read_part", "design_rules", "offset", "mold_halves", "surfaces") if k in t)
print(f"  {'up to the axes':28s} {axes:9.1f} ms")
PY
