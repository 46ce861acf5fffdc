#!/usr/bin/env bash
# The main job. Sets up (installs what is missing, builds), then runs a case:
#   scripts/run.sh                          the default case: cases/oscillating_cylinder/coarse.yaml,
#                                           a cylinder oscillating in fluid at rest on moving
#                                           overset grids, through the connectivity daemon
#                                           (two periods, a minute or two)
#   scripts/run.sh cases/<name>             another case folder: its case.yaml, or its assembly.yaml
#   scripts/run.sh path/to/case.yaml
# A flow case on overset grids (cases/cylinder_overset: `overset:` in its case.yaml) runs as the
# two processes: `suggar_like serve` on its assembly and `towtank run --connectivity daemon`.
# A case.yaml run builds the case's grids, checks every cell, and writes them as Plot3D and as
# VTK for ParaView into the case's output folder, with a log and a table of where the time went.
# An assembly folder (assembly.yaml, an overset grid assembly) is run as the two processes of the
# design: the connectivity daemon `suggar_like serve` and `towtank drive`, which plays a
# prescribed motion of the assembly's objects through it (until the flow solver runs overset
# grids). Each has its log in the run directory (output/run/); Ctrl-C stops both; the exit
# status is the solver's, non-zero if either failed. Extra arguments go to towtank drive, e.g.
#   scripts/run.sh cases/overset_child_parent_2d --steps 100 --carrier shm
set -euo pipefail
cd "$(dirname "$0")/.."
# The daemon and the solver take turns on the cores: OpenMP threads that spin while they wait
# (libgomp's default) slow the other process down (the coarse oscillating cylinder: the
# connectivity 8.5 ms a request instead of 1.7 ms).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
BUILD_DIR=${BUILD_DIR:-build}
case_arg=${1:-cases/oscillating_cylinder/coarse.yaml}

# with_daemon ASSEMBLY RUN_DIR WHERE SOLVER_COMMAND...: the connectivity daemon on the assembly
# and the solver command beside it; Ctrl-C stops both; exits with the solver's status, or the
# daemon's if only it failed, after saying WHERE the results are.
with_daemon() {
  local assembly=$1 run_dir=$2 where=$3
  shift 3
  "$BUILD_DIR/suggar_like/suggar_like" serve "$assembly" --run-dir "$run_dir" --log "$run_dir/suggar_like.log" \
    >"$run_dir/suggar_like.out" 2>&1 &
  local daemon=$!
  "$@" > >(tee "$run_dir/towtank.log") 2>&1 &
  local solver=$!
  trap "echo 'run.sh: stopping both processes'; kill -INT $solver $daemon 2>/dev/null" INT TERM
  local solver_status=0 daemon_status=0
  wait $solver || solver_status=$?
  wait $daemon || daemon_status=$?
  echo "run.sh: towtank exited $solver_status, suggar_like $daemon_status; $where"
  [ "$solver_status" -ne 0 ] && exit "$solver_status"
  [ "$daemon_status" -ne 0 ] && exit "$daemon_status"
  exit 0
}
if [ -d "$case_arg" ] && [ ! -f "$case_arg/case.yaml" ] && [ -f "$case_arg/assembly.yaml" ]; then
  scripts/setup.sh >/dev/null
  assembly="$case_arg/assembly.yaml"
  out="$case_arg/output"
  run_dir="$out/run"
  mkdir -p "$run_dir"
  with_daemon "$assembly" "$run_dir" "logs in $run_dir, DCI checksums in $out/dci_checksums.csv" \
    "$BUILD_DIR/solver/towtank" drive "$assembly" --run-dir "$run_dir" --checksums "$out/dci_checksums.csv" "${@:2}"
fi
if [ -d "$case_arg" ]; then case_file="$case_arg/case.yaml"; else case_file="$case_arg"; fi
if [ ! -f "$case_file" ]; then
  echo "run.sh: no case file '$case_file' (give a case folder holding case.yaml or assembly.yaml, or a .yaml file)" >&2
  exit 2
fi
scripts/setup.sh >/dev/null
# A flow case on overset grids (an `overset:` section naming its assembly file): the daemon on the
# assembly and `towtank run` through it. Extra arguments go to towtank run.
assembly=$(sed -n -e '/^overset:/,/^[^ #]/s/^  assembly: *\([^ #,}]*\).*/\1/p' -e 's/^overset: *{.*assembly: *\([^ ,}]*\).*/\1/p' "$case_file")
if [ -n "$assembly" ]; then
  case_dir=$(dirname "$case_file")
  [ "${assembly#/}" != "$assembly" ] || assembly="$case_dir/$assembly"
  # case.yaml writes into output/, another case file NAME.yaml into output_NAME/
  stem=$(basename "$case_file" .yaml)
  out="$case_dir/output"
  [ "$stem" = case ] || out="$case_dir/output_$stem"
  run_dir="$out/run"
  mkdir -p "$run_dir"
  with_daemon "$assembly" "$run_dir" "results in $out (fields.pvd for ParaView, forces.csv and its plot forces.png), the daemon's log in $run_dir" \
    "$BUILD_DIR/solver/towtank" run "$case_file" --output "$out" --connectivity daemon --run-dir "$run_dir" "${@:2}"
fi
"$BUILD_DIR/solver/towtank" prepare "$case_file" "${@:2}"
