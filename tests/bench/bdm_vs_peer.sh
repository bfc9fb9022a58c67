#!/usr/bin/env bash
# SpiralCool's `bdm` side by side with the CGAL-based reference (../shared/tools/peer-bdm, its
# `refined` k = 3 method, the paper's), in one run: whole processes (read the file, build, Dijkstra,
# write the CSV) on open hemispheres of about 20k, 80k and 300k triangles, the start-up alone, and
# the error of each against the exact distance: the hemisphere's analytic R (pi/2 - theta), and
# peer-bdm's `exact` (CGAL's polyhedral geodesics) on a real open mesh, the helmet's cavity working
# surface as `run` writes it.
#
#   bash tests/bench/bdm_vs_peer.sh [BUILD_DIR] [REPEATS]
#
# Times are the fastest of REPEATS (3) runs, peak memory that run's maximum resident set. Builds
# peer-bdm into BUILD_DIR/peer-bdm when it is not there (needs libcgal-dev).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
reps=${2:-3}
tool="$build/spiralcool"
peer_src=../shared/tools/peer-bdm
peer="$build/peer-bdm/peer_bdm"
if [ ! -x "$peer" ]; then
  cmake -S "$peer_src" -B "$build/peer-bdm" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build/peer-bdm" -j"$(nproc)" >/dev/null
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# best_of CMD...: "seconds peak_MB" of the fastest of $reps runs.
best_of() {
  local best="" line
  for _ in $(seq "$reps"); do
    /usr/bin/time -f "%e %M" -o "$tmp/time" "$@" >/dev/null 2>"$tmp/stderr" || {
      cat "$tmp/stderr" >&2
      return 1
    }
    line=$(tail -1 "$tmp/time")
    if [ -z "$best" ] || awk -v a="${line% *}" -v b="${best% *}" 'BEGIN{exit !(a<b)}'; then best=$line; fi
  done
  awk -v t="${best% *}" -v m="${best#* }" 'BEGIN{printf "%.3f %.0f", t, m/1024}'
}

echo "## Start-up"
echo
echo "| command | time | peak memory |"
echo "|---|---|---|"
read -r t m <<<"$(best_of "$tool" --version)"
echo "| \`spiralcool --version\` | ${t} s | ${m} MB |"
read -r t m <<<"$(best_of "$tool" bdm --help)"
echo "| \`spiralcool bdm --help\` | ${t} s | ${m} MB |"
echo
echo "## Whole-process \`bdm\` (k = 3) on open hemispheres, R = 100 mm"
echo
echo "| triangles | spiralcool bdm | peak | peer-bdm refined | peak | ratio | spiralcool error: mean / max (mm) | peer error: mean / max (mm) |"
echo "|---|---|---|---|---|---|---|---|"
for rings in 58 116 224; do
  obj="$tmp/hemi$rings.obj"
  python3 tests/bench/hemisphere_obj.py "$rings" "$obj"
  tris=$((6 * rings * rings))
  read -r ts ms <<<"$(best_of "$tool" bdm "$obj" --out "$tmp/sc.csv" -q)"
  read -r tp mp <<<"$(best_of "$peer" "$obj" "$tmp/peer.csv" --methods refined)"
  errs=$(python3 - "$tmp/sc.csv" "$tmp/peer.csv" <<'EOF'
import csv, math, sys
def err(path, col):
    s = m = 0.0
    n = 0
    for r in csv.DictReader(open(path)):
        x, y, z = float(r["x"]), float(r["y"]), float(r["z"])
        exact = 100.0 * (math.pi / 2 - math.acos(max(-1.0, min(1.0, z / math.sqrt(x*x + y*y + z*z)))))
        e = abs(float(r[col]) - exact)
        s += e; m = max(m, e); n += 1
    return "%.4f / %.4f" % (s / n, m)
print(err(sys.argv[1], "distance") + "|" + err(sys.argv[2], "refined3"))
EOF
)
  ratio=$(awk -v a="$ts" -v b="$tp" 'BEGIN{printf "%.2f", a/b}')
  echo "| $tris | ${ts} s | ${ms} MB | ${tp} s | ${mp} MB | ${ratio} | ${errs%|*} | ${errs#*|} |"
done
echo
echo "## Against the exact distance on a real open mesh: the helmet's cavity working surface"
echo
printf '[output]\nstep = false\ndrawings = false\nsuggest_tube = false\n' >"$tmp/no_cad.toml"
"$tool" run helmet --job "$tmp/no_cad.toml" --out "$tmp/helmet" -q || true  # exit 1: a check fails
python3 - "$tmp/helmet/working_surfaces.ply" "$tmp/cavity.obj" <<'EOF'
import struct, sys
data = open(sys.argv[1], "rb").read()
head, body = data.split(b"end_header\n", 1)
lines = head.decode().split("\n")
nv = nf = 0
vprops = []
for l in lines:
    t = l.split()
    if t[:2] == ["element", "vertex"]: nv = int(t[2]); cur = "v"
    elif t[:2] == ["element", "face"]: nf = int(t[2]); cur = "f"
    elif t and t[0] == "property" and cur == "v": vprops.append(t[1])
size = {"double": 8, "float": 4, "uchar": 1, "int": 4}
vrec = sum(size[p] for p in vprops)
pts = [struct.unpack_from("<3d", body, i * vrec) for i in range(nv)]
at = nv * vrec
faces = []
for _ in range(nf):
    n = body[at]; idx = struct.unpack_from("<%di" % n, body, at + 1); at += 1 + 4 * n
    surface, region = struct.unpack_from("<2i", body, at); at += 8
    if surface == 0: faces.append(idx)
used = sorted({i for f in faces for i in f})
new = {v: k for k, v in enumerate(used)}
with open(sys.argv[2], "w") as f:
    f.write("".join("v %.9g %.9g %.9g\n" % pts[v] for v in used))
    f.write("".join("f %d %d %d\n" % tuple(new[i] + 1 for i in t) for t in faces))
print(len(used), len(faces), file=sys.stderr)
EOF
"$tool" bdm "$tmp/cavity.obj" --out "$tmp/cav_sc.csv" -q
/usr/bin/time -f "%e s" -o "$tmp/exact_time" "$peer" "$tmp/cavity.obj" "$tmp/cav_peer.csv" --methods exact,refined >/dev/null 2>&1
python3 - "$tmp/cav_sc.csv" "$tmp/cav_peer.csv" "$(cat "$tmp/exact_time")" <<'EOF'
import csv, sys
sc = [float(r["distance"]) for r in csv.DictReader(open(sys.argv[1]))]
rows = list(csv.DictReader(open(sys.argv[2])))
ex = [float(r["exact"]) for r in rows]
pr = [float(r["refined3"]) for r in rows]
def rel(a):
    pairs = [(x, e) for x, e in zip(a, ex) if e > 1.0]
    errs = [abs(x - e) / e for x, e in pairs]
    return sum(errs) / len(errs), max(errs), sum(abs(x - e) for x, e in pairs) / len(pairs)
s, p = rel(sc), rel(pr)
print("%d vertices (%s for CGAL's exact geodesics); relative error where the exact distance is over 1 mm:\n" % (len(ex), sys.argv[3]))
print("| method | mean relative | max relative | mean absolute (mm) |")
print("|---|---|---|---|")
print("| spiralcool bdm (k = 3) | %.4f %% | %.3f %% | %.4f |" % (100 * s[0], 100 * s[1], s[2]))
print("| peer-bdm refined (k = 3) | %.4f %% | %.3f %% | %.4f |" % (100 * p[0], 100 * p[1], p[2]))
EOF
