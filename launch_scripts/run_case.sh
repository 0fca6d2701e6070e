#!/usr/bin/env bash
# Runs one case: starts the fluid node (unless coupling.mode is none), the dynamics node and the
# coupler, each with its log in the results folder; waits for them; stops the others if one
# dies; returns the coupler's exit status. A coupler killed by a signal is recorded in
# DIR/run.json (status "killed", the signal), which it could not finish itself.
#
#   run_case.sh CASE.yaml [--output DIR] [--domain N] [--transport shm|udp|ds]
#               [--fluid "CMD ..."] [--dynamics "CMD ..."] [--set KEY=VALUE]... [--run-id ID]
#               [--timeout SECONDS] [--security DIR] [--quiet]
#   run_case.sh --restart RESULTS_DIR [--from-step N] [--set run.t_end_s=T] [options as above]
#
# --restart continues a run from its newest complete checkpoint (coupling.checkpoint; or the one
# of accepted step N): the case and --set of the run are taken from RESULTS_DIR/run.json, the
# results files are continued; only run.t_end_s may be changed (docs/restart.md). Give the same
# --fluid/--dynamics commands as the first run. Nodes get RAILCOSIM_CHECKPOINT_DIR=DIR/checkpoints.
#
# Node commands default to the case's launch.fluid / launch.dynamics, else fluid_node (or
# openfoam_fluid_node for fluid.model: openfoam) / dynamics_node; a bare name is looked up in the
# build's bin folder first, then on PATH. Every node command gets "--run-id ID --domain N
# --transport T" appended (docs/writing-a-node.md); openfoam_fluid_node without --foam-case also
# gets "--case CASE --foam-case DIR/openfoam" and the --set options (docs/openfoam.md).
set -u -o pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"
orig_args=("$@")
bin_dir="${RAILCOSIM_BIN:-$repo/build/bin}"

usage() {
  sed -n '2,21p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}
die() {
  echo "run_case.sh: error: $*" >&2
  exit 2
}
# The options run_case.sh shares with run_distributed.sh, and resolve().
# shellcheck source=lib/options.sh
source "$here/lib/options.sh"

case_file=""
output=""
domain="${RAILCOSIM_DOMAIN:-0}"
transport="${RAILCOSIM_TRANSPORT:-shm}"
fluid_cmd=""
dynamics_cmd=""
run_id=""
timeout_s=86400
quiet=0
security="${RAILCOSIM_SECURITY:-}"
sets=()
restart=""
from_step=""
while [ $# -gt 0 ]; do
  case "$1" in
    --transport) [ $# -ge 2 ] || die "--transport needs shm, udp or ds"; transport="$2"; shift 2 ;;
    --run-id) [ $# -ge 2 ] || die "--run-id needs an id"; run_id="$2"; shift 2 ;;
    *) options_take_common "$@"; shift "$options_shift" ;;
  esac
done
options_apply_restart
options_check_case_file
options_check_domain
case "$transport" in shm|udp|ds) ;; *) die "--transport '$transport': allowed shm, udp, ds" ;; esac
# DDS-Security (docs/security.md): every process gets the folder; each checks its own identity
# (its role) there before it starts.
sec_opts=()
if [ -n "$security" ]; then
  options_check_security_dir
  sec_opts=(--security "$(cd "$security" && pwd)")
fi
options_check_timeout
[ -x "$bin_dir/coupler_node" ] || die "coupler_node not found in $bin_dir: build first (launch_scripts/setup.sh) or set RAILCOSIM_BIN"

# What the case needs (validates the coupler's sections; a bad case stops here).
# --check validates the whole case through every node reader of the build, including the
# section the chosen role commands need (docs/case-format.md).
role_opts=()
[ -z "$fluid_cmd" ] || role_opts+=(--fluid-command "$fluid_cmd")
[ -z "$dynamics_cmd" ] || role_opts+=(--dynamics-command "$dynamics_cmd")
check_out="$("$bin_dir/coupler_node" "$case_file" --check "${sets[@]}" "${role_opts[@]}")" || exit 2
options_resolve_nodes "$check_out" fluid-default

[ -n "$run_id" ] || run_id="r$(date +%Y%m%d-%H%M%S)-$$-$RANDOM"
if [ -z "$output" ]; then
  output="$repo/results/$(basename "${case_file%.*}")-$run_id"
fi
if [ -z "$restart" ] && [ -e "$output" ] && [ -n "$(ls -A "$output" 2>/dev/null)" ]; then
  die "--output $output exists and is not empty; choose another folder"
