# `humanav gate`: constraints that fix the maneuver at each junction pass; the paper's Listing 1
# ("exactly one left/straight/right", in order) passes on exactly three junctions (--horizon 3) and
# fails on every longer route; the reversed ID1 and the Groq-style contradiction fail with the
# reason; JSON and SARIF reports; usage errors.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
PAPER="$ROOT/examples/paper"
# Left at junction 1, straight at 2, right at 3: right on every route length and sensor report.
POSITIONAL="$WORK/positional.dl"
printf ':- not cross_left(1).\n:- not cross_straight(2).\n:- not cross_right(3).\n' > "$POSITIONAL"

expect_exit 0 "$HUMANAV" gate --constraints "$POSITIONAL" --expect left,straight,right
expect_contains "$WORK/out" "gate: passed"
expect_contains "$WORK/out" "meaning    passed"
expect_contains "$WORK/out" "for routes of 3 or more junctions and every sensor report (verdict: correct)"

# Listing 1 means left,straight,right on a route of exactly three junctions only: on four, it
# admits a U-turn at 3 and the right at 4, and it excludes a second right at 4.
expect_exit 0 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --expect left,straight,right --horizon 3
expect_contains "$WORK/out" "gate: passed"
expect_contains "$WORK/out" "meaning    passed   the constraints mean left,straight,right for routes of exactly 3 junctions"
expect_contains "$WORK/out" "(verdict: correct)"
expect_exit 1 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --expect left,straight,right
expect_contains "$WORK/out" "meaning    FAILED"
expect_contains "$WORK/out" "verdict: wrong on a route of 4 junctions"
expect_contains "$WORK/out" "counterexample (admitted, breaks the sequence) on 4 junctions:"
expect_contains "$WORK/out" "missing (intended, excluded) on 4 junctions:"

# Reversed order: parses, is consistent, but means something else.
expect_exit 1 "$HUMANAV" gate --constraints "$PAPER/ID1-reversed.dl" --expect left,straight,right
expect_contains "$WORK/out" "gate: FAILED (1 of 4 stages failed)"
expect_contains "$WORK/out" "consistent passed"
expect_contains "$WORK/out" "meaning    FAILED"
expect_contains "$WORK/out" "verdict: wrong"
expect_contains "$WORK/out" "counterexample (admitted, breaks the sequence) on 3 junctions: 1 intersection: right"

# Groq-style: straight and right both demanded at junction 1 leaves no plan.
expect_exit 1 "$HUMANAV" gate --constraints "$PAPER/ID0-contradiction.dl" --expect straight,right
expect_contains "$WORK/out" "consistent FAILED"
expect_contains "$WORK/out" "no plan with the knowledge base; smallest conflicting set:"
expect_contains "$WORK/out" "ID0-contradiction.dl:3: :- not cross_straight(1)."
expect_contains "$WORK/out" "ID0-contradiction.dl:5: :- not cross_right(1)."
expect_contains "$WORK/out" "[contradiction]"

# JSON: the documented shape.
expect_exit 1 "$HUMANAV" gate --format json --constraints "$PAPER/ID1-reversed.dl" --expect left,straight,right
expect_json "$WORK/out"
if have_python; then
  python3 - "$WORK/out" <<'PY' || fail "gate JSON differs from the documented shape"
import json, sys
doc = json.load(open(sys.argv[1]))
assert set(doc) == {"passed", "stages", "diagnostics"}, set(doc)
assert doc["passed"] is False
names = [s["name"] for s in doc["stages"]]
assert names == ["parse", "lint", "consistent", "meaning"], names
for s in doc["stages"]:
    assert {"name", "passed", "detail"} <= set(s), s
meaning = doc["stages"][3]
assert meaning["passed"] is False and meaning["detail"][0]["verdict"] == "wrong", meaning
PY
fi
expect_exit 0 "$HUMANAV" gate --format json --constraints "$POSITIONAL" --expect left,straight,right
expect_contains "$WORK/out" '"passed": true'

# Without --expect there is no meaning stage.
expect_exit 0 "$HUMANAV" gate --horizon 2 --constraints "$PAPER/ID2.dl"
if grep -q "meaning" "$WORK/out"; then fail "a meaning stage without --expect"; fi

# The target dialect: ID1 is DLV; read as clingo its #count{...} spacing is fine but DLV-only
# syntax is not. A DLV disjunction fails the parse stage for clingo.
printf 'cross_left(1) v cross_right(1) :- step(1).\n' > "$WORK/disj.dl"
expect_exit 1 "$HUMANAV" gate --to clingo --constraints "$WORK/disj.dl"
expect_contains "$WORK/out" "parse      FAILED"
expect_contains "$WORK/out" "lint       skipped"

# -Werror: a warning fails the lint stage. A constraint that can never fire (no landmark is reported).
printf ':- not cross_left(1).\n:- cross_right(T), landmark(T, gas_station).\n' > "$WORK/vacuous.lp"
expect_exit 0 "$HUMANAV" gate --horizon 3 --constraints "$WORK/vacuous.lp"
expect_contains "$WORK/out" "[vacuous-constraint]"
expect_exit 1 "$HUMANAV" gate -Werror --horizon 3 --constraints "$WORK/vacuous.lp"
expect_contains "$WORK/out" "lint       FAILED"

# Scenarios: consistent in each one; a roundabout-only "exit 5" cannot happen.
expect_exit 0 "$HUMANAV" gate --constraints "$POSITIONAL" --expect left,straight,right \
  --scenario "$ROOT/examples/scenarios/roundabout-ahead.jsonl"
expect_contains "$WORK/out" "gate: passed"

# --instruction: the intended sequence from the built-in compiler; the reversed order fails meaning.
ID1_TEXT="Turn left at the next junction, then go straight, then turn right."
expect_exit 0 "$HUMANAV" gate --constraints "$POSITIONAL" --instruction "$ID1_TEXT"
expect_contains "$WORK/out" "meaning    passed   the constraints mean left,straight,right for routes of 3 or more junctions"
expect_contains "$WORK/out" "(verdict: correct)"
expect_exit 1 "$HUMANAV" gate --constraints "$PAPER/ID1-reversed.dl" --instruction "$ID1_TEXT"
expect_contains "$WORK/out" "meaning    FAILED"
# An instruction it cannot read: its diagnostics, exit 1, no stage run.
expect_exit 1 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --instruction "turn lfet at the next junction"
expect_contains "$WORK/out" "[instruction-syntax]"
expect_exit 2 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --instruction "turn left" --expect left

# Usage errors: exit 2.
expect_exit 2 "$HUMANAV" gate
expect_exit 2 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --expect sideways
expect_exit 2 "$HUMANAV" gate --constraints "$WORK/missing.dl"
expect_exit 2 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --horizon many
expect_exit 2 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --expect left,straight,right --horizon 2
expect_exit 2 "$HUMANAV" gate --constraints "$PAPER/ID1.dl" --scenario "$WORK/missing.jsonl"
expect_exit 2 "$HUMANAV" gate --constraints "$WORK"

finish
