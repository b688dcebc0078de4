#!/usr/bin/env bash
# A resumed sweep starts its next point from a converged but unverified point's saved
# iterate (points/NNN/failed.json) and multipliers, as the uninterrupted run started it from
# memory (cli.resume_unverified): on the bat, the alpha_m points below 30 g converge but cross
# a joint limit between the knots. The cut is made by hand, so nothing depends on timing:
# the last two points' outcome.json are removed, as if they had never finished.
# Run by ctest as: resume_unverified_test.sh <coopt binary> <work folder>
set -u
COOPT=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
. "$(dirname "$0")/signal_helpers.sh"  # fail, without_wall_time
export COOPT_STUDY_PLOT_SCRIPT=/dev/null  # the table is tested here, not the figure

study=(sweep bat_perch --param alpha_m --from 0.030 --to 0.020 --steps 4)
"$COOPT" "${study[@]}" --out "$WORK/whole" > "$WORK/whole.log" 2>&1
code=$?
[ "$code" -eq 3 ] || fail "the sweep: exit $code, expected 3 (converged, not all verified): $(tail -5 "$WORK/whole.log")"
[ -f "$WORK/whole/points/001/failed.json" ] && [ ! -e "$WORK/whole/points/001/solution.json" ] ||
  fail "point 1 is not a converged but unverified point: $(cat "$WORK/whole.log")"
grep -Eq "^ *2 .*NOT verified +\(from 1\)$" "$WORK/whole.log" || fail "point 2 did not start from point 1: $(cat "$WORK/whole.log")"

cp -r "$WORK/whole" "$WORK/cut"
rm "$WORK/cut/points/002/outcome.json" "$WORK/cut/points/003/outcome.json"
"$COOPT" "${study[@]}" --resume "$WORK/cut" > "$WORK/resumed.log" 2>&1
code=$?
[ "$code" -eq 3 ] || fail "the resumed sweep: exit $code, expected 3: $(tail -5 "$WORK/resumed.log")"
[ "$(grep -c "(finished before)" "$WORK/resumed.log")" -eq 2 ] || fail "points 0 and 1 were not kept: $(cat "$WORK/resumed.log")"
grep -Eq "^ *2 .*\(from 1\)$" "$WORK/resumed.log" || fail "the resumed point 2 did not start from point 1"
without_wall_time "$WORK/whole/sweep.csv" > "$WORK/whole.csv"
without_wall_time "$WORK/cut/sweep.csv" > "$WORK/resumed.csv"
cmp "$WORK/whole.csv" "$WORK/resumed.csv" || fail "the resumed table differs: $(diff "$WORK/whole.csv" "$WORK/resumed.csv")"

# Without point 1's iterate on disk, point 1 is solved again rather than started from.
cp -r "$WORK/whole" "$WORK/lost"
rm "$WORK/lost/points/001/failed.json" "$WORK/lost/points/002/outcome.json" "$WORK/lost/points/003/outcome.json"
"$COOPT" "${study[@]}" --resume "$WORK/lost" > "$WORK/lost.log" 2>&1
[ "$(grep -c "(finished before)" "$WORK/lost.log")" -eq 1 ] || fail "a point without its iterate was kept: $(cat "$WORK/lost.log")"
without_wall_time "$WORK/lost/sweep.csv" > "$WORK/lost.csv"
cmp "$WORK/whole.csv" "$WORK/lost.csv" || fail "the table after re-solving point 1 differs"
echo "resume test (unverified points) passed"