fi
mkdir -p "$output/logs" || die "cannot create $output"
# Nodes on this host write their checkpoint state files into the results folder, always: a folder
# shared by several runs would mix their checkpoints (the nodes prune by step number).
node_checkpoints="$(cd "$output" && pwd)/checkpoints"
if [ -n "${RAILCOSIM_CHECKPOINT_DIR:-}" ] && [ "$RAILCOSIM_CHECKPOINT_DIR" != "$node_checkpoints" ]; then
  echo "run_case.sh: note: RAILCOSIM_CHECKPOINT_DIR=$RAILCOSIM_CHECKPOINT_DIR ignored; the nodes save into $node_checkpoints" >&2
fi
export RAILCOSIM_CHECKPOINT_DIR="$node_checkpoints"
# openfoam_fluid_node generates its OpenFOAM case from this case into the results folder
# (docs/openfoam.md), unless its command names a case of its own (--foam-case).
if [ -n "$fluid_full" ] && [ "$(basename "${fluid_full%% *}")" = openfoam_fluid_node ] &&
   [[ " $fluid_full " != *" --foam-case "* ]]; then
  for s in "${sets[@]}"; do
    [[ "$s" != *[[:space:]]* ]] || die "--set '$s': a value with blanks cannot be passed to openfoam_fluid_node; write it into the case"
  done
  fluid_full="$fluid_full --case $(cd "$(dirname "$case_file")" && pwd)/$(basename "$case_file") --foam-case $(cd "$output" && pwd)/openfoam ${sets[*]}"
fi

common=(--run-id "$run_id" --domain "$domain" --transport "$transport" "${sec_opts[@]}")
pids=()
names=()
start() {  # name, command string
  local name="$1" cmd="$2"
  if [ -n "$restart" ]; then
    echo "=== restart, run $run_id ===" >>"$output/logs/$name.log"
    # shellcheck disable=SC2086
    $cmd "${common[@]}" --name "$name" >>"$output/logs/$name.log" 2>&1 &
  else
    # shellcheck disable=SC2086
    $cmd "${common[@]}" --name "$name" >"$output/logs/$name.log" 2>&1 &
  fi
  pids+=($!)
  names+=("$name")
}
stop_all() {
  local sig="$1" p
  for p in "${pids[@]}"; do kill -"$sig" "$p" 2>/dev/null; done
}
interrupted=0
trap 'interrupted=1; stop_all TERM' INT TERM

# The coupler died by a signal (kill -9, the OOM killer, a crash) and could not end run.json:
# record it there, atomically, unless the coupler had written its final state. Its space
# reserve and temporary file are removed first (docs/protocol.md §8).
record_killed() {  # wait status of the coupler (128 + signal number)
  local sig
  sig="$(kill -l $(( $1 - 128 )) 2>/dev/null)" || sig="$(( $1 - 128 ))"
  python3 - "$output" "$1" "SIG$sig" "$run_id" <<'PY'
import datetime, json, os, sys
folder, status, sig, run_id = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
path = os.path.join(folder, "run.json")
for stale in (".run.json.reserve", ".run.json.tmp"):
    try:
        os.unlink(os.path.join(folder, stale))
    except FileNotFoundError:
        pass
try:
    with open(path) as f:
        run = json.load(f)
except (OSError, ValueError):
    run = {"run_id": run_id}
if run.get("status") in ("finished", "aborted", "failed"):
    sys.exit(3)
run["status"] = "killed"
run["signal"] = sig
run["exit_status"] = status
run["finished_utc"] = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
run["abort_reason"] = f"coupler_node was killed by {sig} (exit status {status})"
tmp = os.path.join(folder, ".run.json.tmp")
with open(tmp, "w") as f:
    json.dump(run, f, indent=2)
    f.write("\n")
    f.flush()
    os.fsync(f.fileno())
os.replace(tmp, path)
fd = os.open(folder, os.O_RDONLY)
os.fsync(fd)
os.close(fd)
PY
  case $? in
    0) echo "run_case.sh: coupler_node was killed by SIG$sig; recorded in $output/run.json" >&2 ;;
    3) ;;  # it had written its final state
    *) echo "run_case.sh: error: coupler_node was killed by SIG$sig and $output/run.json could not be updated" >&2 ;;
  esac
}

[ $quiet -eq 1 ] || echo "run_case.sh: run $run_id, results in $output"
[ -n "$fluid_full" ] && start fluid "$fluid_full"
start dynamics "$dynamics_full"
out_opts=(--output "$output" --force)
[ -z "$restart" ] || out_opts=("${restart_opts[@]}")
tee_opts=()
[ -z "$restart" ] || tee_opts=(-a)
"$bin_dir/coupler_node" "$case_file" "${sets[@]}" "${out_opts[@]}" \
  --run-id "$run_id" --domain "$domain" --transport "$transport" "${sec_opts[@]}" \
  > >(tee "${tee_opts[@]}" "$output/logs/coupler.log" >&2) 2>&1 &
