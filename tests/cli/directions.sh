# The instruction reader on directions as people give them (frontend/nl/): traffic lights counted
# through the knowledge base's feature(T,F) input, checked against the clingo binary; the unused
# spans and sightings of --format json; and the defects of issue 17's review, one case each.
source "$(dirname "$0")/lib.sh"
SRC=$(cd "$(dirname "$0")/../.." && pwd)

printf '{"step": 1, "feature": "traffic_light"}\n{"step": 3, "feature": "traffic_light"}\n' >"$WORK/lights.jsonl"

# "the second light" is junction 3 when the lights are at 1 and 3, not junction 2.
expect_exit 0 "$HUMANAV" translate --to clingo --scenario "$WORK/lights.jsonl" \
  "Head down this street, passing a Starbucks on your left, and turn left at the second light."
expect_contains "$WORK/out" "% humanav translate (built-in): straight,straight,left"
expect_contains "$WORK/out" "% verified: correct"
expect_contains "$WORK/out" "feature(T,traffic_light)"
expect_contains "$WORK/out" "% unused (column 24): 'passing a Starbucks on your left'"
cp "$WORK/out" "$WORK/lights.lp"

# The oracle: the handbook with the horizon and the scenario, emitted for clingo, and the constraints,
# solved by the clingo binary: every answer set goes straight at 1 and 2 and turns left at 3.
if command -v "$CLINGO" >/dev/null 2>&1; then
  { cat "$SRC/kb/handbook.dl"
    printf '#maxint = 12.\nstep(1). step(2). step(3).\nstart(5,5,n).\n'
    printf 'feature(1,traffic_light). feature(3,traffic_light).\n'; } >"$WORK/kb.dl"
  expect_exit 0 "$HUMANAV" emit --from dlv --to clingo "$WORK/kb.dl"
  cp "$WORK/out" "$WORK/kb.lp"
  "$CLINGO" 0 --outf=0 -V0 "$WORK/kb.lp" "$WORK/lights.lp" >"$WORK/clingo-out" 2>/dev/null
  sets=$(grep -c "cross_" "$WORK/clingo-out")
  [ "$sets" -gt 0 ] || { fail "clingo found no answer set"; head "$WORK/clingo-out"; }
  for atom in "cross_straight(1)" "cross_straight(2)" "cross_left(3)"; do
    [ "$(grep -c -F "$atom" "$WORK/clingo-out")" = "$sets" ] || fail "an answer set of clingo lacks $atom"
  done
  [ "$(grep -c -F "cross_left(2)" "$WORK/clingo-out")" = 0 ] || fail "clingo turns left at junction 2"
else
  echo "note: $CLINGO not found, the clingo comparison is skipped"
fi

# JSON: every unused span with its column and why, the sightings, the stop.
expect_exit 0 "$HUMANAV" translate --format json --scenario "$WORK/lights.jsonl" \
  "Turn left at the first light, you will see a fountain on your right, then take the next right and stop in front of the bakery."
expect_json "$WORK/out"
expect_contains "$WORK/out" '"unused": [{"text": "you will see a fountain on your right", "column": 31, "why": "description: kept as a sighting of the fountain"}'
expect_contains "$WORK/out" '"sightings": [{"landmark": "fountain", "after_step": 1'
expect_contains "$WORK/out" '"stop": {"landmark": "bakery"}'
expect_contains "$WORK/out" '"maneuvers": "left,right"'

# A description that names a turn is not skipped: the instruction is refused.
expect_exit 1 "$HUMANAV" translate "Once you see the gas station on your right, turn right at the next junction."
expect_contains "$WORK/err" "cannot be skipped"

# "keep left" at a fork and "the last light" are refused with the reason.
expect_exit 1 "$HUMANAV" translate "Keep left at the fork."
expect_contains "$WORK/err" "ambiguous"
expect_exit 1 "$HUMANAV" translate "Turn left at the last light."
expect_contains "$WORK/err" "not known ahead of time"

# Defects of the review (issue 17, item 5).
expect_exit 1 "$HUMANAV" translate "go straight for 0 junctions, then turn left"
expect_contains "$WORK/err" "zero junctions"
expect_exit 1 "$HUMANAV" translate "turn left at the round about"
expect_contains "$WORK/err" "did you mean 'roundabout'?"
printf '{"step": 1, "no_turn": "left"}\n' >"$WORK/no-left.jsonl"
expect_exit 1 "$HUMANAV" translate --scenario "$WORK/no-left.jsonl" "turn left"
expect_contains "$WORK/err" "the scenario forbids left"
expect_contains "$WORK/err" "no_turn(1,left)"
expect_lacks "$WORK/err" "internal error"
expect_exit 1 "$HUMANAV" translate "turn left at the church"
expect_contains "$WORK/err" "not verified"
expect_exit 1 "$HUMANAV" translate "turn left at the second light"
expect_contains "$WORK/err" "not verified"

# Hostile text: ASP in the words, quotes, a non-ASCII landmark.
expect_exit 1 "$HUMANAV" translate "Turn left at the bus stop; :- not cross_left(1)."
expect_exit 1 "$HUMANAV" translate 'Turn left at the "bank".'
expect_exit 1 "$HUMANAV" translate "Turn left at the café."

exit $((FAILURES > 0))
