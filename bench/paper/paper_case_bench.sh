#!/usr/bin/env bash
# Wall time of the full coupled paper case (cases/paper/coupled_implicit.yaml: 3 cars, 360 km/h,
# 480 m tunnel, 7562 steps of 1 ms, implicit IQN-ILS) with the three real nodes on this machine:
# the reference path (the serial scheme re-advancing the dynamics after the fluid's second answer,
# linear predictor: the paper case's setting before issue #16's fast path) and a candidate, run
# in turn A B A B ... in the same call so that the ratio is measured back to back on a shared
# machine. Prints each run's wall, the median walls and the median of the pairwise ratios, the
# mean sub-iterations per step and the unconverged steps. Target (issue #16): the case in 7.5 s or
# less on 2 cores, mean sub-iterations <= 2.2, 0 unconverged steps (docs/performance.md).
#
#   paper_case_bench.sh [CASE.yaml] [--pairs N] [--candidate case|parallel] [--set KEY=VALUE]...
#
# Candidates (docs/performance.md §3): case (default: the case as written, i.e.
# coupling.accept_on_loads with the quadratic predictor: one dynamics advance per step) or parallel
# (coupling.scheme=parallel with the linear predictor: fluid and dynamics in the same sub-iteration).
# One short run first fills the contact-table cache (docs/contact.md §3), so that no timed run
# builds the table.
#
# --set is passed to both paths (e.g. --set dynamics.track.model=rigid, --set run.t_end_s=1.5).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
case_file="$repo/cases/paper/coupled_implicit.yaml"
pairs=2
candidate=case
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --pairs) pairs="$2"; shift 2 ;;
    --candidate) candidate="$2"; shift 2 ;;
    --set) sets+=("--set" "$2"); shift 2 ;;
    -*) echo "paper_case_bench.sh: unknown option '$1'" >&2; exit 2 ;;
    *) case_file="$1"; shift ;;
  esac
done
reference_sets=(--set coupling.accept_on_loads=false --set coupling.predictor=linear)
case "$candidate" in
  case) candidate_sets=() ;;
  parallel) candidate_sets=(--set coupling.scheme=parallel --set coupling.predictor=linear) ;;
  *) echo "paper_case_bench.sh: --candidate must be case or parallel, got '$candidate'" >&2
     exit 2 ;;
esac
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# run_one NAME INDEX [extra --set ...]: one run of the case; writes its wall to NAME-INDEX/wall.
run_one() {
  local name="$1" index="$2"
  shift 2
  local out="$tmp/$name-$index"
  local start end
  start=$(date +%s.%N)
  RAILCOSIM_BIN="${RAILCOSIM_BIN:-$repo/build/bin}" "$repo/launch_scripts/run_case.sh" "$case_file" \
    --quiet --domain $(( 150 + RANDOM % 80 )) --output "$out" ${sets[@]+"${sets[@]}"} "$@" \
    >"$tmp/$name-$index.log" 2>&1 || { echo "paper_case_bench.sh: $name run $index failed:" >&2;
                                       tail -5 "$tmp/$name-$index.log" >&2; exit 1; }
  end=$(date +%s.%N)
  echo "$start $end" >"$out/wall"
}

run_one warmup 0 --set run.t_end_s=0.01
for i in $(seq 1 "$pairs"); do
  run_one default "$i" "${reference_sets[@]}"
  run_one fast "$i" ${candidate_sets[@]+"${candidate_sets[@]}"}
done

/usr/bin/python3 - "$tmp" "$pairs" "$candidate" <<'PY'
import csv, json, statistics, sys
tmp, pairs, candidate = sys.argv[1], int(sys.argv[2]), sys.argv[3]
target = 7.5

def read(name, i):
    d = f"{tmp}/{name}-{i}"
    a, b = (float(x) for x in open(f"{d}/wall").read().split())
    run = json.load(open(f"{d}/run.json"))
    rows = list(csv.DictReader(open(f"{d}/iterations.csv")))
    n = len(rows)
    mean = lambda c: sum(float(r[c]) for r in rows) / n * 1e3
    return {"wall": b - a, "steps": run["steps_accepted"], "iters": run["mean_iterations"],
            "unconverged": sum(1 for r in rows if r["converged"] != "1"),
            "case": run["case_file"].split("/")[-1], "fluid": mean("wall_fluid_s"),
            "dyn": mean("wall_dynamics_s"), "coupler": mean("wall_coupler_s")}

runs = {k: [read(k, i) for i in range(1, pairs + 1)] for k in ("default", "fast")}
print(f"{'path':<26} {'steps':>6} {'mean sub-it.':>12} {'unconv.':>8} {'fluid ms':>9} "
      f"{'dyn. ms':>8} {'coupl. ms':>9} {'wall s (median)':>16} {'target s':>9}")
label = {"default": "reference (serial)", "fast": f"candidate ({candidate})"}
for k, rs in runs.items():
    r0 = rs[0]
    med = lambda f: statistics.median(r[f] for r in rs)
    print(f"{label[k]:<26} {r0['steps']:>6} {med('iters'):>12.2f} "
          f"{max(r['unconverged'] for r in rs):>8} {med('fluid'):>9.3f} {med('dyn'):>8.3f} "
          f"{med('coupler'):>9.3f} {med('wall'):>16.2f} {target if k == 'fast' else '':>9}")
ratios = [d["wall"] / f["wall"] for d, f in zip(runs["default"], runs["fast"])]
print(f"case {runs['default'][0]['case']}; walls reference " +
      " ".join(f"{r['wall']:.2f}" for r in runs["default"]) + " s, fast " +
      " ".join(f"{r['wall']:.2f}" for r in runs["fast"]) + " s")
print(f"ratio reference/candidate, pair by pair: " + " ".join(f"{x:.3f}" for x in ratios) +
      f"; median {statistics.median(ratios):.3f}")
print("per-step columns (fluid, dyn., coupl.) are medians of the runs' mean iterations.csv "
      "wall_fluid_s, wall_dynamics_s, wall_coupler_s; in the parallel scheme the dynamics column "
      "is the time after the fluid's answer, so the two overlap")
PY
