#!/usr/bin/env bash
# Runs one case with the coupler, the fluid node and the dynamics node on three "hosts": three
# network namespaces of their own, each joined by a veth link to a bridge in a fourth namespace
# (the host's own interfaces are never touched), every node over UDP (no shared memory).
#
#   run_distributed.sh CASE.yaml [--discovery multicast|server] [--loss PERCENT] [--output DIR]
#                      [--dynamics "CMD ..."] [--fluid "CMD ..."] [--set KEY=VALUE]...
#                      [--domain N] [--timeout SECONDS] [--quiet] [--security DIR | --insecure]
#                      [--probe "CMD ..."]
#   run_distributed.sh --restart RESULTS_DIR [--from-step N] [--set run.t_end_s=T] [options]
#
#   --restart DIR          continue a run from a checkpoint (docs/restart.md), as run_case.sh
#                          --restart; each node keeps its state files on its own "host": the
#                          folder DIR/hosts/<fluid|dyn>/checkpoints (RAILCOSIM_CHECKPOINT_DIR)
#
#   --discovery multicast  (default) --transport udp, SPDP multicast discovery across the bridge
#   --discovery server     --transport ds, a fast-discovery-server in the coupler's namespace
#   --loss PERCENT         drop that share of the UDP packets arriving in each node namespace
#                          (nftables, numgen random), 0..50
#   --security DIR         DDS-Security files of make_security.sh; default: a fresh folder made
#                          for this run (removed after it); --insecure: plain DDS
#   --probe "CMD"          run CMD in a fourth namespace (10.77.0.4, no credentials) during the
#                          run, with RAILCOSIM_DOMAIN/RUN_ID/TRANSPORT set; output in logs/probe.log
# Namespaces rcs-<pid>-<rand>-{br,coup,fluid,dyn}, addresses 10.77.0.1 (coupler), .2 (fluid),
# .3 (dynamics) on their veths. Everything is removed on exit, failure or interrupt. Exit status:
# the coupler's (0 finished, 1 aborted, 2 bad case/options, 74 results not writable, 124
# --timeout), 77 when this machine cannot create network namespaces (not root, no `ip netns`,
# no nft for --loss): the reason is printed. Nodes, results as in run_case.sh (docs/distributed.md).
set -u -o pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
orig_args=("$@")
repo="$(cd "$here/.." && pwd)"
bin_dir="${RAILCOSIM_BIN:-$repo/build/bin}"

usage() { sed -n '2,28p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die() { echo "run_distributed.sh: error: $*" >&2; exit 2; }
skip() { echo "run_distributed.sh: SKIP: $*" >&2; exit 77; }
# The options run_distributed.sh shares with run_case.sh, and resolve().
# shellcheck source=lib/options.sh
source "$here/lib/options.sh"

case_file=""
output=""
discovery="multicast"
loss=0
domain=""
fluid_cmd=""
dynamics_cmd=""
timeout_s=600
quiet=0
security=""
insecure=0
probe_cmd=""
sets=()
restart=""
from_step=""
while [ $# -gt 0 ]; do
  case "$1" in
    --discovery) [ $# -ge 2 ] || die "--discovery needs multicast or server"; discovery="$2"; shift 2 ;;
    --loss) [ $# -ge 2 ] || die "--loss needs a percentage 0..50"; loss="$2"; shift 2 ;;
    --insecure) insecure=1; shift ;;
    --probe) [ $# -ge 2 ] || die "--probe needs a command"; probe_cmd="$2"; shift 2 ;;
    *) options_take_common "$@"; shift "$options_shift" ;;
  esac
done
options_apply_restart case-first
options_check_case_file
case "$discovery" in multicast|server) ;; *) die "--discovery '$discovery': allowed multicast, server" ;; esac
[[ "$loss" =~ ^[0-9]+$ ]] && [ "$loss" -le 50 ] || die "--loss '$loss': a whole percentage 0..50"
[ -z "$domain" ] && domain=$(( 1 + RANDOM % 200 ))
options_check_domain
options_check_timeout
[ -x "$bin_dir/coupler_node" ] || die "coupler_node not found in $bin_dir: build first or set RAILCOSIM_BIN"
[ -z "$security" ] || [ $insecure -eq 0 ] || die "--security and --insecure exclude each other"
# fast-discovery-server takes no credentials, and a secure participant talks to no one without.
[ "$discovery" != server ] || [ $insecure -eq 1 ] ||
  die "--discovery server runs without DDS-Security only (the server has no identity): add --insecure"
if [ -n "$security" ]; then
  options_check_security_dir
  security="$(cd "$security" && pwd)"
fi

# Can this machine give each node a host of its own?
[ "$(id -u)" -eq 0 ] || skip "network namespaces need root (running as uid $(id -u))"
command -v ip >/dev/null 2>&1 || skip "no 'ip' command (iproute2)"
probe="rcs-probe-$$-$RANDOM"
ip netns add "$probe" 2>/dev/null || skip "'ip netns add' is not permitted here"
ip netns del "$probe"
if [ "$loss" -gt 0 ]; then command -v nft >/dev/null 2>&1 || skip "--loss needs nftables ('nft')"; fi
if [ "$discovery" = server ]; then
  command -v fast-discovery-server >/dev/null 2>&1 || skip "--discovery server needs fast-discovery-server (fastdds-tools)"
