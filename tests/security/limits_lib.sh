# Helpers for the resource-limit tests (sourced by tests/security/limits_*.sh).
# Usage: bash limits_X.sh HUMANAV [CLINGO]. Every command runs under `timeout` with a generous bound:
# the bound only detects a hang (the limits under test are far smaller); no timing is asserted.
set -u
HUMANAV=${1:?usage: limits_X.sh HUMANAV [CLINGO]}
CLINGO=${2:-clingo}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
FAILURES=0
HANG_BOUND=${HANG_BOUND:-120}

fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }

show() {
  sed 's/^/  stdout: /' "$WORK/out" | head -15
  sed 's/^/  stderr: /' "$WORK/err" | head -15
}

# run_case NAME WANT_EXIT WANT_TEXT CMD...: CMD must exit WANT_EXIT and its standard error (or
# output) must contain WANT_TEXT (a fixed string; "" checks nothing). Exit 124 means it hung.
run_case() {
  local name=$1 want=$2 text=$3; shift 3
  timeout -s KILL "$HANG_BOUND" "$@" >"$WORK/out" 2>"$WORK/err" </dev/null
  local got=$?
  if [ "$got" = 137 ]; then
    fail "$name: still running after the hang bound of ${HANG_BOUND}s: $*"
  elif [ "$got" != "$want" ]; then
    fail "$name: exit $got (wanted $want): $*"
    show
  elif [ -n "$text" ] && ! grep -qF -- "$text" "$WORK/err" "$WORK/out"; then
    fail "$name: no '$text' in the output: $*"
    show
  else
    echo "ok: $name"
  fi
}

# never_a_signal NAME CMD...: CMD ends (exit 0 or 1, below 128) within the hang bound, and when it
# fails it names a diagnostic id.
never_a_signal() {
  local name=$1; shift
  timeout -s KILL "$HANG_BOUND" "$@" >"$WORK/out" 2>"$WORK/err" </dev/null
  local got=$?
  if [ "$got" -ge 128 ]; then
    fail "$name: ended with status $got (a signal or the hang bound): $*"
    show
  elif [ "$got" != 0 ] && ! grep -qE '\[[a-z0-9-]+\]' "$WORK/err"; then
    fail "$name: exit $got without a diagnostic: $*"
    show
  else
    echo "ok: $name (exit $got)"
  fi
}

finish() {
  if [ "$FAILURES" -gt 0 ]; then
    echo "$FAILURES failure(s)"
    exit 1
  fi
  echo "all passed"
}
