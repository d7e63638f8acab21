# clingo's comma heads (issue 16, item 5): `a, b :- c.` is the disjunction `a ; b` in clingo, with the
# clingo binary as the oracle: humanav reads it so, emits it as '|' / 'v' with the same answer sets,
# warns [comma-head] with the two-rule "and" as the fix-it (which clingo then solves as "and"); a ';'
# body behind a contradiction gets the note that ';' is 'and' and the one-rule-per-alternative fix-it.
. "$(dirname "$0")/lib.sh"
command -v "$CLINGO" >/dev/null 2>&1 || { echo "SKIP: no clingo binary ($CLINGO)"; exit 77; }

# answer_sets FILE: clingo's answer sets of FILE, one sorted line per set, the lines sorted.
answer_sets() {
  "$CLINGO" 0 --outf=2 "$1" 2>/dev/null | python3 -c '
import json, sys
doc = json.load(sys.stdin)
sets = sorted(" ".join(sorted(w["Value"])) for c in doc.get("Call", []) for w in c.get("Witnesses", []))
print(doc["Result"]); print("\n".join(sets))'
}
# same_answer_sets A B WHAT: clingo gives A and B the same answer sets.
same_answer_sets() {
  answer_sets "$1" >"$WORK/sets.a"
  answer_sets "$2" >"$WORK/sets.b"
  cmp -s "$WORK/sets.a" "$WORK/sets.b" || { fail "$3: answer sets differ"; diff "$WORK/sets.a" "$WORK/sets.b" | head; }
}
# apply_fixits JSON SOURCE OUT: applies the first diagnostic's fix-its of id $4 to SOURCE.
apply_fixits() {
  python3 - "$1" "$2" "$3" "$4" <<'PY'
import json, sys
doc, source, out, wanted = json.load(open(sys.argv[1])), open(sys.argv[2]).read(), sys.argv[3], sys.argv[4]
lines = source.split("\n")
def offset(line, column): return sum(len(l) + 1 for l in lines[:line - 1]) + column - 1
d = next(d for d in doc["diagnostics"] if d["id"] == wanted and d["fixits"])
for f in sorted(d["fixits"], key=lambda f: (f["line"], f["column"]), reverse=True):
    a, b = offset(f["line"], f["column"]), offset(f["end_line"], f["end_column"])
    source = source[:a] + f["replacement"] + source[b:]
open(out, "w").write(source)
PY
}

# 1. Two answer sets, as clingo reads it, through emit --to clingo and through DLV and back.
printf 'c.\na, b :- c.\n' > "$WORK/comma.lp"
answer_sets "$WORK/comma.lp" > "$WORK/oracle"
expect_contains "$WORK/oracle" "a c"
expect_contains "$WORK/oracle" "b c"
expect_exit 0 "$HUMANAV" emit --to clingo "$WORK/comma.lp"
cp "$WORK/out" "$WORK/comma.clingo.lp"
expect_contains "$WORK/comma.clingo.lp" "a | b :- c."
same_answer_sets "$WORK/comma.lp" "$WORK/comma.clingo.lp" "emit --to clingo"
expect_exit 0 "$HUMANAV" emit --to dlv "$WORK/comma.lp"
cp "$WORK/out" "$WORK/comma.dl"
expect_contains "$WORK/comma.dl" "a v b :- c."
expect_exit 0 "$HUMANAV" emit --from dlv --to clingo "$WORK/comma.dl"
cp "$WORK/out" "$WORK/comma.back.lp"
same_answer_sets "$WORK/comma.lp" "$WORK/comma.back.lp" "DLV and back"

# 2. The warning, its fix-it, and the fixed program means "and" for clingo.
printf 'step(1..3).\ncross_left(1), slow(1) :- step(1).\n' > "$WORK/and.lp"
expect_exit 0 "$HUMANAV" check --format json "$WORK/and.lp"
cp "$WORK/out" "$WORK/and.json"
expect_contains "$WORK/and.json" '"id":"comma-head"'
expect_contains "$WORK/and.json" "this rule derives 'cross_left(1)' or 'slow(1)', not both"
expect_contains "$WORK/and.json" '"replacement":"cross_left(1) :- step(1).\nslow(1) :- step(1)."'
apply_fixits "$WORK/and.json" "$WORK/and.lp" "$WORK/and.fixed.lp" comma-head
answer_sets "$WORK/and.fixed.lp" > "$WORK/fixed.sets"
expect_contains "$WORK/fixed.sets" "cross_left(1) slow(1) step(1) step(2) step(3)"
expect_exit 0 "$HUMANAV" check "$WORK/and.fixed.lp"
expect_lacks "$WORK/err" "comma-head"
# Comparison heads with commas (`X="a", Y="b" :- ...`): the same answer sets after emit.
printf 'p(1..2).\nX=1, X=2 :- p(X).\n' > "$WORK/cmp.lp"
expect_exit 0 "$HUMANAV" emit --to clingo "$WORK/cmp.lp"
cp "$WORK/out" "$WORK/cmp.clingo.lp"
same_answer_sets "$WORK/cmp.lp" "$WORK/cmp.clingo.lp" "comparison comma head"

# 3. After a condition the comma continues the condition: no warning, and clingo agrees.
printf 'c.\nb :- c.\na : c, b :- c.\n' > "$WORK/cond.lp"
expect_exit 0 "$HUMANAV" check "$WORK/cond.lp"
expect_lacks "$WORK/err" "comma-head"
expect_exit 0 "$HUMANAV" emit --to clingo "$WORK/cond.lp"
cp "$WORK/out" "$WORK/cond.clingo.lp"
same_answer_sets "$WORK/cond.lp" "$WORK/cond.clingo.lp" "conditional head"

# 4. Hostile: a head of 20 000 atoms gets one short message and no 240 KB fix-it.
python3 -c "print('c.'); print(', '.join('a%d' % i for i in range(20000)) + ' :- c.')" > "$WORK/huge.lp"
expect_exit 0 "$HUMANAV" check --format json "$WORK/huge.lp"
expect_contains "$WORK/out" "this rule derives one of 'a0', 'a1', 'a2' and 19997 more, not all 20000"
expect_contains "$WORK/out" '"fixits":[]'

# 5. ';' in a body behind a contradiction: the note and Prolog's "or" as the fix-it, which leaves a plan.
printf 'ok :- cross_straight(1) ; cross_right(1).\n:- not ok.\n' > "$WORK/semi.lp"
expect_exit 1 "$HUMANAV" check --kb builtin --format json "$WORK/semi.lp"
cp "$WORK/out" "$WORK/semi.json"
expect_contains "$WORK/semi.json" "';' between body literals is 'and' in clingo: 'ok' holds only when all of its body holds at once"
expect_contains "$WORK/semi.json" '"replacement":"ok :- cross_straight(1).\nok :- cross_right(1)."'
apply_fixits "$WORK/semi.json" "$WORK/semi.lp" "$WORK/semi.fixed.lp" contradiction
expect_exit 0 "$HUMANAV" check --kb builtin "$WORK/semi.fixed.lp"
expect_lacks "$WORK/err" "contradiction"

exit $((FAILURES > 0))
