#!/usr/bin/env bash
# Two builds' bench_analyze on the same designs, run alternately (A, B, A, B, ...), so that a
# change is measured against its base at the same hour: this 2-core machine's speed moves by
# up to three quarters between hours (twenty-eighth session: one binary read 9.0 s and 15.8 s
# on the prototype cell), far more than most changes are worth. Prints every run's wall time
# and, per build and design, the median and the least, with the positions, Newton steps and
# factorisations per position (deterministic: equal when only the speed differs) and the
# figures line, so that a change that moves a figure shows.
#   bash bench/ab_analyze.sh BUILD_A BUILD_B [ROUNDS (3)] [THREADS (2)] [DESIGN.yaml ...]
# BUILD_A/B: build directories (their bench/bench_analyze) or bench_analyze binaries; designs
# default to the prototype's cell (a copy of designs/ztva-prototype.yaml under another name,
# so that bench_analyze leaves its device out). Not run by the tests.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 2 ] || { sed -n '2,12p' "$0" >&2; exit 2; }
binary() { if [ -x "$1/bench/bench_analyze" ]; then echo "$1/bench/bench_analyze"; elif [ -x "$1" ]; then echo "$1"; else echo "no bench_analyze in or at '$1'" >&2; exit 2; fi; }
a=$(binary "$1"); b=$(binary "$2")
rounds=${3:-3}
threads=${4:-2}
shift $(( $# < 4 ? $# : 4 ))
work=$(mktemp -d /tmp/zgear-ab.XXXXXX)
trap 'rm -rf "$work"' EXIT
designs=("$@")
if [ ${#designs[@]} -eq 0 ]; then
  cp "$here/designs/ztva-prototype.yaml" "$work/prototype-cell.yaml"
  designs=("$work/prototype-cell.yaml")
fi
export OMP_THREAD_LIMIT=1 OMP_WAIT_POLICY=passive OPENBLAS_NUM_THREADS=1
for d in "${designs[@]}"; do
  name=$(basename "$d" .yaml)
  for r in $(seq 1 "$rounds"); do
    for side in A B; do
      bin=$a; [ $side = B ] && bin=$b
      out=$("$bin" - "$threads" "$d" 2>&1)
      row=$(echo "$out" | awk -v n="$name" 'index($1, n) == 1')
      [ -n "$row" ] || { echo "$side on $name: no result row" >&2; echo "$out" >&2; exit 1; }
      echo "$row" | awk -v s=$side -v r=$r '{print s, r, $12}' >> "$work/$name.times"
      echo "$row" | awk '{print "positions " $5 ", Newton/pos " $6 ", fac/pos " $7 ", solves " $8}' > "$work/$name.$side.counts"
      echo "$out" | grep -m1 'figures:' | sed 's/^ *//' > "$work/$name.$side.figures"
      echo "$name round $r $side: $(echo "$row" | awk '{print $12}') s"
    done
  done
  for side in A B; do
    med=$(awk -v s=$side '$1 == s {print $3}' "$work/$name.times" | sort -g | awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2), v[1]}')
    echo "$name $side: median / least $med s; $(cat "$work/$name.$side.counts")"
    echo "  $(cat "$work/$name.$side.figures")"
  done
done
