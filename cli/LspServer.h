// `humanav lsp`: a Language Server Protocol 3.17 server over stdio (cli/JsonRpc.h framing). The
// diagnostics are those of `check` (cli/CheckRun.h) on the open document: the static checks first,
// then, with a knowledge base and no errors, the solver-backed ones; a document is checked only
// when no further message is waiting (typing is never blocked by a stale check: the newest text
// is checked, once). Code actions are the fix-its, fix all and "emit as clingo / DLV" (a new
// document, cli/LspEmit.h); hover shows a knowledge-base predicate's signature, role, documentation
// line (kb/schema.def) and the handbook rules that define it (cli/LspHandbook.h), or a diagnostic's
// page; definition and references go to the predicate's rules in the file and in the handbook;
// formatting is the emitter in the document's own dialect (refused when it would lose text);
// completion offers KB predicates, directives and, inside an argument, landmark names from the
// scenario; document symbols list the statements.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

namespace humanav::cli {

struct LspServerOptions {
  std::size_t max_message_bytes = std::size_t{160} << 20;  // a larger Content-Length ends the session
  std::size_t max_document_bytes = std::size_t{4} << 20;   // larger documents get one diagnostic, no checks
  std::string docs_root;  // the docs/diagnostics directory for codeDescription links ("" = none)
  // The checkout's kb/handbook.dl ("" = none): definition and references point there when its bytes
  // are the embedded handbook's.
  std::string handbook_path;
};

// Serves one client on `in_fd`/`out_fd` until `exit` or the end of input; `log` gets what the
// client is not told (framing errors). Returns the exit status: 0 after shutdown and exit, 1 otherwise.
int serveLanguageClient(int in_fd, int out_fd, std::ostream& log, const LspServerOptions& options);

}  // namespace humanav::cli