coupler_pid=$!

# Waits below poll with a sleep that forks nothing (a read with a timeout on a pipe no one
# writes to), so that the end of a run is seen within 50 ms at no cost.
# Without /dev/fd (no procfs) the pipe cannot be opened: plain sleep then.
nap_fd=""
{ exec {nap_fd}<> <(:); } 2>/dev/null || nap_fd=""  # (the braces keep stderr for the script)
nap() {
  if [ -n "$nap_fd" ]; then read -r -t "$1" -u "$nap_fd" _ 2>/dev/null || :; else sleep "$1"; fi
}
deadline=$(( SECONDS + timeout_s ))
coupler_status=""
coupler_raw=0
node_died_at=-1
coupler_stopped=0  # 1: sent SIGTERM after a node died, 2: then SIGKILL
while :; do
  if ! kill -0 "$coupler_pid" 2>/dev/null; then
    wait "$coupler_pid"; coupler_status=$?
    coupler_raw=$coupler_status
    break
  fi
  if [ "$SECONDS" -ge "$deadline" ]; then
    echo "run_case.sh: --timeout $timeout_s s reached; stopping the run" >&2
    kill -TERM "$coupler_pid" 2>/dev/null
    sleep 2
    kill -KILL "$coupler_pid" 2>/dev/null
    wait "$coupler_pid" 2>/dev/null
    coupler_raw=$?
    coupler_status=124
    break
  fi
  # A node that died: the coupler notices within its peer timeout; give it 15 s, then stop it.
  if [ $node_died_at -lt 0 ]; then
    for i in "${!pids[@]}"; do
      if ! kill -0 "${pids[$i]}" 2>/dev/null; then
        node_died_at=$SECONDS
        [ $quiet -eq 1 ] || echo "run_case.sh: node '${names[$i]}' exited; waiting for the coupler" >&2
      fi
    done
  elif [ $(( SECONDS - node_died_at )) -gt 25 ]; then
    # TERM was not enough (its own teardown is bounded to 10 s: docs/protocol.md §5).
    [ $coupler_stopped -eq 2 ] || echo "run_case.sh: the coupler did not end 10 s after SIGTERM; killing it" >&2
    coupler_stopped=2
    kill -KILL "$coupler_pid" 2>/dev/null
  elif [ $(( SECONDS - node_died_at )) -gt 15 ] && [ $coupler_stopped -eq 0 ]; then
    echo "run_case.sh: the coupler did not end 15 s after a node died; stopping it" >&2
    coupler_stopped=1
    kill -TERM "$coupler_pid" 2>/dev/null
  fi
  nap 0.05
done
[ "$coupler_raw" -gt 128 ] && record_killed "$coupler_raw"

# The nodes end on FINISH/ABORT; stop any that do not within 10 s.
alive=0
for (( i = 0; i < 500; ++i )); do
  alive=0
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
  [ $alive -eq 0 ] && break
  nap 0.02
done
if [ $alive -eq 1 ]; then
  stop_all TERM
  nap 0.2
  stop_all KILL
fi
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" 2>/dev/null
  st=$?
  [ $quiet -eq 1 ] || [ $st -eq 0 ] || echo "run_case.sh: node '${names[$i]}' exited with status $st (log: $output/logs/${names[$i]}.log)" >&2
done
[ $interrupted -eq 1 ] && [ "$coupler_status" -eq 0 ] && coupler_status=130
[ $quiet -eq 1 ] || echo "run_case.sh: coupler exit status $coupler_status; results in $output"
# A restart from the newest checkpoint that a node refused (its state file damaged, truncated or
# gone on its host: exit 2, results untouched) goes on from the previous complete checkpoint, as
# the coupler does for its own file (docs/restart.md §4). An explicit --from-step ends instead.
# Bounded: every fallback takes a strictly older step.
if [ -n "$restart" ] && [ "$coupler_status" -eq 2 ] && [ $interrupted -eq 0 ] &&
   { [ -z "$from_step" ] || [ -n "${RAILCOSIM_RESTART_FALLBACK:-}" ]; }; then
  if older="$(python3 "$here/restart_fallback_step.py" "$output" "$run_id")"; then
    echo "run_case.sh: a node refused the checkpoint of step ${from_step:-(newest)}; restarting from the previous complete checkpoint, step $older" >&2
    RAILCOSIM_RESTART_FALLBACK=1 exec bash "${BASH_SOURCE[0]}" "${orig_args[@]}" --from-step "$older"
  fi
fi
exit "$coupler_status"
