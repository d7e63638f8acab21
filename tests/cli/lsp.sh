# `humanav lsp`: the protocol and hostile sessions, driven by tests/lsp/lsp_test.py over pipes
# (every read with a timeout). Skipped, saying so, without python3.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
if ! have_python; then
  echo "note: python3 not found; the language server is not tested"
  exit 0
fi
python3 "$ROOT/tests/lsp/lsp_test.py" "$HUMANAV" "$ROOT" || fail "tests/lsp/lsp_test.py"
expect_exit 0 "$HUMANAV" lsp --help
expect_contains "$WORK/out" "initializationOptions"
expect_exit 2 "$HUMANAV" lsp --max-document-size 0
[ "$FAILURES" -eq 0 ] || { echo "$FAILURES failure(s)"; exit 1; }
echo "lsp: all passed"
