# shellcheck shell=bash disable=SC2034,SC2154  # sets and reads the variables of the sourcing script
# Option parsing shared by run_case.sh and run_distributed.sh, sourced by both (not run): the
# options they both take, --restart, and the checks of the values. The sourcing script defines
# usage() and die() (its own name in the message, exit 2) and sets the defaults of case_file,
# output, domain, fluid_cmd, dynamics_cmd, sets, timeout_s, quiet, security, restart and
# from_step before it parses.

options_scripts="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Takes one option (with its value) or the case file from the front of "$@"; sets options_shift
# to how many arguments that was. Ends the script on --help, an unknown option, a missing value
# or a second case file.
options_take_common() {
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --output) [ $# -ge 2 ] || die "--output needs a folder"; output="$2"; options_shift=2 ;;
    --domain) [ $# -ge 2 ] || die "--domain needs a number 0..232"; domain="$2"; options_shift=2 ;;
    --fluid) [ $# -ge 2 ] || die "--fluid needs a command"; fluid_cmd="$2"; options_shift=2 ;;
    --dynamics) [ $# -ge 2 ] || die "--dynamics needs a command"; dynamics_cmd="$2"; options_shift=2 ;;
    --set) [ $# -ge 2 ] || die "--set needs KEY=VALUE"; sets+=("--set" "$2"); options_shift=2 ;;
    --timeout) [ $# -ge 2 ] || die "--timeout needs seconds"; timeout_s="$2"; options_shift=2 ;;
    --quiet) quiet=1; options_shift=1 ;;
    --security) [ $# -ge 2 ] || die "--security needs a folder of make_security.sh"; security="$2"; options_shift=2 ;;
    --restart) [ $# -ge 2 ] || die "--restart needs a results folder"; restart="$2"; options_shift=2 ;;
    --from-step) [ $# -ge 2 ] || die "--from-step needs a step number"; from_step="$2"; options_shift=2 ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) [ -z "$case_file" ] || die "only one case file, got '$case_file' and '$1'"; case_file="$1"; options_shift=1 ;;
  esac
}

# --restart takes the case from the run it continues: no case file on the command line.
options_no_case_file() {
  [ -z "$case_file" ] || die "--restart takes the case from $restart/run.json; leave out '$case_file'"
}

# --restart DIR (docs/restart.md): checks it, takes the case file and the --set of the run being
# continued from DIR/run.json (restart_case_of.py prints them one per line, case first) before
# the --set given now, and continues DIR; sets case_file, sets, output and restart_opts.
# --from-step without --restart ends the script. $1 = case-first: a case file given is refused
# before --from-step is checked (run_distributed.sh); otherwise after run.json is read.
options_apply_restart() {
  local order="${1:-}" line old_sets saved
  restart_opts=()
  if [ -n "$restart" ]; then
    [ -f "$restart/run.json" ] || die "--restart '$restart': no run.json there (not a results folder)"
    [ -z "$output" ] || die "--restart continues '$restart'; leave out --output"
    [ "$order" != case-first ] || options_no_case_file
    [ -z "$from_step" ] || [[ "$from_step" =~ ^[0-9]+$ ]] || die "--from-step '$from_step': a step number"
    saved="$(python3 "$options_scripts/restart_case_of.py" "$restart/run.json" 2>&1)" || die "--restart '$restart': $saved"
    [ "$order" = case-first ] || options_no_case_file
    case_file="$(echo "$saved" | head -n 1)"
    old_sets=()
    while IFS= read -r line; do old_sets+=("--set" "$line"); done < <(echo "$saved" | tail -n +2)
    sets=("${old_sets[@]}" "${sets[@]}")
    output="$restart"
    restart_opts=(--restart "$restart")
    [ -z "$from_step" ] || restart_opts+=(--from-step "$from_step")
  elif [ -n "$from_step" ]; then
    die "--from-step needs --restart RESULTS_DIR"
  fi
}

# A case file was given (or taken from --restart) and is there.
options_check_case_file() {
  [ -n "$case_file" ] || { usage >&2; die "no case file given"; }
  [ -f "$case_file" ] || die "case file '$case_file' not found"
}

options_check_domain() {
  [[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || die "--domain '$domain': allowed 0..232"
}

options_check_timeout() {
  [[ "$timeout_s" =~ ^[0-9]+$ ]] && [ "$timeout_s" -gt 0 ] || die "--timeout '$timeout_s': a positive whole number of seconds"
}

options_check_security_dir() {
  [ -d "$security" ] || die "--security '$security': not a folder (make one with launch_scripts/make_security.sh)"
}

# The first word of a node command resolved: the build's bin folder ($bin_dir) first, then PATH;
# fails if it is in neither.
resolve() {
  local cmd="$1" first rest
  first="${cmd%% *}"
  rest=""
  [ "$first" != "$cmd" ] && rest=" ${cmd#* }"
  if [[ "$first" != */* ]] && [ -x "$bin_dir/$first" ]; then
    echo "$bin_dir/$first$rest"
  elif [[ "$first" == */* ]] && [ -x "$first" ]; then
    echo "$cmd"
  elif command -v "$first" >/dev/null 2>&1; then
    echo "$cmd"
  else
    return 1
  fi
}

# Picks the node commands from the coupler's --check output ($1: lines KEY=VALUE) and resolves
# them: the command given with --fluid/--dynamics, else the case's launch.fluid /
# launch.dynamics, else — only with $2 = fluid-default — the fluid node that the case's
# fluid.model names, else fluid_node / dynamics_node. Sets roles, fluid_cmd, dynamics_cmd,
# dynamics_full and (when the case has a fluid role) fluid_full; ends the script when one is
# not found.
options_resolve_nodes() {
  local check_out="$1" fluid_default="${2:-}"
  field() { echo "$check_out" | sed -n "s/^$1=//p"; }
  roles="$(field roles)"
  [ -n "$fluid_cmd" ] || fluid_cmd="$(field fluid_command)"
  if [ "$fluid_default" = fluid-default ]; then
    [ -n "$fluid_cmd" ] || fluid_cmd="$(field fluid_default)"
  fi
  [ -n "$fluid_cmd" ] || fluid_cmd="fluid_node"
  [ -n "$dynamics_cmd" ] || dynamics_cmd="$(field dynamics_command)"
  [ -n "$dynamics_cmd" ] || dynamics_cmd="dynamics_node"
  dynamics_full="$(resolve "$dynamics_cmd")" || die "dynamics command '$dynamics_cmd' not found (in $bin_dir or on PATH)"
  fluid_full=""
  if [[ "$roles" == *fluid* ]]; then
    fluid_full="$(resolve "$fluid_cmd")" || die "fluid command '$fluid_cmd' not found (in $bin_dir or on PATH)"
  fi
}
