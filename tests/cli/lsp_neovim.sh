# A real editor as the client: Neovim (Debian's neovim) headless, its built-in LSP client against
# `humanav lsp` on a reply with a known error (tests/lsp/neovim_client.lua): the diagnostics it
# received, a hover text, the quick fix applied and "emit as clingo" applied (a new document). Skipped, saying so, when nvim is absent.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
if ! command -v nvim >/dev/null 2>&1; then
  echo "note: nvim (Debian neovim) not found; the editor test is skipped"
  exit 0
fi
cp "$ROOT/tests/golden/reply/missing-period.md" "$WORK/reply.md"
HUMANAV_BIN=$HUMANAV HUMANAV_NVIM_FILE="$WORK/reply.md" HUMANAV_NVIM_OUT="$WORK/nvim.out" HOME="$WORK" \
  timeout 120 nvim --headless --clean -n -i NONE -c "luafile $ROOT/tests/lsp/neovim_client.lua" >"$WORK/nvim.log" 2>&1 </dev/null
status=$?
[ "$status" -eq 0 ] || { fail "nvim exited with $status"; sed 's/^/  | /' "$WORK/nvim.log" | tail -20; }
[ -s "$WORK/nvim.out" ] || { fail "nvim wrote nothing"; sed 's/^/  | /' "$WORK/nvim.log" | tail -20; }
sed 's/^/  nvim: /' "$WORK/nvim.out"
expect_lacks "$WORK/nvim.out" "error:"
expect_contains "$WORK/nvim.out" "diagnostic: 5:17 missing-period expected '.' at the end of this statement"
expect_contains "$WORK/nvim.out" "hover: \`\`\` | cross_straight(step) | \`\`\` | output predicate of the knowledge base: the car goes straight at junction T"
expect_contains "$WORK/nvim.out" "action: insert '.' [missing-period]"
expect_contains "$WORK/nvim.out" "line 5 after the fix: cross_straight(2)."
expect_contains "$WORK/nvim.out" "missing-period after the fix: gone"
# The new document holds what `humanav emit --to clingo` writes for the fixed reply.
sed '5s/$/./' "$ROOT/tests/golden/reply/missing-period.md" > "$WORK/fixed.md"
expected=$("$HUMANAV" emit --to clingo "$WORK/fixed.md" 2>/dev/null | sed ':a;N;$!ba;s/\n/ | /g')
[ -n "$expected" ] || fail "emit wrote nothing for the fixed reply"
expect_contains "$WORK/nvim.out" "emit: emit as clingo: a new document reply.clingo.lp"
expect_contains "$WORK/nvim.out" "emitted: $expected"
expect_contains "$WORK/nvim.out" "stopped: true"
[ "$FAILURES" -eq 0 ] || { echo "$FAILURES failure(s)"; exit 1; }
echo "lsp_neovim: all passed"
