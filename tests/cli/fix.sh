# `humanav fix` keeps every `%` comment of the program: the ones above a statement, the ones on its
# own lines (after code, and after its '.'), and the ones after the last statement. A
# `% humanav-ignore(ID)` that silenced a warning in the input silences it in the output too.
. "$(dirname "$0")/lib.sh"

# warnings FILE: the number of warnings `check --format json` reports for FILE.
warnings() {
  "$HUMANAV" check --format json "$@" 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["warnings"])'
}

# same_warnings NAME [FLAGS...]: NAME.lp checks as clean as its repair NAME.fixed.lp (nonzero
# counts are compared too, so a lost suppression shows as one more warning).
same_warnings() {
  local name=$1; shift
  expect_exit 0 "$HUMANAV" fix "$@" "$WORK/$name.lp" -o "$WORK/$name.fixed.lp"
  local before after
  before=$(warnings "$WORK/$name.lp")
  after=$(warnings "$WORK/$name.fixed.lp")
  [ "$before" = "$after" ] || {
    fail "$name: $before warning(s) before fix, $after after"
    sed 's/^/  fixed | /' "$WORK/$name.fixed.lp"
  }
}

# The sweep's case: a suppression after the statement on its line.
printf 'q(1).\np(X) :- q(X), r(Y). %% humanav-ignore(singleton-variable)\nr(1).\n#show p/1.\n' > "$WORK/ign.lp"
expect_exit 0 "$HUMANAV" check "$WORK/ign.lp"
expect_lacks "$WORK/out" "[singleton-variable]"
expect_exit 0 "$HUMANAV" fix "$WORK/ign.lp" -o "$WORK/ign.fixed.lp"
expect_contains "$WORK/ign.fixed.lp" "p(X) :- q(X), r(Y). % humanav-ignore(singleton-variable)"
expect_exit 0 "$HUMANAV" check "$WORK/ign.fixed.lp"
expect_lacks "$WORK/out" "[singleton-variable]"
if have_python; then
  same_warnings ign
  # Without the suppression the warning is there, before and after (the comparison can fail).
  printf 'q(1).\np(X) :- q(X), r(Y). %% a note\nr(1).\n#show p/1.\n' > "$WORK/plain.lp"
  [ "$(warnings "$WORK/plain.lp")" -ge 1 ] || fail "plain.lp: the singleton warning is missing"
  same_warnings plain
  # On the line before a statement; inside a statement that spans lines; after a repaired '.'.
  printf 'q(1).\n%% humanav-ignore(singleton-variable)\np(X) :- q(X), r(Y).\nr(1).\n' > "$WORK/above.lp"
  same_warnings above
  printf 'q(1).\np(X) :- q(X), %% humanav-ignore(singleton-variable)\n   r(Y).\nr(1).\n' > "$WORK/inner.lp"
  same_warnings inner
  printf 'q(1).\np(X) :- q(X),\n   r(Y). %% humanav-ignore(singleton-variable)\nr(1).\n' > "$WORK/lastline.lp"
  same_warnings lastline
  # Rewritten into another dialect (DLV), the comment stays on its statement's line.
  printf 'q(1).\np(X) :- q(X), r(Y). %% humanav-ignore(singleton-variable)\nr(1).\n' > "$WORK/todlv.lp"
  same_warnings todlv --to dlv
  expect_contains "$WORK/todlv.fixed.lp" "r(Y). % humanav-ignore(singleton-variable)"
else
  echo "note: python3 not found, warning counts not compared"
fi

# Comments after the last statement (with and without a blank line before them) are kept, in order.
printf 'a.\nb :- a. %% why b\n%% tail one\n\n%% tail two\n' > "$WORK/tail.lp"
expect_exit 0 "$HUMANAV" fix "$WORK/tail.lp"
printf 'a.\nb :- a. %% why b\n%% tail one\n%% tail two\n' > "$WORK/tail.want"
cmp -s "$WORK/out" "$WORK/tail.want" || { fail "comments after the last statement"; diff "$WORK/tail.want" "$WORK/out"; }
# A period that fix inserted, and a comment inside the statement: both kept.
printf 'a.\nb :- %% inside\n  a %% before the period\n' > "$WORK/incomplete.lp"
expect_exit 0 "$HUMANAV" fix "$WORK/incomplete.lp"
expect_contains "$WORK/out" "b :- a. % inside % before the period"
# A comment that would open a block comment or an annotation stays a plain line comment.
printf 'a. %%@annotation-like\nb. %%%% double\n' > "$WORK/odd.dl"
expect_exit 0 "$HUMANAV" fix --from dlv "$WORK/odd.dl"
expect_contains "$WORK/out" "a. % @annotation-like"
expect_contains "$WORK/out" "b. % % double"
expect_lacks "$WORK/out" "%@"
# Two statements on one line: the comment goes with the last one, once.
printf 'a. b. %% both\n' > "$WORK/two.lp"
expect_exit 0 "$HUMANAV" fix "$WORK/two.lp"
[ "$(grep -c 'both' "$WORK/out")" = 1 ] || fail "the comment after two statements is printed $(grep -c both "$WORK/out") times"
expect_contains "$WORK/out" "b. % both"

finish
