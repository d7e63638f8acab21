# Usage errors exit 2 with a message that says what was wrong; I/O errors exit 2 too.
. "$(dirname "$0")/lib.sh"
printf 'a.\n' > "$WORK/a.lp"

"$HUMANAV" --help | awk '/^commands:/{on=1; next} on && /^  [a-z]/{print $1} on && /^$/{on=0}' > "$WORK/commands"
for command in $(cat "$WORK/commands"); do
  expect_exit 2 "$HUMANAV" "$command" --no-such-flag "$WORK/a.lp"
  expect_contains "$WORK/err" "unknown flag '--no-such-flag'"
  expect_contains "$WORK/err" "usage: humanav $command"
done

expect_exit 2 "$HUMANAV" check
expect_contains "$WORK/err" "missing FILE"
expect_exit 2 "$HUMANAV" check --from prolog "$WORK/a.lp"
expect_contains "$WORK/err" "invalid value 'prolog'"
expect_exit 2 "$HUMANAV" check --warn=no-such-id "$WORK/a.lp"
expect_contains "$WORK/err" "unknown diagnostic id 'no-such-id'"
expect_exit 2 "$HUMANAV" check --format xml "$WORK/a.lp"
expect_exit 2 "$HUMANAV" check "$WORK/does-not-exist.lp"
expect_contains "$WORK/out" "cannot read"
expect_contains "$WORK/out" "[io-error]"
expect_exit 2 "$HUMANAV" emit "$WORK/a.lp"
expect_contains "$WORK/err" "missing --to"
expect_exit 2 "$HUMANAV" emit --to prolog "$WORK/a.lp"
expect_exit 2 "$HUMANAV" solve -n many "$WORK/a.lp"
expect_contains "$WORK/err" "-n needs a number"
expect_exit 2 "$HUMANAV" solve --time-limit -1 "$WORK/a.lp"
expect_exit 2 "$HUMANAV" solve --brave --cautious "$WORK/a.lp"
expect_exit 2 "$HUMANAV" solve "$WORK/does-not-exist.lp"
expect_exit 2 "$HUMANAV" emit --to clingo -o "$WORK/no/such/dir/out.lp" "$WORK/a.lp"
expect_contains "$WORK/err" "cannot write"
# translate -o writes atomically like every other command: a directory is refused, a file replaced.
expect_exit 2 "$HUMANAV" translate "turn left" -o "$WORK"
expect_contains "$WORK/err" "it is a directory"
printf 'stale content\n' > "$WORK/translated.dl"
expect_exit 0 "$HUMANAV" translate "turn left" -o "$WORK/translated.dl"
expect_contains "$WORK/translated.dl" "verified: correct"
expect_lacks "$WORK/translated.dl" "stale content"

expect_exit 2 "$HUMANAV" check --passes=no-such-check "$WORK/a.lp"
expect_contains "$WORK/err" "unknown check(s): no-such-check"
expect_exit 0 "$HUMANAV" check --list-passes
# 'none' only parses: with a check it is not an unknown check but a contradiction.
expect_exit 2 "$HUMANAV" check --passes none,unsafe-variable "$WORK/a.lp"
expect_contains "$WORK/err" "--passes none (only parse) cannot be combined with checks, got 'none,unsafe-variable'"
expect_lacks "$WORK/err" "unknown check"
expect_exit 2 "$HUMANAV" check --passes none --passes unsafe-variable "$WORK/a.lp"
expect_contains "$WORK/err" "cannot be combined with checks"
expect_exit 0 "$HUMANAV" check --passes none "$WORK/a.lp"

# Seconds out of range: the message gives the range, for each flag by its name.
expect_exit 2 "$HUMANAV" solve --time-limit 1e9 "$WORK/a.lp"
expect_contains "$WORK/err" "--time-limit needs seconds from 0 (none) to 10000000, got '1e9'"
expect_exit 2 "$HUMANAV" translate --llm http://127.0.0.1:9/v1 --model m --request-timeout 1e9 'turn left'
expect_contains "$WORK/err" "--request-timeout needs seconds above 0 and at most 86400 (a day), got '1e9'"
expect_exit 2 "$HUMANAV" translate --llm http://127.0.0.1:9/v1 --model m --connect-timeout 0 'turn left'
expect_contains "$WORK/err" "--connect-timeout needs seconds above 0 and at most 86400 (a day), got '0'"
finish
