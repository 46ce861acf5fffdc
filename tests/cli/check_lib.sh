# Helpers for the command-line checks: run a command, then check its exit code and output.
# Source it, then: run CMD...; check "what" rc 0; check "what" says "text"; finish.
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
passed=0
failures=0
check() {  # check NAME COMMAND...: the check passes when COMMAND succeeds
  local name=$1; shift
  if "$@"; then echo "ok   $name"; passed=$((passed + 1)); else
    echo "FAIL $name"; echo "---- output of the last command:"; cat "$dir/out"; echo "----"
    failures=$((failures + 1))
  fi
}
run() { "$@" >"$dir/out" 2>&1; echo $? >"$dir/rc"; }
rc() { [ "$(cat "$dir/rc")" = "$1" ]; }
says() { grep -qF -- "$1" "$dir/out"; }
finish() { echo "$passed passed, $failures failed"; [ "$failures" -eq 0 ]; }
# Flow-run helpers (they need $towtank):
bad() {  # bad NAME EXPECTED: `towtank run $dir/bad.yaml` must be refused (exit 2) saying EXPECTED
  run "$towtank" run "$dir/bad.yaml" --output "$dir/bad_out"
  check "$1: refused (exit 2)" rc 2
  check "$1: says why" says "$2"
}
same_forces() {  # same_forces A B TOL: every row's columns 3-6 of two forces.csv agree to TOL of the force's size
  paste -d, "$1" "$2" | awk -F, -v tol="$3" 'NR > 1 {
    n = NF / 2; size = sqrt($3 * $3 + $4 * $4) + sqrt($5 * $5 + $6 * $6)
    for (k = 3; k <= 6; ++k) { d = $k - $(k + n); if (d < 0) d = -d; if (d > worst) worst = d; if (d > tol * size) bad = 1 }
  } END { printf "largest difference %.3g\n", worst > "/dev/stderr"; exit bad }'
}
