# Written for tests, not real model output: what a sweep of LLM-style replies and hostile inputs
# found (check, fix, gate), the notes and fix-its that golden cases do not compare, and a
# representative set of the inputs that were already handled (no crash, no hang, the documented
# exit status).
. "$(dirname "$0")/lib.sh"
T="timeout 20"

# A byte-order mark before the first fence hid the fence: "the reply contains no ASP code".
printf '\xef\xbb\xbf```asp\n:- not cross_left(1).\n```\n' > "$WORK/bom.md"
expect_exit 0 $T "$HUMANAV" check --kb builtin "$WORK/bom.md"
expect_lacks "$WORK/out" "no-code-in-reply"
expect_exit 0 $T "$HUMANAV" fix --kb builtin "$WORK/bom.md"
expect_contains "$WORK/out" ":- not cross_left(1)."

# An empty fenced block was "skipped because [it is] not ASP (shell, output or another language)".
printf 'Here:\n```\n\n```\n' > "$WORK/empty-fence.md"
expect_exit 1 $T "$HUMANAV" check "$WORK/empty-fence.md"
expect_contains "$WORK/out" "1 fenced block(s) are empty: put the program between the fences"
expect_lacks "$WORK/out" "not ASP"

# Integers beyond 64 bits: clingo's range, and what clingo would read instead.
printf ':- not cross_left(9223372036854775808).\n' > "$WORK/big.lp"
expect_exit 1 $T "$HUMANAV" check "$WORK/big.lp"
expect_contains "$WORK/out" "[integer-out-of-range]"
expect_contains "$WORK/out" "clingo would silently read it as 0"
expect_lacks "$WORK/out" "limit-exceeded"

# Typographic characters: named, with the ASCII text as fix-its (all of them in the statement).
printf ':- not landmark(1, \xe2\x80\x9cgas station\xe2\x80\x9d).\n' > "$WORK/quotes.lp"
expect_exit 1 $T "$HUMANAV" check --format json "$WORK/quotes.lp"
expect_contains "$WORK/out" '"replacement":"\""'
expect_contains "$WORK/out" "left double quotation mark"
grep -o '"replacement"' "$WORK/out" | wc -l | grep -qx 2 || fail "two fix-its expected for the two quotes"
# A dash inside the quoted text is the string's, not a minus.
printf ':- landmark(1, \xe2\x80\x9cgas\xe2\x80\x93station\xe2\x80\x9d).\n' > "$WORK/dash-in-quotes.lp"
expect_exit 1 $T "$HUMANAV" check --format json "$WORK/dash-in-quotes.lp"
grep -o '"replacement"' "$WORK/out" | wc -l | grep -qx 2 || fail "the dash inside the quotes was replaced"

# '-' on a knowledge-base predicate: never renamed to another maneuver by fix.
printf -- '-cross_left(1).\n:- -cross_straight(2).\n' > "$WORK/minus.lp"
expect_exit 1 $T "$HUMANAV" fix --kb builtin "$WORK/minus.lp"
expect_contains "$WORK/out" ":- -cross_straight(2)."
expect_lacks "$WORK/err" "replaced 'cross_straight'"
expect_contains "$WORK/err" "classical negation of the knowledge-base predicate 'cross_straight/1'"

# fix on a program with an unsafe variable: clingo's own 'unsafe variables in:' came too, twice,
# once without a location (check reports [unsafe-variable] once and grounds nothing).
printf '```\n:- not cross_left(T).\n```\n' > "$WORK/unsafe.md"
expect_exit 1 $T "$HUMANAV" fix --kb builtin "$WORK/unsafe.md"
expect_lacks "$WORK/err" "unsafe variables in"
grep -c '\[unsafe-variable\]' "$WORK/err" | grep -qx 1 || fail "[unsafe-variable] should be reported once by fix"
expect_exit 1 $T "$HUMANAV" check --kb builtin "$WORK/unsafe.md"
expect_lacks "$WORK/out" "unsafe variables in"
# gate: clingo said it three times (twice without a location); now the lint stage fails on
# [unsafe-variable] alone and the stages that ground are not run.
expect_exit 1 $T "$HUMANAV" gate --constraints "$WORK/unsafe.md" --expect left
expect_lacks "$WORK/out" "unsafe variables in"
expect_lacks "$WORK/err" "unsafe variables in"
grep -c '\[unsafe-variable\]' "$WORK/out" | grep -qx 1 || fail "[unsafe-variable] should be reported once by gate"
expect_contains "$WORK/out" "a variable is unsafe, so the constraints cannot be grounded"
expect_contains "$WORK/out" "consistent skipped"

