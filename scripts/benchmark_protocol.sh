#!/usr/bin/env bash
# The protocol benchmark of docs/performance.md: the MOTION -> READY round trip through the real
# daemon, less the daemon's own assembly time, for a small assembly (cases/overset_cylinder_2d,
# 21 k points) and a 1-million-point one (cases/overset_sphere_1m), with each DCI carrier.
# Prints the drive's summary lines: requests, waiting per request, and signalling + transfer per
# request with its share of the assembly time.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
[ -x "$BUILD_DIR/solver/towtank" ] || bash scripts/setup.sh
run_dir=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$run_dir"' EXIT
for case_steps in "overset_cylinder_2d 200" "overset_sphere_1m 30"; do
  set -- $case_steps
  for carrier in file shm; do
    "$BUILD_DIR/suggar_like/suggar_like" serve "cases/$1/assembly.yaml" --run-dir "$run_dir/$1_$carrier" >"$run_dir/$1_$carrier.log" 2>&1 &
    printf '%-22s %-5s ' "$1" "$carrier"
    "$BUILD_DIR/solver/towtank" drive "cases/$1/assembly.yaml" --run-dir "$run_dir/$1_$carrier" --carrier $carrier --steps "$2" 2>&1 |
      grep "drive:" | sed 's/.*drive: //'
    wait
  done
done
