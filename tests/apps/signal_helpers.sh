# Helpers for the signal and resume tests (bash): start a command in the background, wait for what it
# writes, read JSON fields. Every wait has a deadline, so a hung run fails instead of hanging.

fail() {
  echo "FAIL: $*" >&2
  [ -n "${pid:-}" ] && kill -KILL "$pid" 2>/dev/null
  exit 1
}

# start_in_background LOG COMMAND...: sets pid; stdout and stderr go to LOG.
start_in_background() {
  local log=$1
  shift
  "$@" > "$log" 2>&1 &
  pid=$!
}

# wait_until DESCRIPTION COMMAND...: polls COMMAND every 20 ms for up to 120 s.
wait_until() {
  local what=$1
  shift
  for _ in $(seq 6000); do
    "$@" && return 0
    kill -0 "$pid" 2>/dev/null || fail "the run ended before $what"
    sleep 0.02
  done
  fail "timed out waiting for $what"
}

# handles_sigint PID: the process catches SIGINT (bit 2 of SigCgt in /proc/PID/status), so
# a signal sent now reaches its handler rather than killing it.
handles_sigint() {
  local mask
  mask=$(awk '/^SigCgt:/{print $2}' "/proc/$1/status" 2>/dev/null) || return 1
  [ -n "$mask" ] && (( (16#$mask >> 1) & 1 ))
}

# wait_for_iteration LOG K: Ipopt has printed its iteration K line (print_level 5).
wait_for_iteration() {
  wait_until "iteration $2" grep -Eq "^ *$2 +-?[0-9]\.[0-9]+e[-+][0-9]+ " "$1"
}

# json FILE EXPR: a field of a JSON file, e.g. '.solver.status' or 'len(.t)'.
json() {
  python3 - "$1" "$2" <<'PY'
import json, re, sys
data = json.load(open(sys.argv[1]))
expr = sys.argv[2]
length = expr.startswith("len(")
path = expr[4:-1] if length else expr
value = data
for key in filter(None, path.split(".")):
    value = value[int(key)] if isinstance(value, list) else value[key]
print(len(value) if length else value)
PY
}

expect_json() {
  local got
  got=$(json "$1" "$2") || fail "$1: cannot read $2"
  [ "$got" = "$3" ] || fail "$1: $2 is '$got', expected '$3'"
}

# A CSV without its wall_time column (no two runs take the same time).
without_wall_time() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
drop = rows[0].index("wall_time")
for row in rows:
    print(",".join(v for i, v in enumerate(row) if i != drop))
PY
}
