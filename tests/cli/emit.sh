# `humanav emit`: output to stdout or -o, and the emitted clingo means what the input meant.
. "$(dirname "$0")/lib.sh"
command -v "$CLINGO" >/dev/null 2>&1 || { echo "SKIP: no clingo binary ($CLINGO)"; exit 0; }

printf 'a v b.\nc :- a.\nc :- b.\n:~ c. [1:1]\n' > "$WORK/p.dl"
expect_exit 0 "$HUMANAV" emit --from dlv --to clingo "$WORK/p.dl"
cp "$WORK/out" "$WORK/p.clingo.lp"
"$CLINGO" -n 0 "$WORK/p.clingo.lp" > "$WORK/clingo-out" 2>&1
[ $? -lt 64 ] || fail "clingo rejected the emitted program"; grep -q "OPTIMUM FOUND\|SATISFIABLE" "$WORK/clingo-out" || { fail "clingo did not solve the emitted program"; cat "$WORK/clingo-out"; }

expect_exit 0 "$HUMANAV" emit --from dlv --to clingo -o "$WORK/written.lp" "$WORK/p.dl"
expect_empty "$WORK/out"
cmp -s "$WORK/written.lp" "$WORK/p.clingo.lp" || fail "-o wrote something else than stdout"

# Round trip clingo -> dlv -> clingo keeps the answer sets.
printf 'a ; b.\nc :- a.\n' > "$WORK/q.lp"
expect_exit 0 "$HUMANAV" emit --from clingo --to dlv "$WORK/q.lp"
cp "$WORK/out" "$WORK/q.dl"
expect_exit 0 "$HUMANAV" emit --from dlv --to clingo "$WORK/q.dl"
cp "$WORK/out" "$WORK/q2.lp"
"$CLINGO" -n 0 "$WORK/q.lp" > "$WORK/c1" 2>/dev/null
"$CLINGO" -n 0 "$WORK/q2.lp" > "$WORK/c2" 2>/dev/null
[ "$(answer_sets "$WORK/c1")" = "$(answer_sets "$WORK/c2")" ] || fail "round trip changed the answer sets"

# Standard input and the determinism of the output.
expect_exit_stdin 0 "$WORK/q.lp" "$HUMANAV" emit --to clingo -
cp "$WORK/out" "$WORK/e1"
expect_exit_stdin 0 "$WORK/q.lp" "$HUMANAV" emit --to clingo -
cmp -s "$WORK/out" "$WORK/e1" || fail "emit is not deterministic"

# DLV has no #show: the filter option it needs is named.
printf 'p(1). q(2).\n#show p/1.\n' > "$WORK/show.lp"
expect_exit 0 "$HUMANAV" emit --to dlv "$WORK/show.lp"
expect_contains "$WORK/err" "-filter=p"

# The comments after the last statement are kept; with two files, the first file's stay before
# the second file's statements.
printf 'a.\n%% after a\n' > "$WORK/c1.lp"
printf 'b.\n%% the end\n' > "$WORK/c2.lp"
expect_exit 0 "$HUMANAV" emit --to clingo "$WORK/c1.lp"
expect_contains "$WORK/out" "% after a"
expect_exit 0 "$HUMANAV" emit --to clingo "$WORK/c1.lp" "$WORK/c2.lp"
[ "$(cat "$WORK/out")" = "$(printf 'a.\n%% after a\nb.\n%% the end')" ] || { fail "end comments of two files"; cat "$WORK/out"; }

# clingo's block comments on their own lines are kept as line comments (DLV has no block comments),
# also the last one; a block comment inside a statement is blanked as before. Nested ones stay one.
printf '%%* The plan\n   for ID1 *%%\np.\n%%* outer %%* inner *%% *%%\nq :- p %%* inline *%%.\n%%* end *%%\n' > "$WORK/block.lp"
expect_exit 0 "$HUMANAV" emit --to dlv "$WORK/block.lp"
[ "$(cat "$WORK/out")" = "$(printf '%% The plan\n%% for ID1\np.\n%% outer %%* inner *%%\nq :- p.\n%% end')" ] ||
  { fail "block comments as line comments"; cat "$WORK/out"; }

# Errors: nothing is written.
printf 'a :- b\n' > "$WORK/bad.lp"
expect_exit 1 "$HUMANAV" emit --to clingo "$WORK/bad.lp"
expect_empty "$WORK/out"
finish
