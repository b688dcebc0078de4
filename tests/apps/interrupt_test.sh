#!/usr/bin/env bash
# Interrupts, end to end (cli.interrupt): SIGINT or SIGTERM during a solve gives exit 130, the
# last iterate in DIR/failed.json (status Interrupted) and an earlier DIR/solution.json
# byte-identical; a second signal ends at once, with 130 too.
# Run by ctest as: interrupt_test.sh <coopt binary> <work folder>
#
# Not timing-flaky: each signal is sent only once Ipopt has printed iteration 3 of a solve
# that runs for thousands more (the bat with L-BFGS to a tolerance it cannot reach: 3214
# iterations, 50 s), and the test waits on files and exit statuses, never on a duration.
set -u
COOPT=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
. "$(dirname "$0")/signal_helpers.sh"

# A solve of thousands of iterations: interrupted long before its end.
slow=(bat_perch --hessian limited-memory --tol 1e-14 --max-iter 100000 --print-level 5)

# An earlier good result in the folder, which no interrupted run may touch.
"$COOPT" solve mass_rail --knots 11 --out "$WORK/run" > "$WORK/first.log" 2>&1 || fail "the first solve failed"
cp "$WORK/run/solution.json" "$WORK/solution.before"

for signal in INT TERM; do
  rm -f "$WORK/run/failed.json"
  start_in_background "$WORK/$signal.log" "$COOPT" solve "${slow[@]}" --out "$WORK/run"
  wait_for_iteration "$WORK/$signal.log" 3
  kill -"$signal" "$pid"
  wait "$pid"
  code=$?
  [ "$code" -eq 130 ] || fail "SIG$signal: exit $code, expected 130 ($(tail -5 "$WORK/$signal.log"))"
  grep -q "interrupted at iteration" "$WORK/$signal.log" || fail "SIG$signal: no message saying where it stopped"
  cmp -s "$WORK/run/solution.json" "$WORK/solution.before" || fail "SIG$signal changed the earlier solution.json"
  [ -f "$WORK/run/failed.json" ] || fail "SIG$signal: no failed.json"
  expect_json "$WORK/run/failed.json" '.status' 'Interrupted'
  expect_json "$WORK/run/outcome.json" '.exit_code' '130'
  # The last iterate: every node of the bat's 81 knots, past iteration 3.
  nodes=$(json "$WORK/run/failed.json" 'len(.t)')
  [ "$nodes" -ge 81 ] || fail "SIG$signal: failed.json has $nodes nodes, not the bat's mesh"
  expect_json "$WORK/run/failed.json" '.problem' 'bat_perch' 
  iterations=$(json "$WORK/run/failed.json" '.solver.iterations')
  [ "$iterations" -ge 3 ] || fail "SIG$signal: failed.json holds iteration $iterations, not the last iterate"
done

# A second signal ends at once, still 130, the earlier result untouched. The derivative
# check before the solve takes seconds and does not look at the stop request, so the second
# signal, sent once the handler has said it saw the first, lands while the run is busy: had it
# not ended the run at once, Ipopt would have stopped at its first iteration and said so.
rm -f "$WORK/run/failed.json"
start_in_background "$WORK/twice.log" "$COOPT" solve bat_perch --check-derivatives --out "$WORK/run"
wait_until "the signal handlers" handles_sigint "$pid"
kill -INT "$pid"
wait_until "the first signal's message" grep -q "coopt: interrupted: stopping" "$WORK/twice.log"
kill -INT "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] || fail "two SIGINTs: exit $code, expected 130"
grep -q "interrupted at iteration" "$WORK/twice.log" && fail "two SIGINTs: the run went on to its solve"
[ -e "$WORK/run/failed.json" ] && fail "two SIGINTs: the run went on to write failed.json"
cmp -s "$WORK/run/solution.json" "$WORK/solution.before" || fail "two SIGINTs changed the earlier solution.json"
echo "interrupt tests passed"
