# drive: the time limit holds for each event. The first grounding and the first event are cheap; the
# second event makes every plan need a pigeon-hole proof (13 pigeons, 12 holes) that takes clingo
# far longer than the limit. The supervisor stops it and points at that event's line.
# (The choice rule is outside the constraint fragment: --allow-outside-fragment lets it through.)
source "$(dirname "$0")/limits_lib.sh"

cat >"$WORK/pigeons.lp" <<'LP'
pigeon(1..13). hole(1..12).
1 { at(P,H) : hole(H) } 1 :- pigeon(P), junction(2,roundabout).
:- at(P,H), at(Q,H), P < Q.
LP
printf '{"step": 1, "junction": "intersection"}\n{"step": 2, "junction": "roundabout"}\n' >"$WORK/events.jsonl"
run_case "drive: an event over the limit" 1 "events.jsonl:2:1" \
  "$HUMANAV" drive --allow-outside-fragment --constraints "$WORK/pigeons.lp" --events "$WORK/events.jsonl" -n 1 --time-limit 2
grep -qF "replanning after this event took longer than --time-limit 2 s (the limit of each event)" "$WORK/err" ||
  { fail "drive: the message does not name the per-event limit"; show; }
lines=$(wc -l <"$WORK/out")
[ "$lines" = 1 ] || { fail "drive: $lines output lines before the stopped event (wanted 1)"; show; }

# The same events as JSON diagnostics: the event's file and line are fields.
run_case "drive: JSON diagnostics of the stopped event" 1 '"line":2' \
  "$HUMANAV" drive --allow-outside-fragment --constraints "$WORK/pigeons.lp" --events "$WORK/events.jsonl" -n 1 --time-limit 2 \
  --diagnostics-format json

# plan with a long horizon: ends within its limit with a result or a limit diagnostic.
EXAMPLES="$(dirname "$0")/../../examples/paper"
never_a_signal "plan --horizon 1000" "$HUMANAV" plan --constraints "$EXAMPLES/ID1.dl" --horizon 1000 --time-limit 5
finish
