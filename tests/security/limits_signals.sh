# SIGTERM (and a dead supervisor) during a long solve, during grounding and during a drive; the
# drive's time limit is per event, and waiting for events is not limited.
source "$(dirname "$0")/limits_lib.sh"
EXAMPLES="$(dirname "$0")/../../examples/paper"

# start_bg CMD...: runs CMD in the background with stdout/stderr in $WORK/out, $WORK/err; sets PID.
start_bg() { "$@" >"$WORK/out" 2>"$WORK/err" </dev/null & PID=$!; }

# wait_bounded: waits for $PID at most HANG_BOUND seconds (then kills it and fails); sets GOT.
wait_bounded() {
  local waited=0
  while kill -0 "$PID" 2>/dev/null && [ "$waited" -lt "$((HANG_BOUND * 10))" ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  if kill -0 "$PID" 2>/dev/null; then
    kill -KILL "$PID"
    fail "still running after the hang bound of ${HANG_BOUND}s"
  fi
  wait "$PID"
  GOT=$?
}

expect_got() { [ "$GOT" = "$1" ] && echo "ok: $2" || { fail "$2: exit $GOT (wanted $1)"; show; }; }

# A search with about a million models, interrupted: the models so far and clingo's summary.
printf '{a;b;c;d;e;f;g;h;i;j;k;l;m;n;o;p;q;r;s;t}.\n' >"$WORK/many.lp"
start_bg "$HUMANAV" solve -n 0 --time-limit 0 "$WORK/many.lp"
sleep 1
kill -TERM "$PID"
wait_bounded
expect_got 3 "SIGTERM during a search exits 3"
grep -qF "Answer: 1" "$WORK/out" || fail "the interrupted search printed no models"
grep -qF "INTERRUPTED  : 1" "$WORK/out" || { fail "no 'INTERRUPTED  : 1' in the summary"; show; }
tail -1 "$WORK/out" | grep -q '^Time ' || fail "the summary is cut: $(tail -1 "$WORK/out")"
grep -qF "interrupted by SIGTERM" "$WORK/err" || fail "stderr does not say SIGTERM"

# The same as JSON: one complete document with clingo's "INTERRUPTED": 1.
start_bg "$HUMANAV" solve -n 0 --time-limit 0 --format json "$WORK/many.lp"
sleep 1
kill -TERM "$PID"
wait_bounded
expect_got 3 "SIGTERM during a search, JSON output"
if command -v python3 >/dev/null; then
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["INTERRUPTED"] == 1' "$WORK/out" ||
    fail "the interrupted JSON output is not one document with INTERRUPTED"
fi

# During grounding nothing can be printed: the child is stopped, the status is still 3.
printf 'p(1..100000).\nq(X,Y) :- p(X), p(Y).\n' >"$WORK/join.lp"
start_bg "$HUMANAV" solve --time-limit 0 --memory-limit 0 "$WORK/join.lp"
sleep 1
kill -TERM "$PID"
wait_bounded
expect_got 3 "SIGTERM during grounding exits 3"
grep -qF "interrupted by SIGTERM while grounding and solving" "$WORK/err" || { fail "no interruption message"; show; }

# A supervisor killed with SIGKILL takes its child with it (PR_SET_PDEATHSIG).
start_bg "$HUMANAV" solve --time-limit 0 --memory-limit 0 "$WORK/join.lp"
sleep 1
CHILD=$(pgrep -P "$PID" | head -1)
kill -KILL "$PID"
wait "$PID" 2>/dev/null
if [ -n "$CHILD" ]; then
  for _ in $(seq 50); do kill -0 "$CHILD" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$CHILD" 2>/dev/null && { fail "the child $CHILD outlived its supervisor"; kill -KILL "$CHILD"; } ||
    echo "ok: the child died with its supervisor"
else
  fail "no child process found under the supervisor"
fi

# drive on standard input: waiting for the next event is not limited (two seconds between events
# with --time-limit 1), and SIGTERM while it waits ends it between two complete lines.
mkfifo "$WORK/events"
"$HUMANAV" drive --constraints "$EXAMPLES/ID1.dl" --events - --time-limit 1 <"$WORK/events" >"$WORK/out" 2>"$WORK/err" &
PID=$!
exec 3>"$WORK/events"
echo '{"step": 1, "junction": "intersection"}' >&3
sleep 2
echo '{"step": 2, "junction": "roundabout"}' >&3
sleep 2
kill -TERM "$PID"
wait_bounded
exec 3>&-
expect_got 3 "SIGTERM to a drive waiting for events exits 3"
lines=$(wc -l <"$WORK/out")
[ "$lines" = 2 ] || { fail "drive printed $lines lines (wanted 2: one per event, idle time not limited)"; show; }
if command -v python3 >/dev/null; then
  python3 -c 'import json,sys; [json.loads(l) for l in open(sys.argv[1])]' "$WORK/out" || fail "a drive line is cut"
fi
grep -qF "solver-timeout" "$WORK/err" && fail "drive timed out while it waited for events"
finish
