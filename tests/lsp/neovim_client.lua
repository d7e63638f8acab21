-- Neovim's built-in LSP client against `humanav lsp` (tests/cli/lsp_neovim.sh): opens a reply with a
-- known error, waits for the diagnostics, asks for a hover, applies the quick fix and waits for the
-- error to go, then applies "emit as clingo" (a new document). Writes what it saw, one `key: value` line each, to $HUMANAV_NVIM_OUT; any error is
-- written there too, and Neovim quits in every case (the shell test has a timeout besides).
local out = assert(io.open(os.getenv("HUMANAV_NVIM_OUT"), "w"))
local function say(key, value) out:write(key .. ": " .. tostring(value) .. "\n") end

local ok, failure = pcall(function()
  vim.cmd("edit " .. vim.fn.fnameescape(os.getenv("HUMANAV_NVIM_FILE")))
  local buffer = vim.api.nvim_get_current_buf()
  local client_id = vim.lsp.start_client({
    name = "humanav",
    cmd = { os.getenv("HUMANAV_BIN"), "lsp", "--stdio" },
    root_dir = vim.fn.getcwd(),
    init_options = { kb = "auto" },
  })
  assert(client_id, "the client did not start")
  vim.lsp.buf_attach_client(buffer, client_id)
  local client = vim.lsp.get_client_by_id(client_id)
  assert(vim.wait(20000, function() return #vim.diagnostic.get(buffer) > 0 end, 50), "no diagnostics within 20 s")
  for _, d in ipairs(vim.diagnostic.get(buffer)) do
    say("diagnostic", string.format("%d:%d %s %s", d.lnum + 1, d.col + 1, d.user_data.lsp.code, d.message))
  end
  local hover = client.request_sync("textDocument/hover", {
    textDocument = { uri = vim.uri_from_bufnr(buffer) },
    position = { line = 4, character = 3 },
  }, 10000, buffer)
  assert(hover and hover.result, "no hover")
  say("hover", (hover.result.contents.value:gsub("\n", " | ")))
  local actions = client.request_sync("textDocument/codeAction", {
    textDocument = { uri = vim.uri_from_bufnr(buffer) },
    range = { start = { line = 4, character = 0 }, ["end"] = { line = 4, character = 40 } },
    context = { diagnostics = vim.lsp.diagnostic.get_line_diagnostics(buffer, 4) },
  }, 10000, buffer)
  assert(actions and actions.result and #actions.result > 0, "no code action")
  say("action", actions.result[1].title)
  vim.lsp.util.apply_workspace_edit(actions.result[1].edit, client.offset_encoding or "utf-16")
  say("line 5 after the fix", vim.api.nvim_buf_get_lines(buffer, 4, 5, false)[1])
  local gone = vim.wait(20000, function()
    for _, d in ipairs(vim.diagnostic.get(buffer)) do
      if d.user_data.lsp.code == "missing-period" then return false end
    end
    return true
  end, 50)
  say("missing-period after the fix", gone and "gone" or "still there")
  -- "emit as clingo": Neovim creates the new document beside the reply and writes the program into it.
  local emit = client.request_sync("textDocument/codeAction", {
    textDocument = { uri = vim.uri_from_bufnr(buffer) },
    range = { start = { line = 0, character = 0 }, ["end"] = { line = 0, character = 0 } },
    context = { diagnostics = {}, only = { "source.emit.clingo" } },
  }, 10000, buffer)
  assert(emit and emit.result and #emit.result == 1, "no emit action")
  say("emit", emit.result[1].title)
  vim.lsp.util.apply_workspace_edit(emit.result[1].edit, client.offset_encoding or "utf-16")
  local emitted = vim.fn.bufnr((os.getenv("HUMANAV_NVIM_FILE"):gsub("%.md$", ".clingo.lp")))
  local lines = vim.api.nvim_buf_get_lines(emitted, 0, -1, false)
  while #lines > 0 and lines[#lines] == "" do table.remove(lines) end
  say("emitted", table.concat(lines, " | "))
  client.stop()
  vim.wait(5000, function() return client.is_stopped() end, 50)
  say("stopped", client.is_stopped())
end)
if not ok then say("error", failure) end
out:close()
vim.cmd("qall!")
