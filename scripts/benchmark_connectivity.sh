#!/usr/bin/env bash
# The connectivity benchmark of docs/performance.md: sphere-in-box assemblies of about 0.25, 1
# and 4 million points, one process per size (so peak memory is per size). Columns: first
# assembly (engine construction included) on 1 thread, re-assembly after a small motion (a tenth
# of the finest cell and 0.1 degree) on 1 thread, the same on 2 threads, receptors, orphans, peak
# resident memory per point.
#   scripts/benchmark_connectivity.sh [SIZES...]     (default: 2.5e5 1e6 4e6)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
exe="$BUILD_DIR/suggar_like/suggar_like"
[ -x "$exe" ] || bash scripts/setup.sh
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(2.5e5 1e6 4e6)
header=--header
for n in "${sizes[@]}"; do
  "$exe" bench --points "$n" $header
  header=
done
