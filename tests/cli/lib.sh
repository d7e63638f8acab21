# Helpers for the CLI tests (sourced by each tests/cli/*.sh). Usage: bash TEST.sh HUMANAV [CLINGO]
set -u
HUMANAV=${1:?usage: TEST.sh HUMANAV [CLINGO]}
CLINGO=${2:-clingo}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
FAILURES=0

fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }

# expect_exit CODE CMD...: runs CMD, keeps stdout in $WORK/out and stderr in $WORK/err.
expect_exit() {
  local want=$1; shift
  "$@" >"$WORK/out" 2>"$WORK/err" </dev/null
  local got=$?
  if [ "$got" != "$want" ]; then
    fail "exit $got (wanted $want): $*"
    sed 's/^/  stdout: /' "$WORK/out" | head -20
    sed 's/^/  stderr: /' "$WORK/err" | head -20
  fi
}

# expect_exit_stdin CODE INPUT_FILE CMD...: the same with standard input from INPUT_FILE.
expect_exit_stdin() {
  local want=$1 input=$2; shift 2
  "$@" >"$WORK/out" 2>"$WORK/err" <"$input"
  local got=$?
  if [ "$got" != "$want" ]; then
    fail "exit $got (wanted $want): $* < $input"
    sed 's/^/  stdout: /' "$WORK/out" | head -20
    sed 's/^/  stderr: /' "$WORK/err" | head -20
  fi
}

# expect_contains FILE TEXT: FILE has TEXT (fixed string).
expect_contains() {
  grep -qF -- "$2" "$1" || { fail "$(basename "$1") lacks '$2'"; sed 's/^/  | /' "$1" | head -20; }
}

# expect_lacks FILE TEXT: FILE does not have TEXT (fixed string).
expect_lacks() {
  ! grep -qF -- "$2" "$1" || { fail "$(basename "$1") has '$2'"; sed 's/^/  | /' "$1" | head -20; }
}

expect_empty() { [ ! -s "$1" ] || { fail "$(basename "$1") is not empty"; sed 's/^/  | /' "$1" | head -10; }; }

have_python() { command -v python3 >/dev/null 2>&1; }

# expect_json FILE: FILE is one valid JSON document.
expect_json() {
  if have_python; then
    python3 -m json.tool "$1" >/dev/null 2>"$WORK/json-err" || { fail "$(basename "$1") is not valid JSON"; cat "$WORK/json-err"; }
  else
    echo "note: python3 not found, JSON validity of $(basename "$1") not checked"
  fi
}

# answer_sets FILE: the answer sets in clingo-style text output, atoms sorted, lines sorted.
answer_sets() {
  awk '/^Answer: /{getline; print}' "$1" | while IFS= read -r line; do
    printf '%s\n' "$line" | tr ' ' '\n' | sed '/^$/d' | sort | tr '\n' ' ' | sed 's/ $//'
    echo
  done | sort
}

# result_line FILE: SATISFIABLE, UNSATISFIABLE, UNKNOWN or OPTIMUM FOUND.
result_line() { grep -E '^(SATISFIABLE|UNSATISFIABLE|UNKNOWN|OPTIMUM FOUND)$' "$1" | tail -1; }

finish() {
  if [ "$FAILURES" -gt 0 ]; then
    echo "$FAILURES failure(s)"
    exit 1
  fi
  echo "all passed"
  exit 0
}