# A junction number above 100 does not choose check's horizon (3 here): the contradiction it makes
# was "no plan (horizon 3)" with no word about the junction.
printf '```\n:- not cross_left(400).\n```\n' > "$WORK/far.md"
expect_exit 1 $T "$HUMANAV" check --kb builtin "$WORK/far.md"
expect_contains "$WORK/out" "[contradiction]"
expect_contains "$WORK/out" "junction 400 is beyond the horizon 3"
printf '```\n:- not cross_left(2).\n```\n' > "$WORK/near.md"
expect_exit 0 $T "$HUMANAV" check --kb builtin "$WORK/near.md"
expect_lacks "$WORK/out" "beyond the horizon"

# emit --to dlv (and fix --to dlv) of a long sum copied the term at every level (quadratic). The
# term is as deep as its chain of operators, and every pass recurses through it: under
# AddressSanitizer a chain of 10 000 overflowed the stack (and one of 1 000: the arithmetic check's
# frames are large). So a chain longer than max_nesting (200) is refused by the scanner with
# [limit-exceeded], as deeper brackets are; 200 operators emit the folded sum.
python3 -c "print(':- cross_left(T), T = ' + '1+'*200 + '1.')" > "$WORK/sum.lp"
expect_exit 0 $T "$HUMANAV" emit --to dlv "$WORK/sum.lp"
expect_contains "$WORK/out" ":- cross_left(T), T = 200+1."
python3 -c "print(':- cross_left(T), T = ' + '1+'*10000 + '1.')" > "$WORK/sum10k.lp"
expect_exit 1 $T "$HUMANAV" emit --to dlv "$WORK/sum10k.lp"
expect_contains "$WORK/err" "a term of more than 200 operators in a row"
expect_exit 1 $T "$HUMANAV" fix --to dlv "$WORK/sum10k.lp"
expect_contains "$WORK/err" "[limit-exceeded]"
# Chains add up through brackets: 100 groups of 150 '+' each (a term 15 000 deep) crashed check.
python3 -c "
inner = '1'
for i in range(100): inner = '(' + inner + '+1' * 150 + ')'
print(':- cross_left(T), T = ' + inner + '.')" > "$WORK/nested-sums.lp"
expect_exit 1 $T "$HUMANAV" check "$WORK/nested-sums.lp"
expect_contains "$WORK/out" "operators in a row (max_nesting) [limit-exceeded]"
# ... while many short groups side by side are fine.
python3 -c "print('p(' + ','.join(['(1+1)'] * 1000) + ').')" > "$WORK/groups.lp"
expect_exit 0 $T "$HUMANAV" check "$WORK/groups.lp"
python3 -c "print('p(X) :- q(X), X = ' + 'Y+'*5 + 'Y, q(Y).')" > "$WORK/chain.lp"
expect_exit 0 $T "$HUMANAV" emit --to dlv "$WORK/chain.lp"
expect_contains "$WORK/out" "p(X) :- q(X), E1 = Y+Y, E2 = E1+Y, E3 = E2+Y, E4 = E3+Y, X = E4+Y, q(Y)."

# translate: a dash between clauses is a comma ('u-turn' stays a word).
expect_exit 0 $T "$HUMANAV" translate "Turn left $(printf '\xe2\x80\x94') then go straight - then make a u-turn"
expect_contains "$WORK/out" "% humanav translate (built-in): left,straight,u_turn"
expect_exit 1 $T "$HUMANAV" translate "turn left at the 2147483648th junction"
expect_contains "$WORK/err" "[instruction-refused]"

