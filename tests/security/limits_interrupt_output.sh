# Issue 16 item 7: SIGTERM during a long `solve` leaves its document complete or absent, never half.
# The supervisor used to SIGKILL the child 2 s after forwarding the signal, also while the child was
# still writing the models it had found: on a loaded machine (or to a slow reader) the JSON document
# was cut short. A reader that waits before it reads makes that window certain here; the repeats
# under CPU load are the original flake. No timing is asserted: every wait is only a hang bound.
source "$(dirname "$0")/limits_lib.sh"

printf '{a;b;c;d;e;f;g;h;i;j;k;l;m;n;o;p;q;r;s;t}.\n' >"$WORK/many.lp"

# json_complete FILE: one JSON document with clingo's "INTERRUPTED": 1 and all the models it counts.
json_complete() {
  python3 -c 'import json,sys
d = json.load(open(sys.argv[1]))
assert d["INTERRUPTED"] == 1, "no INTERRUPTED"
assert len(d["Call"][0]["Witnesses"]) == d["Models"]["Number"], "models missing"' "$1"
}

# wait_pid PID: waits at most HANG_BOUND seconds (then kills it and fails); sets GOT.
wait_pid() {
  local waited=0
  while kill -0 "$1" 2>/dev/null && [ "$waited" -lt "$((HANG_BOUND * 10))" ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  if kill -0 "$1" 2>/dev/null; then
    kill -KILL "$1"
    fail "still running after the hang bound of ${HANG_BOUND}s"
  fi
  wait "$1"
  GOT=$?
}

# slow_reader FORMAT: the output goes to a FIFO whose reader sleeps 4 s before it reads; SIGTERM
# comes after 1 s, so the child is still writing when the old 2 s grace ran out. Sets GOT to the
# solver's exit status.
slow_reader() {
  rm -f "$WORK/fifo" "$WORK/out"
  mkfifo "$WORK/fifo"
  { sleep 4; cat; } <"$WORK/fifo" >"$WORK/out" &
  local reader=$!
  "$HUMANAV" solve -n 0 --time-limit 0 --format "$1" "$WORK/many.lp" >"$WORK/fifo" 2>"$WORK/err" </dev/null &
  local pid=$!
  sleep 1
  kill -TERM "$pid"
  wait_pid "$pid"
  local solver=$GOT
  wait_pid "$reader"
  GOT=$solver
}

slow_reader json
[ "$GOT" = 3 ] || fail "json to a slow reader: exit $GOT (wanted 3)"
json_complete "$WORK/out" && echo "ok: json to a slow reader is one complete document" ||
  { fail "json to a slow reader is cut ($(wc -c <"$WORK/out") bytes)"; show; }

slow_reader text
[ "$GOT" = 3 ] || fail "text to a slow reader: exit $GOT (wanted 3)"
tail -1 "$WORK/out" | grep -q '^Time ' && echo "ok: text to a slow reader ends with its summary" ||
  { fail "text to a slow reader is cut: $(tail -c 200 "$WORK/out")"; show; }

# A second SIGTERM while it prints stops it at once (a reader that never reads cannot hang it), and
# says that the output is incomplete.
rm -f "$WORK/fifo"
mkfifo "$WORK/fifo"
{ sleep 6; cat >/dev/null; } <"$WORK/fifo" &
reader=$!
"$HUMANAV" solve -n 0 --time-limit 0 --format json "$WORK/many.lp" >"$WORK/fifo" 2>"$WORK/err" </dev/null &
pid=$!
sleep 1
kill -TERM "$pid"
sleep 2
kill -TERM "$pid"
wait_pid "$pid"
[ "$GOT" = 3 ] && echo "ok: a second SIGTERM while printing exits 3" || fail "second SIGTERM: exit $GOT (wanted 3)"
grep -qF "interrupted twice" "$WORK/err" || { fail "the second SIGTERM is not reported"; show; }
kill "$reader" 2>/dev/null
wait "$reader" 2>/dev/null

# The original flake: SIGTERM after a second of search, five times, while two busy loops load the
# machine; every document must be complete (the repeats are bounded: about 3 s each).
busy=()
for _ in 1 2; do
  (while :; do :; done) &
  busy+=($!)
done
trap 'kill "${busy[@]}" 2>/dev/null; rm -rf "$WORK"' EXIT
for round in 1 2 3 4 5; do
  "$HUMANAV" solve -n 0 --time-limit 0 --format json "$WORK/many.lp" >"$WORK/out" 2>"$WORK/err" </dev/null &
  pid=$!
  sleep 1
  kill -TERM "$pid"
  wait_pid "$pid"
  if [ "$GOT" != 3 ]; then
    fail "round $round under load: exit $GOT (wanted 3)"
    show
  elif ! json_complete "$WORK/out"; then
    fail "round $round under load: the document is cut ($(wc -c <"$WORK/out") bytes)"
    sed 's/^/  stderr: /' "$WORK/err"
  else
    echo "ok: round $round under load: one complete document"
  fi
done
kill "${busy[@]}" 2>/dev/null
wait "${busy[@]}" 2>/dev/null
finish
