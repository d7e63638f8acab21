// Protocol conformance with Microsoft's own client library: vscode-languageserver-protocol (over
// vscode-jsonrpc) from npm drives `humanav lsp`: initialize, didOpen, 100 fast didChange, the
// diagnostics of the last version, codeAction, hover, definition, completion, documentSymbol,
// references, formatting, "emit as clingo" into a new document (CreateFile + TextDocumentEdit, as
// the library types them), shutdown, exit. usage: node vscode_client.js HUMANAV ROOT (NODE_PATH names the npm modules).
// Prints "vscode-client: ok" or throws (exit 1); a 60 s timer fails a server that does not answer.
"use strict";
const { spawn } = require("child_process");
const fs = require("fs");
const path = require("path");
const rpc = require("vscode-jsonrpc/node");
const lsp = require("vscode-languageserver-protocol");

const [humanav, root] = process.argv.slice(2);
const timer = setTimeout(() => { console.error("vscode-client: no answer within 60 s"); process.exit(1); }, 60000);
function check(condition, what) { if (!condition) throw new Error("FAIL: " + what); }

async function main() {
  const server = spawn(humanav, ["lsp", "--stdio"], { stdio: ["pipe", "pipe", "inherit"] });
  const connection = rpc.createMessageConnection(new rpc.StreamMessageReader(server.stdout),
                                                 new rpc.StreamMessageWriter(server.stdin));
  const published = [];
  let waiting = null;
  connection.onNotification(lsp.PublishDiagnosticsNotification.type, (params) => {
    published.push(params);
    if (waiting && waiting.test(params)) { waiting.resolve(params); waiting = null; }
  });
  const diagnosticsOf = (uri, version) => new Promise((resolve) => {
    const test = (p) => p.uri === uri && p.version === version;
    const seen = published.find(test);
    if (seen) resolve(seen); else waiting = { test, resolve };
  });
  connection.listen();

  const capabilities = { workspace: { workspaceEdit: { documentChanges: true,
    resourceOperations: [lsp.ResourceOperationKind.Create] } } };
  const init = await connection.sendRequest(lsp.InitializeRequest.type, {
    processId: process.pid, rootUri: null, capabilities, initializationOptions: { kb: "auto" } });
  check(init.capabilities.referencesProvider && init.capabilities.documentFormattingProvider, "references, formatting");
  check(init.capabilities.textDocumentSync.change === lsp.TextDocumentSyncKind.Full, "full sync");
  check(init.capabilities.hoverProvider && init.capabilities.definitionProvider && init.capabilities.completionProvider, "capabilities");
  await connection.sendNotification(lsp.InitializedNotification.type, {});

  const reply = fs.readFileSync(path.join(root, "tests/golden/reply/missing-period.md"), "utf8");
  const uri = "file:///vscode/reply.md";
  await connection.sendNotification(lsp.DidOpenTextDocumentNotification.type,
    { textDocument: { uri, languageId: "markdown", version: 0, text: reply } });
  for (let version = 1; version <= 100; ++version) {
    const text = version % 2 ? reply : reply.replace("cross_straight(2)\n", "cross_straight(2).\n");
    await connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
      { textDocument: { uri, version }, contentChanges: [{ text }] });
  }
  // Version 100 has the period: no missing-period; then back to the reply as written (101).
  const last = await diagnosticsOf(uri, 100);
  check(!last.diagnostics.some((d) => d.code === "missing-period"), "version 100 is fixed");
  await connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
    { textDocument: { uri, version: 101 }, contentChanges: [{ text: reply }] });
  const broken = await diagnosticsOf(uri, 101);
  const period = broken.diagnostics.find((d) => d.code === "missing-period");
  check(period && period.range.start.line === 4 && period.range.start.character === 16, "missing-period at 5:17");
  check(period.codeDescription && period.codeDescription.href.endsWith("missing-period.md"), "codeDescription");

  const actions = await connection.sendRequest(lsp.CodeActionRequest.type,
    { textDocument: { uri }, range: period.range, context: { diagnostics: [period] } });
  const quickfix = actions.find((a) => a.kind === lsp.CodeActionKind.QuickFix);
  check(quickfix && quickfix.edit.changes[uri][0].newText === ".", "the quick fix inserts '.'");
  const hover = await connection.sendRequest(lsp.HoverRequest.type, { textDocument: { uri }, position: { line: 4, character: 3 } });
  check(lsp.MarkupContent.is(hover.contents) && hover.contents.value.includes("cross_straight(step)"), "hover");
  const definition = await connection.sendRequest(lsp.DefinitionRequest.type, { textDocument: { uri }, position: { line: 3, character: 2 } });
  check(definition === null || Array.isArray(definition), "definition is null or locations");
  const completion = await connection.sendRequest(lsp.CompletionRequest.type, { textDocument: { uri }, position: { line: 4, character: 0 } });
  check(completion.items.some((i) => i.label === "cross_left" && i.insertTextFormat === lsp.InsertTextFormat.Snippet), "completion");
  const symbols = await connection.sendRequest(lsp.DocumentSymbolRequest.type, { textDocument: { uri } });
  check(symbols.length === 3 && lsp.DocumentSymbol.is(symbols[0]), "document symbols");
  const references = await connection.sendRequest(lsp.ReferencesRequest.type,
    { textDocument: { uri }, position: { line: 4, character: 3 }, context: { includeDeclaration: true } });
  check(Array.isArray(references) && references.every((l) => lsp.Location.is(l)), "references are locations");
  check(references.some((l) => l.uri === uri) && references.some((l) => l.uri.endsWith("/kb/handbook.dl")),
        "references in the reply and in the handbook");

  // A program of its own with comments: formatting keeps them; emit as clingo makes a new document.
  const program = "% the rule\n:-   not cross_left(1).  % why\n";
  const programUri = "file:///vscode/program.lp";
  await connection.sendNotification(lsp.DidOpenTextDocumentNotification.type,
    { textDocument: { uri: programUri, languageId: "asp", version: 1, text: program } });
  const formatted = await connection.sendRequest(lsp.DocumentFormattingRequest.type,
    { textDocument: { uri: programUri }, options: { tabSize: 2, insertSpaces: true } });
  check(formatted.length === 1 && lsp.TextEdit.is(formatted[0]), "formatting is one text edit");
  // The first line is formatted already: the edit covers the second.
  check(formatted[0].range.start.line === 1 && formatted[0].range.end.line === 2 &&
        formatted[0].newText === ":- not cross_left(1). % why\n", "formatted: " + JSON.stringify(formatted[0]));
  let refused = null;
  try {
    await connection.sendRequest(lsp.DocumentFormattingRequest.type,
      { textDocument: { uri: "file:///vscode/never-opened.lp" }, options: { tabSize: 2, insertSpaces: true } });
  } catch (error) { refused = error; }
  check(refused && refused.code === rpc.ErrorCodes.InvalidParams, "formatting an unopened document is InvalidParams");
  const sources = await connection.sendRequest(lsp.CodeActionRequest.type, { textDocument: { uri: programUri },
    range: { start: { line: 0, character: 0 }, end: { line: 0, character: 0 } },
    context: { diagnostics: [], only: [lsp.CodeActionKind.Source] } });
  const emit = sources.find((a) => a.kind === "source.emit.clingo");
  check(emit && lsp.CodeAction.is(emit) && emit.edit.documentChanges.length === 2, "emit as clingo");
  const [create, write] = emit.edit.documentChanges;
  check(lsp.CreateFile.is(create) && create.uri === "file:///vscode/program.clingo.lp", "CreateFile " + JSON.stringify(create));
  check(lsp.TextDocumentEdit.is(write) && write.textDocument.uri === create.uri, "TextDocumentEdit");
  check(write.edits[0].newText === "% the rule\n:- not cross_left(1). % why\n", "the emitted program");

  let unknown = null;
  try { await connection.sendRequest("humanav/none", {}); } catch (error) { unknown = error; }
  check(unknown && unknown.code === rpc.ErrorCodes.MethodNotFound, "an unknown method is MethodNotFound");

  await connection.sendRequest(lsp.ShutdownRequest.type);
  const exited = new Promise((resolve) => server.on("exit", (code) => resolve(code)));
  await connection.sendNotification(lsp.ExitNotification.type);
  const code = await exited;
  check(code === 0, "exit status 0 after shutdown, got " + code);
  connection.dispose();
  clearTimeout(timer);
  console.log("vscode-client: ok (" + published.length + " publications for 102 versions)");
}

main().catch((error) => { console.error(error.message || error); process.exit(1); });
