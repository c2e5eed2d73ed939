#!/usr/bin/env bash
# Meshes every polygon of data/ at about 1e4 and 1e5 quads (a = sqrt(area / N), the rule of
# gmsh-anchor.csv), checks every output with tests/tools/meshcheck.py, and prints a markdown
# table: our quality and time (median of REPEATS runs of the mesher's own "seconds.total",
# which like Gmsh's generate(2) figure excludes reading and writing files) next to Gmsh 4.8.4's
# figures for both of its settings.
#
# usage: bench/run_benchmarks.sh [BUILD_DIR] [OUT_DIR]
#   BUILD_DIR  a build with apps/quadra (default: build-perf, else build)
#   OUT_DIR    where meshes and stats go (default: a fresh temporary directory)
# environment: SIZES="10000 100000", REPEATS=3, POLYGONS="britain norway ..." (default: all),
#              GMSH_ANCHOR=/work/shared/data/polygons/gmsh-anchor.csv
# Exit status: 0 if every mesh passed meshcheck, 1 otherwise.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-}
if [[ -z "$BUILD" ]]; then
  if [[ -x "$ROOT/build-perf/apps/quadra" ]]; then BUILD=$ROOT/build-perf; else BUILD=$ROOT/build; fi
fi
QUADRA=$BUILD/apps/quadra
OUT=${2:-$(mktemp -d /tmp/quadra-bench.XXXXXX)}
SIZES=${SIZES:-"10000 100000"}
REPEATS=${REPEATS:-3}
ANCHOR=${GMSH_ANCHOR:-/work/shared/data/polygons/gmsh-anchor.csv}
PY=/usr/bin/python3
MESHCHECK=$ROOT/tests/tools/meshcheck.py
[[ -x "$QUADRA" ]] || { echo "run_benchmarks: no $QUADRA (build the quadra target)" >&2; exit 2; }
mkdir -p "$OUT"

if [[ -n "${POLYGONS:-}" ]]; then
  polys=()
  for p in $POLYGONS; do polys+=("$ROOT/data/$p.poly.txt"); done
else
  polys=("$ROOT"/data/*.poly.txt)
fi

# Element size for about N quads: a = sqrt(|area| / N), area of the outer ring minus holes.
size_for() {
  "$PY" - "$1" "$2" <<'EOF'
import math, sys
rings, cur = [], []
for raw in open(sys.argv[1]):
    line = raw.split("#", 1)[0].strip()
    if not line or line.lower() == "hole":
        if cur: rings.append(cur); cur = []
        continue
    x, y = line.replace(",", " ").split()[:2]
    cur.append((float(x), float(y)))
if cur: rings.append(cur)
def area(r): return 0.5 * sum(r[i][0] * r[(i + 1) % len(r)][1] - r[(i + 1) % len(r)][0] * r[i][1] for i in range(len(r)))
total = abs(area(rings[0])) - sum(abs(area(h)) for h in rings[1:])
print(repr(math.sqrt(total / float(sys.argv[2]))))
EOF
}

status=0
records=$OUT/records.txt
: >"$records"
for poly in "${polys[@]}"; do
  name=$(basename "$poly" .poly.txt)
  for n in $SIZES; do
    a=$(size_for "$poly" "$n")
    for r in $(seq 1 "$REPEATS"); do
      "$QUADRA" mesh "$poly" -a "$a" -o "$OUT/$name-$n.msh" --stats "$OUT/$name-$n-$r.json" >/dev/null
    done
    if "$PY" "$MESHCHECK" "$OUT/$name-$n.msh" "$poly" >"$OUT/$name-$n.check.txt" 2>&1; then
      verdict=valid
    else
      verdict="INVALID($?)"
      status=1
    fi
    echo "$name $n $a $verdict" >>"$records"
    echo "  $name N=$n a=$a: $verdict" >&2
  done
done

"$PY" - "$records" "$OUT" "$REPEATS" "$ANCHOR" <<'EOF'
import csv, json, statistics, sys
records, out, repeats, anchor = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
gmsh = {}
for row in csv.DictReader(open(anchor)):
    gmsh[(row["polygon"], row["gmsh_setting"], int(row["target_quads"]))] = row
FQ, SUB = "frontal-quad+blossom", "frontal-quad+blossom+subdivision(all-quad)"

def gcell(row):
    if row is None: return "–", None
    notes = []
    if int(row["triangles"]): notes.append(f"{row['triangles']} tri")
    if int(row["inverted"]): notes.append(f"{row['inverted']} inverted")
    note = f" **{', '.join(notes)}**" if notes else ""
    return (f"{int(row['quads'])} q, {float(row['sj_min']):.3f}/{float(row['sj_mean']):.3f}{note}, "
            f"{float(row['generate_seconds']):.3g} s"), float(row["generate_seconds"])

print("| polygon | N | quads | sj_min | sj_p01 | sj_mean | irregular | ours s (median of %d) "
      "| Gmsh frontal-quad+blossom: quads, sj min/mean, s | Gmsh +subdivision (all-quad): quads, "
      "sj min/mean, s | speed-up vs FQ+B / subdiv | meshcheck |" % repeats)
print("|---|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---|")
for line in open(records):
    name, n, a, verdict = line.split()
    stats = [json.load(open(f"{out}/{name}-{n}-{r}.json")) for r in range(1, repeats + 1)]
    s = stats[-1]
    t = statistics.median(x["seconds"]["total"] for x in stats)
    c1, t1 = gcell(gmsh.get((name, FQ, int(n))))
    c2, t2 = gcell(gmsh.get((name, SUB, int(n))))
    ratio = " / ".join((f"{g / t:.0f}×" if g / t >= 10 else f"{g / t:.1f}×") if g else "–"
                       for g in (t1, t2))
    print(f"| {name} | {int(n):.0e} | {s['quads']} | {s['sj_min']:.3f} | {s['sj_p01']:.3f} | "
          f"{s['sj_mean']:.3f} | {s['irregular_fraction']:.3f} | {t:.3f} | {c1} | {c2} | {ratio} | {verdict} |")

# Per-stage medians, for the profile section of docs/benchmarks.md.
print()
stages = None
tot = {}
for line in open(records):
    name, n, a, verdict = line.split()
    stats = [json.load(open(f"{out}/{name}-{n}-{r}.json")) for r in range(1, repeats + 1)]
    if stages is None: stages = [k for k in stats[0]["seconds"] if k != "total"]
    for k in stages + ["total"]:
        tot.setdefault((n, k), 0.0)
        tot[(n, k)] += statistics.median(x["seconds"][k] for x in stats)
for n in sorted({k[0] for k in tot}, key=int):
    print(f"Sum over polygons at N = {int(n):.0e}: " +
          ", ".join(f"{k} {tot[(n, k)]:.3f} s" for k in stages + ["total"]))
EOF
exit $status
