# Protocol conformance with Microsoft's client library: tests/lsp/vscode_client.js drives
# `humanav lsp` with vscode-languageserver-protocol / vscode-jsonrpc (npm; .ci/run installs them
# into ~/.cache/humanav/npm, HUMANAV_NPM_DIR names another directory). Skipped, saying so, without
# node or the package.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
modules=${HUMANAV_NPM_DIR:-$HOME/.cache/humanav/npm}/node_modules
if ! command -v node >/dev/null 2>&1 || [ ! -d "$modules/vscode-languageserver-protocol" ]; then
  echo "note: node or vscode-languageserver-protocol ($modules) not found; the conformance test is skipped"
  exit 0
fi
NODE_PATH=$modules timeout 120 node "$ROOT/tests/lsp/vscode_client.js" "$HUMANAV" "$ROOT" >"$WORK/out" 2>"$WORK/err" \
  || { fail "vscode_client.js"; cat "$WORK/out" "$WORK/err"; }
cat "$WORK/out"
expect_contains "$WORK/out" "vscode-client: ok"
[ "$FAILURES" -eq 0 ] || { echo "$FAILURES failure(s)"; exit 1; }
echo "lsp_vscode: all passed"
