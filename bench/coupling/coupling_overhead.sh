#!/usr/bin/env bash
# Per-exchange time of the coupler with trivial physics (the added-mass verification nodes)
# beside a plain two-process DDS ping-pong of the same payload, all measured in this run, on
# shared memory and on UDP. One "exchange" is the coupler sending an applied sample and
# receiving the solver's answer (two per serial sub-iteration). Target: coupler <= 1.5x the
# ping-pong whose pong answers from its listener (the fastest plain round trip).
#
# Also printed, to show where the time goes: the ping-pong with the pong answering from its
# main thread (one thread hand-off more), and the coupler with the solver nodes answering from
# their main thread (--answer-on main) instead of the DDS listener thread (the default).
#
#   coupling_overhead.sh [--steps N (2000)] [--repeat R (3)]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
bin="${RAILCOSIM_BIN:-$repo/build/bin}"
steps=2000
repeat=3
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    *) echo "coupling_overhead.sh: unknown option '$1' (allowed: --steps N, --repeat R)" >&2; exit 2 ;;
  esac
done
[[ "$steps" =~ ^[0-9]+$ ]] && [ "$steps" -ge 10 ] || { echo "--steps: a whole number >= 10" >&2; exit 2; }
[[ "$repeat" =~ ^[0-9]+$ ]] && [ "$repeat" -ge 1 ] || { echo "--repeat: a whole number >= 1" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"; pkill -f "[r]ailcosim_pingpong --role pong --run-id bench-$$" 2>/dev/null || true' EXIT
domain=$(( 150 + RANDOM % 80 ))

pingpong() {  # transport, answer thread -> "median p99"
  local id="bench-$$-$1-$2-$RANDOM" pong out
  "$bin/railcosim_pingpong" --role pong --run-id "$id" --domain "$domain" --transport "$1" --answer "$2" &
  pong=$!
  out="$("$bin/railcosim_pingpong" --role ping --run-id "$id" --domain "$domain" --transport "$1" --count 5000 --bodies 3)"
  wait "$pong" || true
  echo "$out" | awk '{printf "%.1f %.1f\n", $1, $2}'
}
coupler() {  # transport, answer thread -> "median p99"
  local out="$tmp/$1-$2-$RANDOM"
  RAILCOSIM_BIN="$bin" "$repo/launch_scripts/run_case.sh" "$repo/cases/verification/added_mass_implicit.yaml" \
    --quiet --domain "$domain" --transport "$1" --output "$out" \
    --fluid "verification_fluid_node --answer-on $2" --dynamics "verification_structure_node --answer-on $2" \
    --set run.dt_s=0.001 --set "run.t_end_s=$(awk "BEGIN{print $steps*0.001}")" >/dev/null 2>&1 ||
    { echo "coupling_overhead.sh: the coupled run failed; logs in $out/logs" >&2; trap - EXIT; exit 1; }
  /usr/bin/python3 - "$out/residuals.csv" <<'PY'
import csv, sys
v = []
for r in csv.DictReader(open(sys.argv[1])):
    v += [float(r["wall_fluid_s"]) * 1e6, float(r["wall_dynamics_s"]) * 1e6]
v.sort()
print(f"{v[len(v)//2]:.1f} {v[len(v)*99//100]:.1f}")
PY
}

row() { printf "%-9s %-20s %-20s %-20s %-20s %s\n" "$@"; }
row "transport" "ping-pong [us]" "ping-pong, pong" "coupler [us]" "coupler, nodes" "ratio"
row "" "median / p99" "on main thread" "median / p99" "answer on main" "(median)"
declare -A all
for r in $(seq "$repeat"); do
  for transport in shm udp; do
    read -r pl_med pl_p99 < <(pingpong "$transport" listener)
    read -r pm_med pm_p99 < <(pingpong "$transport" main)
    read -r cl_med cl_p99 < <(coupler "$transport" listener)
    read -r cm_med cm_p99 < <(coupler "$transport" main)
    for v in pl_med pl_p99 pm_med pm_p99 cl_med cl_p99 cm_med cm_p99; do
      all[$transport.$v]+="${!v} "
    done
    row "$transport" "$pl_med / $pl_p99" "$pm_med / $pm_p99" "$cl_med / $cl_p99" "$cm_med / $cm_p99" \
      "$(awk "BEGIN{printf \"%.2f\", $cl_med/$pl_med}")"
  done
done
if [ "$repeat" -gt 1 ]; then  # the median of each column over the repeats
  med() { tr ' ' '\n' <<<"${all[$1]}" | sed '/^$/d' | sort -g | awk '{v[NR]=$1} END{printf "%.1f", (NR%2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
  for transport in shm udp; do
    row "$transport*" "$(med $transport.pl_med) / $(med $transport.pl_p99)" \
      "$(med $transport.pm_med) / $(med $transport.pm_p99)" \
      "$(med $transport.cl_med) / $(med $transport.cl_p99)" \
      "$(med $transport.cm_med) / $(med $transport.cm_p99)" \
      "$(awk "BEGIN{printf \"%.2f\", $(med $transport.cl_med)/$(med $transport.pl_med)}")"
  done
  echo "*: median over the $repeat repeats"
fi
echo "target: coupler median <= 1.5 x ping-pong median (pong answering from its listener)"