# A JSON document as the reply: refused as such, and fix writes nothing made of it.
printf '{"constraints": ":- not cross_left(1)."}\n' > "$WORK/json.txt"
expect_exit 1 $T "$HUMANAV" fix "$WORK/json.txt"
expect_contains "$WORK/err" "the reply is a JSON document, not ASP code"
expect_lacks "$WORK/err" "inserted '.'"
# A choice rule is not JSON.
printf '{cross_left(1); cross_right(1)} = 1.\n' > "$WORK/choice.txt"
expect_exit 0 $T "$HUMANAV" check "$WORK/choice.txt"
expect_lacks "$WORK/out" "JSON"

# A JSON scenario's landmark with a quote and ASP text in it: the error showed the value after the
# landmark normalisation ('"gas"_station)._:__a._%"'), not what the scenario says.
printf '```\n:- not cross_left(1).\n```\n' > "$WORK/left.md"
printf '{"step": 1, "landmark": "gas\\" station). :- a. %%"}\n' > "$WORK/hostile.jsonl"
expect_exit 1 $T "$HUMANAV" gate --constraints "$WORK/left.md" --expect left --scenario "$WORK/hostile.jsonl"
cat "$WORK/out" "$WORK/err" > "$WORK/all"
expect_contains "$WORK/all" "station). :- a. %\"' is not a landmark name"
expect_lacks "$WORK/all" "_station)._"
# "Gas Station" still names gas_station.
printf '{"step": 1, "landmark": "Gas Station"}\n' > "$WORK/gas.jsonl"
expect_exit 0 $T "$HUMANAV" gate --constraints "$WORK/left.md" --expect left --scenario "$WORK/gas.jsonl"

# Already handled (representative): a directory, a FIFO, NUL bytes, invalid UTF-8, deep nesting,
# a 1 MB statement, #script and #include from a reply, a missing period under CRLF.
mkdir -p "$WORK/dir.lp"
expect_exit 2 $T "$HUMANAV" gate --constraints "$WORK/dir.lp" --expect left
expect_contains "$WORK/err" "it is a directory"
mkfifo "$WORK/fifo.lp"
expect_exit 2 $T "$HUMANAV" check "$WORK/fifo.lp"
printf '```\n:- not cross_left(1).\0\n```\n' > "$WORK/nul.md"
expect_exit 1 $T "$HUMANAV" fix "$WORK/nul.md"
expect_contains "$WORK/err" "[binary-input]"
printf '```\n:- landmark(1, "\xff").\n```\n' > "$WORK/utf8.md"
expect_exit 1 $T "$HUMANAV" check "$WORK/utf8.md"
expect_contains "$WORK/out" "[invalid-utf8]"
python3 -c "print(':- cross_left(' + '('*10000 + '1' + ')'*10000 + ').')" > "$WORK/deep.lp"
expect_exit 1 $T "$HUMANAV" gate --constraints "$WORK/deep.lp" --expect left
python3 -c "print(':- not cross_left(1)' + ', cross_left(1)'*70000 + '.')" > "$WORK/long.lp"
expect_exit 1 $T "$HUMANAV" check "$WORK/long.lp"
expect_contains "$WORK/out" "max_statement_bytes"
printf '```clingo\n#script (python)\nimport os\n#end.\n#include "/etc/passwd".\n:- not cross_left(1).\n```\n' > "$WORK/script.md"
expect_exit 1 $T "$HUMANAV" fix --kb builtin "$WORK/script.md"
expect_contains "$WORK/err" "[script-refused]"
expect_contains "$WORK/err" "[include-refused]"
printf '```\r\n:- not cross_left(1)\r\n:- not cross_straight(2).\r\n```\r\n' > "$WORK/crlf.md"
expect_exit 0 $T "$HUMANAV" fix "$WORK/crlf.md"
expect_contains "$WORK/err" "crlf.md:2:21: fixed: inserted '.' [missing-period]"

exit $((FAILURES > 0))
