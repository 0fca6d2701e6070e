#!/usr/bin/env bash
# The coupled paper case (cases/paper/coupled_implicit.yaml: 360 km/h, 480 m tunnel, slab track,
# implicit IQN-ILS, the three real nodes) against the train length: N cars (head, N-2 middle
# cars, tail; the middle cars take the paper case's middle-car length and load coefficients) for
# S simulated seconds, on the reference path (coupling.accept_on_loads false, linear predictor:
# the case's setting before issue #16's fast path) and as the case is written (accept_on_loads
# with the quadratic predictor; docs/performance.md §3). Prints per N: states are not known here, so the table gives the coupler's time-loop wall
# per simulated second (sum of iterations.csv wall_step_s / S), its per-car value, the mean
# sub-iterations and unconverged steps, and the per-step fluid and dynamics ms. Target (issue
# #16): growth with the train length no worse than linear.
#
#   train_length_bench.sh [--cars "3 8 16"] [--seconds S]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
cars_list="3 8 16"
seconds=1.5
while [ $# -gt 0 ]; do
  case "$1" in
    --cars) cars_list="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    *) echo "train_length_bench.sh: unknown option '$1' (allowed: --cars LIST, --seconds S)" >&2; exit 2 ;;
  esac
done
for n in $cars_list; do
  case "$n" in ''|*[!0-9]*|0|1) echo "train_length_bench.sh: --cars entries must be whole numbers >= 2 (got '$n')" >&2; exit 2 ;; esac
done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The N-car case: the coupled paper case with its car list and their load coefficients replaced.
make_case() {
  /usr/bin/python3 - "$repo/cases/paper" "$1" "$seconds" "$tmp/cars$1.yaml" <<'PY'
import sys, yaml
paper, n, seconds, out = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
base = yaml.safe_load(open(f"{paper}/base.yaml"))
cars = base["train"]["cars"]
loads = base["fluid"]["loads"]["cars"]
head, middle, tail = (cars[0], loads[0]), (cars[1], loads[1]), (cars[-1], loads[-1])
train, coeffs = [dict(head[0])], [dict(head[1])]
for i in range(1, n - 1):
    train.append(dict(middle[0], name=f"middle{i}"))
    coeffs.append(dict(middle[1], name=f"middle{i}"))
train.append(dict(tail[0]))
coeffs.append(dict(tail[1]))
doc = {"extends": f"{paper}/coupled_implicit.yaml", "train": {"cars": train},
       "fluid": {"loads": {"cars": coeffs}}, "run": {"t_end_s": seconds}}
yaml.safe_dump(doc, open(out, "w"), sort_keys=False)
PY
  echo "$tmp/cars$1.yaml"
}

for n in $cars_list; do
  f="$(make_case "$n")"
  for path in reference case; do
    extra=()
    [ "$path" = reference ] && extra=(--set coupling.accept_on_loads=false --set coupling.predictor=linear)
    RAILCOSIM_BIN="${RAILCOSIM_BIN:-$repo/build/bin}" "$repo/launch_scripts/run_case.sh" "$f" \
      --quiet --domain $(( 150 + RANDOM % 80 )) --output "$tmp/out-$n-$path" ${extra[@]+"${extra[@]}"} \
      >"$tmp/$n-$path.log" 2>&1 || { echo "train_length_bench.sh: $n cars ($path) failed:" >&2;
                                     tail -5 "$tmp/$n-$path.log" >&2; exit 1; }
  done
done

/usr/bin/python3 - "$tmp" "$seconds" $cars_list <<'PY'
import csv, sys
tmp, seconds, cars = sys.argv[1], float(sys.argv[2]), [int(c) for c in sys.argv[3:]]
print("| cars | path | wall s per simulated s | per car | mean sub-it. | unconverged | fluid ms/step | dynamics ms/step |")
print("|---|---|---|---|---|---|---|---|")
for n in cars:
    for path in ("reference", "case"):
        rows = list(csv.DictReader(open(f"{tmp}/out-{n}-{path}/iterations.csv")))[1:]
        wall = sum(float(r["wall_step_s"]) for r in rows) / seconds
        it = sum(int(r["iterations"]) for r in rows) / len(rows)
        unconv = sum(1 for r in rows if r["converged"] != "1")
        fl = sum(float(r["wall_fluid_s"]) for r in rows) / len(rows) * 1e3
        dy = sum(float(r["wall_dynamics_s"]) for r in rows) / len(rows) * 1e3
        print(f"| {n} | {path} | {wall:.3f} | {wall / n:.3f} | {it:.2f} | {unconv} | {fl:.3f} | {dy:.3f} |")
print(f"{seconds} s simulated per run; the wall is the coupler's time loop (start-up excluded)")
PY
