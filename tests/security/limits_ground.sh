# Grounding that never ends, memory that grows without bound, libclingo's SIGFPE: each ends with
# its diagnostic and exit 1, never with a hang or a signal.
source "$(dirname "$0")/limits_lib.sh"

printf 'p(1..100000).\nq(X,Y) :- p(X), p(Y).\n' >"$WORK/join.lp"
run_case "ground blow-up, --time-limit 2" 1 "took longer than --time-limit 2 s" \
  "$HUMANAV" solve --time-limit 2 "$WORK/join.lp"
grep -qF "[solver-timeout]" "$WORK/err" || fail "the ground blow-up is not [solver-timeout]"
run_case "ground blow-up as JSON diagnostics" 1 '"id":"solver-timeout"' \
  "$HUMANAV" solve --time-limit 1 --diagnostics-format json "$WORK/join.lp"
if command -v python3 >/dev/null; then
  python3 -m json.tool "$WORK/err" >/dev/null || fail "the JSON diagnostics of a stopped child are not one document"
fi
if "$HUMANAV" solve --help | grep -qF "AddressSanitizer"; then
  echo "skip: memory blow-up (this is an AddressSanitizer build: --memory-limit is not applied)"
else
  run_case "memory blow-up, --memory-limit 300" 1 "needed more memory than --memory-limit 300 MiB" \
    "$HUMANAV" solve --time-limit 0 --memory-limit 300 "$WORK/join.lp"
  grep -qF "[limit-exceeded]" "$WORK/err" || fail "the memory blow-up is not [limit-exceeded]"
fi

printf 'p(1..2000000000).\n' >"$WORK/range.lp"
never_a_signal "two billion facts" "$HUMANAV" solve --time-limit 2 "$WORK/range.lp"
grep -qE "\[(solver-timeout|limit-exceeded)\]" "$WORK/err" || fail "two billion facts: no limit diagnostic"

printf '#maxint=2147483647.\np(X) :- #int(X).\n' >"$WORK/maxint.dl"
never_a_signal "#maxint=2147483647" "$HUMANAV" solve --from dlv --time-limit 2 "$WORK/maxint.dl"

# One rule with 50 000 variables over a two-element domain.
python3 -c '
n = 50000
print("d(1;2).")
print("r :- " + ", ".join("d(X%d)" % i for i in range(n)) + ".")' >"$WORK/wide.lp" 2>/dev/null ||
  awk 'BEGIN { printf "d(1;2).\nr :- "; for (i = 0; i < 50000; i++) printf "%sd(X%d)", (i ? ", " : ""), i; print "." }' >"$WORK/wide.lp"
never_a_signal "a rule with 50 000 variables" "$HUMANAV" solve --time-limit 3 "$WORK/wide.lp"

# SIGFPE inside libclingo on INT_MIN / -1 over variables (and \ likewise).
printf 'p(-2147483648). q(-1).\nr(Z) :- p(X), q(Y), Z = X / Y.\n' >"$WORK/fpe.lp"
printf 'p(-2147483648). q(-1).\nr(Z) :- p(X), q(Y), Z = X \\ Y.\n' >"$WORK/fpe-mod.lp"
if command -v "$CLINGO" >/dev/null; then
  timeout 60 "$CLINGO" "$WORK/fpe.lp" >/dev/null 2>&1
  got=$?
  [ "$got" = 136 ] && echo "ok: the clingo binary itself dies with SIGFPE (136) on fpe.lp" ||
    echo "note: the clingo binary exits $got on fpe.lp (5.4.1 dies with 136); the case below still holds"
fi
run_case "SIGFPE on INT_MIN / -1" 1 "the solver stopped with SIGFPE" "$HUMANAV" solve "$WORK/fpe.lp"
grep -qF "[solver-crashed]" "$WORK/err" || fail "SIGFPE is not [solver-crashed]"
run_case "SIGFPE on INT_MIN \\ -1" 1 "SIGFPE" "$HUMANAV" solve "$WORK/fpe-mod.lp"
never_a_signal "plan with INT_MIN / -1 in a constraint" "$HUMANAV" plan --constraints "$WORK/fpe.lp"

# The limits are flags with checked values.
run_case "--memory-limit below the minimum" 2 "--memory-limit" "$HUMANAV" solve --memory-limit 10 "$WORK/fpe.lp"
run_case "--time-limit not a number" 2 "--time-limit" "$HUMANAV" solve --time-limit soon "$WORK/fpe.lp"
# Without isolation the command runs in-process (for debuggers): the old behaviour, documented.
printf 'a. b :- a.\n' >"$WORK/small.lp"
run_case "--no-isolation solves in-process" 0 "SATISFIABLE" "$HUMANAV" solve --no-isolation "$WORK/small.lp"
run_case "HUMANAV_NO_ISOLATION=1" 0 "SATISFIABLE" env HUMANAV_NO_ISOLATION=1 "$HUMANAV" solve "$WORK/small.lp"
finish
