#!/usr/bin/env bash
# Issue 11: the sizing algorithms compared on one spec (default: the prototype's), each with the
# same analysis budget, on the same problem: the periodic cell's figures (no base calibration,
# no confirmation: what differs is the search alone). Prints, per algorithm, the best feasible
# objective, the analysis at which the run first came within 0.5 % of it and of the best of all
# algorithms, the starts' bests and the wall time.
#   bash bench/compare_sizing_algorithms.sh [SPEC] [ANALYSES] [ALGORITHMS...]
# needs ./build/zgear (Release). Not run by the tests (~7 min per algorithm on the prototype).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
spec=${1:-$here/designs/ztva-prototype-spec.yaml}
budget=${2:-150}
shift 2 || true
algorithms=("$@")
[ ${#algorithms[@]} -gt 0 ] || algorithms=(cobyla auglag_bobyqa isres direct)
work=$(mktemp -d /tmp/zgear-compare.XXXXXX)
spec_dir=$(cd "$(dirname "$spec")" && pwd)
for alg in "${algorithms[@]}"; do
  # The spec with its base made absolute and the search settings overridden.
  python3 - "$spec" "$spec_dir" "$alg" "$budget" > "$work/$alg.yaml" <<'PY'
import sys, re
spec, spec_dir, alg, budget = sys.argv[1:]
out, in_search = [], False
for line in open(spec):
    if re.match(r'^base:\s*', line):
        base = line.split(':', 1)[1].split('#')[0].strip()
        line = f"base: {base if base.startswith('/') else spec_dir + '/' + base}\n"
    if re.match(r'^search:', line):
        in_search = True
        out.append(line)
        out.append(f"  algorithm: {alg}\n  max_evaluations: {budget}\n  max_time_s: 100000\n"
                   "  confirm: false\n  calibrate_at_base: false\n")
        continue
    if in_search and re.match(r'^\s+(algorithm|max_evaluations|max_time_s|confirm|calibrate_at_base):', line):
        continue
    if in_search and re.match(r'^\S', line):
        in_search = False
    out.append(line)
sys.stdout.write(''.join(out))
PY
  start=$(date +%s)
  "$here/build/zgear" --quiet optimize "$work/$alg.yaml" --out "$work/$alg" > "$work/$alg.log" 2>&1 || true
  echo "$alg $(( $(date +%s) - start ))" >> "$work/times.txt"
done
python3 - "$work" "${algorithms[@]}" <<'PY'
import csv, json, sys
work, algs = sys.argv[1], sys.argv[2:]
runs = {}
for a in algs:
    try:
        rows = list(csv.DictReader(open(f"{work}/{a}/history.csv")))
        rep = json.load(open(f"{work}/{a}/report.json"))
    except OSError:
        print(f"{a}: no result (see {work}/{a}.log)"); continue
    key = next(k for k in rows[0] if k.startswith('best_feasible_objective'))
    best = [float(r[key]) if r[key] else None for r in rows]
    runs[a] = (rows, best, rep)
secs = dict(l.split() for l in open(f"{work}/times.txt"))
finals = [b[-1] for _, b, _ in runs.values() if b and b[-1] is not None]
overall = min(finals) if finals else None
print(f"spec: {json.load(open(f'{work}/{algs[0]}/report.json'))['spec'] if runs else '?'}; work dir {work}")
print("| algorithm | analyses | best feasible | within 0.5 % of its best at | within 0.5 % of the best of all at | starts' bests | wall [s] |")
print("|---|---|---|---|---|---|---|")
for a, (rows, best, rep) in runs.items():
    fin = best[-1]
    def first_within(ref):
        if ref is None: return "-"
        for i, b in enumerate(best):
            if b is not None and b <= ref * 1.005: return str(i + 1)
        return "never"
    starts = ", ".join(f"{s['best_feasible']:.4g}" if s.get('best_feasible') is not None else "none" for s in rep.get('starts_detail', []))
    print(f"| {a} | {len(rows)} | {fin if fin is None else f'{fin:.4f}'} | {first_within(fin)} | {first_within(overall)} | {starts} | {secs.get(a, '?')} |")
PY
