#!/usr/bin/env bash
# Interrupted studies and --resume, end to end (cli.resume_multistart, cli.resume_sweep,
# cli.resume_pareto): a study interrupted once some of its points are finished exits 130 and
# keeps them; --resume DIR solves only the rest, and its table is that of an uninterrupted
# run (byte for byte; a sweep's and a front's apart from the wall_time column); a resume of
# another study is refused with 2.
# Run by ctest as: resume_test.sh <multistart|sweep|pareto> <coopt binary> <work folder>
#
# Not timing-flaky: the signal goes once a finished point's outcome.json is on disk, and
# each point takes a good fraction of a second, so the study is still running then.
set -u
KIND=$1
COOPT=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
. "$(dirname "$0")/signal_helpers.sh"

# The lines of a multi-start's table: from its counts to its last optimum.
table() {
  awk '/^multi-start   .*: [0-9]+ starts, /{on=1} /^wrote/{on=0} on' "$1"
}

case "$KIND" in
  multistart)
    study=(solve brachistochrone --knots 301 --multistart 4 --seed 3)
    other=(solve brachistochrone --knots 301 --multistart 4 --seed 4)
    resume_jobs=(--jobs 2)
    cut_jobs=(--jobs 1)
    first_done=starts/000/outcome.json
    ;;
  sweep)
    study=(sweep mass_rail --knots 801 --param mass --from 0.6 --to 1.2 --steps 4 --mode lower)
    other=(sweep mass_rail --knots 801 --param mass --from 0.6 --to 1.3 --steps 4 --mode lower)
    first_done=points/001/outcome.json  # so the resumed point 2 starts from point 1's saved solution
    ;;
  pareto)
    study=(pareto mass_rail --knots 801 --objectives t_f,peak:force --points 4)
    other=(pareto mass_rail --knots 801 --objectives t_f,peak:force --points 5)
    first_done=points/001/outcome.json
    ;;
esac

"$COOPT" "${study[@]}" ${resume_jobs[@]+"${resume_jobs[@]}"} --out "$WORK/whole" > "$WORK/whole.log" 2>&1 ||
  fail "the uninterrupted study failed: $(tail -5 "$WORK/whole.log")"

start_in_background "$WORK/cut.log" "$COOPT" "${study[@]}" ${cut_jobs[@]+"${cut_jobs[@]}"} --out "$WORK/cut"
wait_until "$first_done" test -f "$WORK/cut/$first_done"
kill -INT "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] || fail "interrupted study: exit $code, expected 130 ($(tail -5 "$WORK/cut.log"))"
grep -q -- "--resume" "$WORK/cut.log" || fail "the interrupted study does not say how to resume"
for f in multistart.json sweep.csv pareto.csv solution.json; do
  [ -e "$WORK/cut/$f" ] && fail "the interrupted study wrote $f"
done
cp "$WORK/cut/$first_done" "$WORK/first_done.before"

"$COOPT" "${other[@]}" --resume "$WORK/cut" > "$WORK/other.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "resuming another study: exit $code, expected 2"
grep -q "another study" "$WORK/other.log" || fail "resuming another study: $(cat "$WORK/other.log")"
"$COOPT" "${study[@]}" --resume "$WORK/nowhere" > "$WORK/nowhere.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "resuming from an empty folder: exit $code, expected 2"

"$COOPT" "${study[@]}" ${resume_jobs[@]+"${resume_jobs[@]}"} --resume "$WORK/cut" > "$WORK/resumed.log" 2>&1 ||
  fail "the resumed study failed: $(tail -5 "$WORK/resumed.log")"
cmp -s "$WORK/cut/$first_done" "$WORK/first_done.before" || fail "the resume solved a finished point again"
case "$KIND" in
  multistart)
    grep -Eq "^resume +[1-3] of 4 starts already finished" "$WORK/resumed.log" || fail "no resume line: $(cat "$WORK/resumed.log")"
    table "$WORK/whole.log" > "$WORK/whole.table"
    table "$WORK/resumed.log" > "$WORK/resumed.table"
    [ -s "$WORK/whole.table" ] || fail "no table in $WORK/whole.log"
    cmp "$WORK/whole.table" "$WORK/resumed.table" || fail "the resumed table differs: $(diff "$WORK/whole.table" "$WORK/resumed.table")"
    cmp -s "$WORK/whole/solution.json" "$WORK/cut/solution.json" ||
      [ "$(json "$WORK/whole/solution.json" '.objective')" = "$(json "$WORK/cut/solution.json" '.objective')" ] ||
      fail "the resumed best solution differs"
    ;;
  sweep | pareto)
    grep -q "(finished before)" "$WORK/resumed.log" || fail "no point was kept: $(cat "$WORK/resumed.log")"
    without_wall_time "$WORK/whole/$KIND.csv" > "$WORK/whole.csv"
    without_wall_time "$WORK/cut/$KIND.csv" > "$WORK/resumed.csv"
    cmp "$WORK/whole.csv" "$WORK/resumed.csv" || fail "the resumed table differs: $(diff "$WORK/whole.csv" "$WORK/resumed.csv")"
    ;;
esac
echo "resume test ($KIND) passed"