fi

check_out="$("$bin_dir/coupler_node" "$case_file" --check "${sets[@]}")" || exit 2
options_resolve_nodes "$check_out"

run_id="d$(date +%H%M%S)-$$-$RANDOM"
[ -n "$output" ] || output="$repo/results/$(basename "${case_file%.*}")-$run_id"
if [ -z "$restart" ] && [ -e "$output" ] && [ -n "$(ls -A "$output" 2>/dev/null)" ]; then
  die "--output $output exists and is not empty; choose another folder"
fi
mkdir -p "$output/logs" || die "cannot create $output"
output="$(cd "$output" && pwd)"
redirect=">"
[ -z "$restart" ] || redirect=">>"

# --- the hosts -------------------------------------------------------------------------------
tag="rcs-$$-$RANDOM"
ns_br="$tag-br"
roles_ns=(coup fluid dyn)
[ -z "$probe_cmd" ] || roles_ns+=(probe)
declare -A ns addr
addr[coup]=10.77.0.1
addr[fluid]=10.77.0.2
addr[dyn]=10.77.0.3
addr[probe]=10.77.0.4
for r in "${roles_ns[@]}"; do ns[$r]="$tag-$r"; done
pids=()
names=()
created=()
made_security=""

cleanup() {
  local p n
  trap - EXIT INT TERM
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  sleep 0.3
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  # Anything still running inside our namespaces (only ours can be there).
  for n in "${created[@]}"; do
    for p in $(ip netns pids "$n" 2>/dev/null); do kill -KILL "$p" 2>/dev/null; done
  done
  for n in "${created[@]}"; do
    ip netns exec "$n" nft delete table inet rcs_loss 2>/dev/null
    ip netns del "$n" 2>/dev/null
  done
  [ -z "$made_security" ] || rm -rf "$made_security"
}
on_signal() { echo "run_distributed.sh: interrupted; cleaning up" >&2; cleanup; exit 130; }
trap cleanup EXIT
trap on_signal INT TERM

mkns() { ip netns add "$1" || { echo "run_distributed.sh: error: cannot create namespace $1" >&2; exit 1; }; created+=("$1"); }
mkns "$ns_br"
ip -n "$ns_br" link set lo up
ip -n "$ns_br" link add br0 type bridge || { echo "run_distributed.sh: error: cannot create a bridge" >&2; exit 1; }
ip -n "$ns_br" link set br0 up
i=0
for r in "${roles_ns[@]}"; do
  mkns "${ns[$r]}"
  # The pair is created inside the bridge namespace; one end moves into the node's namespace.
  ip -n "$ns_br" link add "v$r" type veth peer name eth0 netns "${ns[$r]}" || { echo "run_distributed.sh: error: cannot create a veth pair" >&2; exit 1; }
  ip -n "$ns_br" link set "v$r" master br0 up
  ip -n "${ns[$r]}" link set lo up
  ip -n "${ns[$r]}" addr add "${addr[$r]}/24" dev eth0
  ip -n "${ns[$r]}" link set eth0 up
  ip -n "${ns[$r]}" route add 224.0.0.0/4 dev eth0   # SPDP multicast leaves through the veth
  if [ "$loss" -gt 0 ]; then
    ip netns exec "${ns[$r]}" nft -f - <<EOF || { echo "run_distributed.sh: error: nftables rule failed" >&2; exit 1; }
table inet rcs_loss {
  chain input {
    type filter hook input priority 0; policy accept;
    iifname "eth0" meta l4proto udp numgen random mod 100 < $loss counter drop
  }
}
EOF
  fi
  i=$((i + 1))
done

transport=udp
ds_opt=()
if [ "$discovery" = server ]; then
  transport=ds
  ds_opt=(--discovery-server "${addr[coup]}:11811")
  ip netns exec "${ns[coup]}" fast-discovery-server -i 0 -l "${addr[coup]}" -p 11811 \
    >"$output/logs/discovery-server.log" 2>&1 &
  pids+=($!); names+=("discovery-server")
  sleep 0.5
fi
# Separate hosts are secure by default: the run's own CA and identities unless --security DIR
# (docs/security.md §4) or --insecure.
sec_opt=()
if [ $insecure -eq 0 ]; then
  if [ -z "$security" ]; then
    made_security="$(mktemp -d -t railcosim-sec-XXXXXX)" || die "cannot create a temporary folder"
    "$here/make_security.sh" "$made_security/sec" >"$output/logs/make_security.log" 2>&1 ||
      die "make_security.sh failed: $(tail -1 "$output/logs/make_security.log")"
    security="$made_security/sec"
  fi
  sec_opt=(--security "$security")
