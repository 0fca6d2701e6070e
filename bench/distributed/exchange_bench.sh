#!/usr/bin/env bash
# Per-sub-iteration exchange time of the coupler with its two solver nodes, on one host (shared
# memory) and across network namespaces (UDP through veth links and a bridge; optionally with
# packet loss): the verification pair (cases/verification/added_mass_implicit.yaml), whose nodes
# compute almost nothing, so the coupler's wait per sub-iteration (residuals.csv wall_fluid_s +
# wall_dynamics_s) is the exchange time: applied sample out, answer back, for each solver.
#
#   bench/distributed/exchange_bench.sh [--t-end S] [--loss PERCENT]...   (default 0.4 s, loss 5)
#
# Prints a table: configuration, sub-iterations, median / p99 / max in ms of the exchange per
# sub-iteration (both solvers) and the fluid and dynamics legs alone. Namespace rows need root
# (skipped with the reason otherwise). Uses RAILCOSIM_BIN (default build/bin).
set -u -o pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
export RAILCOSIM_BIN="${RAILCOSIM_BIN:-$repo/build/bin}"
t_end=0.4
losses=()
while [ $# -gt 0 ]; do
  case "$1" in
    --t-end) [ $# -ge 2 ] || { echo "exchange_bench.sh: --t-end needs seconds" >&2; exit 2; }; t_end="$2"; shift 2 ;;
    --loss) [ $# -ge 2 ] || { echo "exchange_bench.sh: --loss needs a percentage" >&2; exit 2; }; losses+=("$2"); shift 2 ;;
    *) echo "exchange_bench.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ ${#losses[@]} -gt 0 ] || losses=(5)
case_file="$repo/cases/verification/added_mass_implicit.yaml"
tmp="$(mktemp -d /tmp/railcosim-bench-dist-XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM

# median, p99, max (ms) of one expression over residuals.csv rows.
stats() {  # folder, awk expression over columns f (wall_fluid_s) and d (wall_dynamics_s)
  awk -F, -v expr="$2" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { f = $col["wall_fluid_s"]; d = $col["wall_dynamics_s"];
      v = (expr == "both") ? f + d : (expr == "fluid") ? f : d; print v * 1000 }' "$1/residuals.csv" |
    sort -g | awk '{ a[NR] = $1 } END { if (NR == 0) { print "-", "-", "-"; exit }
      m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2;
      k = int(0.99 * NR + 0.999999); if (k < 1) k = 1; if (k > NR) k = NR;
      printf "%.3f %.3f %.3f\n", m, a[k], a[NR] }'
}
row() {  # label, folder
  local n both fl dy
  n=$(( $(wc -l < "$2/residuals.csv") - 1 ))
  read -r b50 b99 bmax <<<"$(stats "$2" both)"
  read -r f50 f99 _ <<<"$(stats "$2" fluid)"
  read -r d50 d99 _ <<<"$(stats "$2" dynamics)"
  printf "%-34s %7d %9s %9s %9s   %8s %8s   %8s %8s\n" "$1" "$n" "$b50" "$b99" "$bmax" "$f50" "$f99" "$d50" "$d99"
}

header() {
  printf "%-34s %7s %9s %9s %9s   %8s %8s   %8s %8s\n" "configuration" "subits" "median" "p99" "max" \
    "fluid50" "fluid99" "dyn50" "dyn99"
  printf "%-34s %7s %9s %9s %9s   %8s %8s   %8s %8s\n" "" "" "[ms]" "[ms]" "[ms]" "[ms]" "[ms]" "[ms]" "[ms]"
}

echo "exchange time per sub-iteration, verification case, t_end $t_end s (dt 0.002 s), $(nproc) CPUs"
header
"$repo/launch_scripts/run_case.sh" "$case_file" --quiet --domain $(( 1 + RANDOM % 200 )) \
  --set "run.t_end_s=$t_end" --output "$tmp/shm" --timeout 300 >"$tmp/shm.out" 2>&1 \
  && row "one host, shared memory" "$tmp/shm" || { cat "$tmp/shm.out"; exit 1; }
"$repo/launch_scripts/run_case.sh" "$case_file" --quiet --domain $(( 1 + RANDOM % 200 )) \
  --transport udp --set "run.t_end_s=$t_end" --output "$tmp/udp1" --timeout 300 >"$tmp/udp1.out" 2>&1 \
  && row "one host, UDP loopback" "$tmp/udp1" || { cat "$tmp/udp1.out"; exit 1; }
run_ns() {  # label, folder, options
  local label="$1" out="$2"; shift 2
  "$repo/launch_scripts/run_distributed.sh" "$case_file" "$@" --set "run.t_end_s=$t_end" \
    --output "$out" --timeout 300 >"$out.out" 2>&1
  local st=$?
  if [ $st -eq 77 ]; then printf "%-34s %s\n" "$label" "skipped: $(sed -n 's/.*SKIP: //p' "$out.out")"
  elif [ $st -ne 0 ]; then printf "%-34s %s\n" "$label" "failed (exit $st)"; cat "$out.out"
  else row "$label" "$out"; fi
}
# run_distributed.sh runs with DDS-Security unless told --insecure; the Discovery Server has no
# identity, so that row is plain DDS.
run_ns "namespaces, UDP, multicast, secure" "$tmp/ns-mc" --discovery multicast
run_ns "namespaces, UDP, Discovery Server" "$tmp/ns-ds" --discovery server --insecure
for l in "${losses[@]}"; do
  run_ns "namespaces, UDP, $l % loss, secure" "$tmp/ns-loss$l" --discovery multicast --loss "$l"
done
