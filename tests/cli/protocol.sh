#!/usr/bin/env bash
# The solver-daemon protocol against real processes: 50 motion steps through the daemon equal the
# in-process backend's through both carriers and a replay; a killed daemon, a killed solver,
# bad frames, a busy run directory, stale FIFOs and a missing daemon all end cleanly and quickly.
#   tests/cli/protocol.sh TOWTANK SUGGAR_LIKE SOURCE_DIR
towtank=$1
suggar=$2
src=$3
. "$(dirname "$0")/check_lib.sh"
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$dir"' EXIT  # no daemon outlives the test
asm="$src/cases/overset_child_parent_2d/assembly.yaml"

serve() {  # serve RUN_DIR [options...]: the daemon in the background; its pid in $daemon
  local rd=$1; shift
  "$suggar" serve "$asm" --run-dir "$rd" --idle-timeout 60 "$@" >"$rd.daemon.log" 2>&1 &
  daemon=$!
}
daemon_status() { wait "$daemon"; echo $? >"$dir/daemon_rc"; }

# 50 steps, two nonlinear iterations each, through the daemon with each carrier.
run "$towtank" drive "$asm" --connectivity inprocess --steps 50 --iterations 2 --checksums "$dir/inprocess.csv" --record "$dir/recorded"
check "in-process drive: exit 0" rc 0
for carrier in file shm; do
  serve "$dir/run_$carrier"
  run timeout 120 "$towtank" drive "$asm" --run-dir "$dir/run_$carrier" --carrier $carrier --steps 50 --iterations 2 --checksums "$dir/$carrier.csv"
  check "daemon drive ($carrier): exit 0" rc 0
  check "daemon drive ($carrier): reports the time waiting" says "waiting for connectivity"
  daemon_status
  check "daemon ($carrier): exit 0 after SHUTDOWN" test "$(cat "$dir/daemon_rc")" = 0
  check "daemon ($carrier): 100 requests logged" test "$(grep -c 'MOTION' "$dir/run_$carrier.daemon.log")" = 100
  check "daemon ($carrier): the same DCI as in-process, request by request" diff "$dir/inprocess.csv" "$dir/$carrier.csv"
  check "daemon ($carrier): FIFOs removed" test ! -e "$dir/run_$carrier/to_conn"
done
# The level set travels solver -> daemon the same way; the conformed DCI equals the in-process one.
run "$towtank" drive "$asm" --connectivity inprocess --steps 10 --free-surface --checksums "$dir/fs_inprocess.csv"
check "free surface in process: exit 0" rc 0
check "free surface: receptors were conformed" test "$(awk -F, 'NR > 1 && $7 > 0' "$dir/fs_inprocess.csv" | wc -l)" = 10
for carrier in file shm; do
  serve "$dir/run_fs_$carrier"
  run timeout 120 "$towtank" drive "$asm" --run-dir "$dir/run_fs_$carrier" --carrier $carrier --steps 10 --free-surface --checksums "$dir/fs_$carrier.csv"
  check "free surface through the daemon ($carrier): exit 0" rc 0
  check "free surface through the daemon ($carrier): the same conformed DCI" diff "$dir/fs_inprocess.csv" "$dir/fs_$carrier.csv"
  daemon_status
done
check "shared memory removed" test -z "$(ls /dev/shm | grep "^towtank_" || true)"
run "$towtank" drive "$asm" --connectivity replay --replay "$dir/recorded" --steps 50 --iterations 2 --checksums "$dir/replay.csv"
check "replay: exit 0" rc 0
check "replay: the same DCI" diff "$dir/inprocess.csv" "$dir/replay.csv"
run "$towtank" drive "$asm" --connectivity replay --replay "$dir/recorded" --steps 51
check "replay past the record: exit 1" rc 1
check "replay past the record: names the step" says "replay at step 51, iteration 0"

# The daemon is killed while it assembles: the solver says so within its timeout.
serve "$dir/run_kill" --debug-delay 3
( sleep 1.5; kill -9 "$daemon" ) &
start=$(date +%s)
run timeout 60 "$towtank" drive "$asm" --run-dir "$dir/run_kill" --steps 5 --timeout 30
check "daemon killed: the solver exits 1" rc 1
check "daemon killed: the solver names the step" says "connectivity daemon exited at step 1, iteration 0"
check "daemon killed: noticed at once, not after the timeout" test $(( $(date +%s) - start )) -lt 10
wait "$daemon" 2>/dev/null

# The solver is killed: the daemon removes its FIFOs and shared memory and exits.
serve "$dir/run_solver" --debug-delay 0.2
"$towtank" drive "$asm" --run-dir "$dir/run_solver" --carrier shm --steps 1000 >"$dir/out" 2>&1 &
solver=$!
sleep 2
kill -9 $solver
start=$(date +%s)
daemon_status
cp "$dir/run_solver.daemon.log" "$dir/out"
check "solver killed: the daemon exits 1" test "$(cat "$dir/daemon_rc")" = 1
check "solver killed: the daemon says why" says "the solver exited"
check "solver killed: within seconds" test $(( $(date +%s) - start )) -lt 10
check "solver killed: FIFOs removed" test ! -e "$dir/run_solver/to_conn"
check "solver killed: shared memory removed" test -z "$(ls /dev/shm | grep "^towtank_" || true)"

# Bad first frames: both sides exit non-zero with a clear message, nothing hangs.
for fault in garbage truncated wrong-version wrong-digest huge-length; do
  serve "$dir/run_$fault"
  run timeout 60 "$towtank" drive "$asm" --run-dir "$dir/run_$fault" --fault $fault --timeout 8
  check "$fault: the solver exits 1" rc 1
  daemon_status
  check "$fault: the daemon exits 1" test "$(cat "$dir/daemon_rc")" = 1
  check "$fault: FIFOs removed" test ! -e "$dir/run_$fault/to_conn"
done
check "garbage: the daemon says what it got" grep -q "bad magic" "$dir/run_garbage.daemon.log"
check "wrong version: the daemon says which" grep -q "protocol version 99" "$dir/run_wrong-version.daemon.log"
check "wrong digest: the daemon says so" grep -q "different assembly" "$dir/run_wrong-digest.daemon.log"
check "huge length: refused before reading it" grep -q "above the limit" "$dir/run_huge-length.daemon.log"
check "truncated: the daemon says so" grep -q "truncated" "$dir/run_truncated.daemon.log"

# A run directory in use is refused; stale FIFOs of a crashed run are replaced.
serve "$dir/run_busy" --connect-timeout 20
sleep 0.5
run timeout 30 "$suggar" serve "$asm" --run-dir "$dir/run_busy"
check "a second daemon on the same run directory: exit 1" rc 1
check "a second daemon: says the directory is in use" says "another daemon is using this run directory"
kill "$daemon"; wait "$daemon" 2>/dev/null
mkdir -p "$dir/run_stale" && mkfifo "$dir/run_stale/to_conn" "$dir/run_stale/to_solver" && touch "$dir/run_stale/daemon.lock"
serve "$dir/run_stale"
run timeout 60 "$towtank" drive "$asm" --run-dir "$dir/run_stale" --steps 3
check "stale FIFOs: replaced, the run works" rc 0
wait "$daemon" 2>/dev/null

# No daemon at all: the solver gives up after its timeout and says what to check.
run timeout 30 "$towtank" drive "$asm" --run-dir "$dir/run_none" --steps 3 --timeout 2
check "no daemon: exit 1" rc 1
check "no daemon: says what to check" says "is it running with the same --run-dir?"
finish