fi
common=(--run-id "$run_id" --domain "$domain" --transport "$transport" "${ds_opt[@]}" "${sec_opt[@]}")
start() {  # role, name, command string
  local r="$1" name="$2" cmd="$3"
  # Each node's checkpoint state stays on its own "host" (docs/restart.md §5).
  [ "$redirect" = ">>" ] && echo "=== restart, run $run_id ===" >>"$output/logs/$name.log"
  # shellcheck disable=SC2086
  if [ "$redirect" = ">>" ]; then
    ip netns exec "${ns[$r]}" env RAILCOSIM_CHECKPOINT_DIR="$output/hosts/$r/checkpoints" \
      $cmd "${common[@]}" --name "$name" >>"$output/logs/$name.log" 2>&1 &
  else
    ip netns exec "${ns[$r]}" env RAILCOSIM_CHECKPOINT_DIR="$output/hosts/$r/checkpoints" \
      $cmd "${common[@]}" --name "$name" >"$output/logs/$name.log" 2>&1 &
  fi
  pids+=($!); names+=("$name")
}
[ $quiet -eq 1 ] || echo "run_distributed.sh: run $run_id on namespaces $tag-{coup,fluid,dyn} ($discovery discovery, ${loss} % loss, domain $domain, $([ ${#sec_opt[@]} -gt 0 ] && echo "DDS-Security" || echo "insecure")); results in $output"
[ -n "$fluid_full" ] && start fluid fluid "$fluid_full"
start dyn dynamics "$dynamics_full"
out_opts=(--output "$output" --force)
[ -z "$restart" ] || out_opts=("${restart_opts[@]}")
if [ -z "$restart" ]; then
  ip netns exec "${ns[coup]}" "$bin_dir/coupler_node" "$case_file" "${sets[@]}" "${out_opts[@]}" \
    --no-progress "${common[@]}" > "$output/logs/coupler.log" 2>&1 &
else
  echo "=== restart, run $run_id ===" >>"$output/logs/coupler.log"
  ip netns exec "${ns[coup]}" "$bin_dir/coupler_node" "$case_file" "${sets[@]}" "${out_opts[@]}" \
    --no-progress "${common[@]}" >> "$output/logs/coupler.log" 2>&1 &
fi
coupler_pid=$!
pids+=($coupler_pid); names+=("coupler")
probe_pid=""
if [ -n "$probe_cmd" ]; then
  ip netns exec "${ns[probe]}" env RAILCOSIM_DOMAIN="$domain" RAILCOSIM_RUN_ID="$run_id" \
    RAILCOSIM_TRANSPORT="$transport" RAILCOSIM_BIN="$bin_dir" bash -c "$probe_cmd" \
    >"$output/logs/probe.log" 2>&1 &
  probe_pid=$!
  pids+=($probe_pid); names+=("probe")
fi

deadline=$(( $(date +%s) + timeout_s ))
status=""
while :; do
  if ! kill -0 "$coupler_pid" 2>/dev/null; then wait "$coupler_pid"; status=$?; break; fi
  if [ "$(date +%s)" -ge "$deadline" ]; then
    echo "run_distributed.sh: --timeout $timeout_s s reached; stopping the run" >&2
    status=124
    break
  fi
  sleep 0.2
done
# The nodes end on FINISH/ABORT; give them 10 s.
for _ in $(seq 1 50); do
  alive=0
  for i in "${!pids[@]}"; do
    [ "${names[$i]}" = discovery-server ] && continue
    kill -0 "${pids[$i]}" 2>/dev/null && alive=1
  done
  [ $alive -eq 0 ] && break
  sleep 0.2
done
if [ "$loss" -gt 0 ] && [ $quiet -eq 0 ]; then
  for r in "${roles_ns[@]}"; do
    dropped=$(ip netns exec "${ns[$r]}" nft list table inet rcs_loss 2>/dev/null | sed -n 's/.*counter packets \([0-9]*\).*/\1/p')
    echo "run_distributed.sh: $r namespace dropped ${dropped:-?} UDP packets"
  done
fi
[ $quiet -eq 1 ] || echo "run_distributed.sh: coupler exit status $status; results in $output"
# As run_case.sh: a node refused the newest checkpoint's state (exit 2, results untouched): go on
# from the previous complete checkpoint, with fresh "hosts" (docs/restart.md §4). Bounded: every
# fallback takes a strictly older step; an explicit --from-step ends instead.
if [ -n "$restart" ] && [ "$status" -eq 2 ] &&
   { [ -z "$from_step" ] || [ -n "${RAILCOSIM_RESTART_FALLBACK:-}" ]; }; then
  if older="$(python3 "$here/restart_fallback_step.py" "$output" "$run_id")"; then
    echo "run_distributed.sh: a node refused the checkpoint of step ${from_step:-(newest)}; restarting from the previous complete checkpoint, step $older" >&2
    cleanup
    RAILCOSIM_RESTART_FALLBACK=1 exec bash "${BASH_SOURCE[0]}" "${orig_args[@]}" --from-step "$older"
  fi
fi
exit "$status"
