#!/usr/bin/env bash
# Validation of the OpenFOAM node's compression wave (issue #11; results in docs/openfoam.md,
# "Validation"): a train entering a tunnel, the pressure plateau behind the wave front at two wall
# probes against Hara's formula for the 2D blockage (target: within 10 %) and against fluid_node
# (the quasi-1D tunnel model) at the same blockage and speed. Runs bench/openfoam/hara_2d.yaml on
# fluid_node (a second) and hara_2d_openfoam.yaml on the OpenFOAM node (about 14 min on one core),
# then bench/openfoam/hara_compare.py on both.
#
#   bash bench/openfoam/hara_validation.sh [--output DIR] [--plot PNG] [--np N]
#
# DIR keeps both results folders (default: a temporary folder, removed at the end); PNG is the
# figure of both runs' probe pressures with Hara's value (default: DIR/hara.png when --output is
# given, none otherwise). --np runs the OpenFOAM node on N MPI processes. Exit 0 when every
# OpenFOAM plateau is within 10 % of Hara's value, 1 when not, 2 on bad options or a failed run.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
out=""
plot=""
np=1
while [ $# -gt 0 ]; do
  case "$1" in
    --output) [ $# -ge 2 ] || { echo "hara_validation.sh: --output needs a folder" >&2; exit 2; }
              out="$2"; shift 2 ;;
    --plot) [ $# -ge 2 ] || { echo "hara_validation.sh: --plot needs a file" >&2; exit 2; }
            plot="$2"; shift 2 ;;
    --np) [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || { echo "hara_validation.sh: --np needs a process count" >&2; exit 2; }
          np="$2"; shift 2 ;;
    -h|--help) sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "hara_validation.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$out" ]; then
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
else
  [ ! -e "$out" ] || { echo "hara_validation.sh: $out exists; name a new folder" >&2; exit 2; }
  mkdir -p "$out"
  [ -n "$plot" ] || plot="$out/hara.png"
fi
export RAILCOSIM_BIN="${RAILCOSIM_BIN:-$repo/build/bin}"
run() {  # name case [--set ...]
  local name="$1" case_file="$2"; shift 2
  echo "hara_validation.sh: running $name ($(basename "$case_file"))"
  "$repo/launch_scripts/run_case.sh" "$case_file" --quiet --domain $(( 1 + RANDOM % 200 )) \
    --output "$out/$name" "$@" >"$out/$name.log" 2>&1 \
    || { echo "hara_validation.sh: the $name run failed:" >&2; tail -5 "$out/$name.log" >&2; exit 2; }
}
run fluid_node "$here/hara_2d.yaml"
run openfoam "$here/hara_2d_openfoam.yaml" --set "fluid.openfoam.processes=$np"
args=("$out/fluid_node" "$out/openfoam" --labels fluid_node,openfoam)
[ -z "$plot" ] || args+=(--plot "$plot")
# Exit 1 if the OpenFOAM plateau misses Hara's value by more than 10 %; fluid_node's row is
# printed for comparison (its wall friction lifts the plateau by a few per cent).
/usr/bin/python3 "$here/hara_compare.py" "${args[@]}" --check-label openfoam
