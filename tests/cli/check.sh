# `humanav check`: exit codes, standard input, LLM replies, text and JSON diagnostics.
. "$(dirname "$0")/lib.sh"
printf 'cross_left(1).\n:- cross_left(T), not step(T).\nstep(1..3).\n' > "$WORK/good.lp"
printf 'a :- b\nb.\n' > "$WORK/bad.lp"
cat > "$WORK/reply.md" <<'REPLY'
Sure, here are the rules you asked for:

```asp
step(1..3).
a :- b
b.
```

They make the car turn left.
REPLY

expect_exit 0 "$HUMANAV" check "$WORK/good.lp"
expect_empty "$WORK/out"
expect_exit 1 "$HUMANAV" check "$WORK/bad.lp"
expect_contains "$WORK/out" "bad.lp:"
expect_contains "$WORK/out" "error:"
# Several files: one bad file makes the whole run fail; the good one is still read.
expect_exit 1 "$HUMANAV" check "$WORK/good.lp" "$WORK/bad.lp"

# Standard input.
expect_exit_stdin 0 "$WORK/good.lp" "$HUMANAV" check -
expect_exit_stdin 1 "$WORK/bad.lp" "$HUMANAV" check -
expect_contains "$WORK/out" "<stdin>:"

# An LLM reply: diagnostics at the reply's own lines (the missing '.' is in reply line 5, so the
# error is reported on line 5 or, like clingo, where the next statement begins on line 6).
expect_exit 1 "$HUMANAV" check "$WORK/reply.md"
grep -qE 'reply\.md:(5|6):' "$WORK/out" || { fail "reply diagnostics not at the reply's lines"; cat "$WORK/out"; }
expect_exit_stdin 1 "$WORK/reply.md" "$HUMANAV" check -
grep -qE '<stdin>:(5|6):' "$WORK/out" || { fail "stdin reply not detected"; cat "$WORK/out"; }
expect_exit_stdin 1 "$WORK/reply.md" "$HUMANAV" check --reply -
printf 'I cannot help with that request, sorry about it.\n' > "$WORK/nocode.md"
expect_exit 1 "$HUMANAV" check "$WORK/nocode.md"
expect_contains "$WORK/out" "[no-code-in-reply]"

# JSON: valid, with exactly the documented fields.
expect_exit 1 "$HUMANAV" check --format json "$WORK/bad.lp"
expect_json "$WORK/out"
expect_contains "$WORK/out" '"diagnostics"'
expect_contains "$WORK/out" '"errors": '
expect_contains "$WORK/out" '"warnings": '
if have_python; then
  python3 - "$WORK/out" <<'PY' || fail "JSON fields differ from the documented ones"
import json, sys
doc = json.load(open(sys.argv[1]))
assert set(doc) == {"diagnostics", "errors", "warnings"}, set(doc)
assert doc["errors"] >= 1
fields = {"id", "severity", "file", "line", "column", "end_line", "end_column", "message", "notes", "fixits"}
for d in doc["diagnostics"]:
    assert set(d) == fields, set(d) ^ fields
    assert d["file"].endswith("bad.lp") and isinstance(d["line"], int)
    for f in d["fixits"]:
        assert set(f) == {"line", "column", "end_line", "end_column", "replacement"}, set(f)
PY
fi
expect_exit 0 "$HUMANAV" check --format json "$WORK/good.lp"
expect_json "$WORK/out"
expect_contains "$WORK/out" '"errors": 0'

# -Werror turns a warning into an error (an empty file warns [empty-input]).
: > "$WORK/empty.lp"
expect_exit 0 "$HUMANAV" check "$WORK/empty.lp"
expect_contains "$WORK/out" "[empty-input]"
expect_exit 1 "$HUMANAV" check -Werror "$WORK/empty.lp"
expect_exit 1 "$HUMANAV" check -Werror=empty-input "$WORK/empty.lp"
expect_exit 0 "$HUMANAV" check --no-warn=empty-input "$WORK/empty.lp"
expect_empty "$WORK/out"
# The check flags (issue 9): --kb, --horizon, --to, --passes none, --time-passes.
printf ':- not go_straight(2).\n' > "$WORK/kb.lp"
expect_exit 0 "$HUMANAV" check "$WORK/kb.lp"                 # without --kb: a warning
expect_contains "$WORK/out" "[undefined-predicate]"
expect_exit 1 "$HUMANAV" check --kb builtin "$WORK/kb.lp"    # with --kb: an error, and the KB's name
expect_contains "$WORK/out" "did you mean 'cross_straight/1'?"
expect_exit 0 "$HUMANAV" check --passes none "$WORK/kb.lp"  # parse only
expect_empty "$WORK/out"
expect_exit 2 "$HUMANAV" check --kb "$WORK" "$WORK/kb.lp"    # a directory is no knowledge base
expect_exit 2 "$HUMANAV" check --kb "$WORK/none.dl" "$WORK/kb.lp"
expect_exit 2 "$HUMANAV" check --horizon 0 "$WORK/kb.lp"
expect_exit 2 "$HUMANAV" check --horizon 99999999999999999999 "$WORK/kb.lp"
expect_exit 2 "$HUMANAV" check --to prolog "$WORK/kb.lp"
expect_exit 2 "$HUMANAV" check --passes no-such-check "$WORK/kb.lp"
expect_exit 0 "$HUMANAV" check --time-passes "$WORK/good.lp"
expect_contains "$WORK/err" "time per check"
# DLV's #int(X) for clingo: the fix-it 'X = 0..maxint' only where a bound is declared, since clingo
# reads an undeclared 'maxint' as a symbol and the range as empty (the rule would never fire).
printf ':- cross_left(T), #int(T), T > 2.\n' > "$WORK/int.dl"
expect_exit 1 "$HUMANAV" check --from dlv --to clingo --format json "$WORK/int.dl"
expect_contains "$WORK/out" '#int(X) is not clingo syntax'
expect_lacks "$WORK/out" '"replacement":"T = 0..maxint"'
expect_exit 1 "$HUMANAV" fix --from dlv --to clingo "$WORK/int.dl"
expect_lacks "$WORK/out" "0..maxint"
printf ':- cross_left(T), #int(T), T > 2.\n#maxint = 5.\n' > "$WORK/int-bound.dl"
expect_exit 1 "$HUMANAV" check --from dlv --to clingo --format json "$WORK/int-bound.dl"
expect_contains "$WORK/out" '"replacement":"T = 0..maxint"'
expect_exit 0 "$HUMANAV" fix --from dlv --to clingo "$WORK/int-bound.dl"
expect_contains "$WORK/out" "T = 0..maxint"
expect_contains "$WORK/out" "#const maxint = 5."
# ... and beside the handbook, whose #maxint bounds it: no false 'not-expressible' or 'vacuous'.
expect_exit 0 "$HUMANAV" check --from dlv --kb builtin --horizon 3 "$WORK/int.dl"
expect_empty "$WORK/out"

finish
