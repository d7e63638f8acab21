// `humanav lsp`: the language server for editors (cli/LspServer.h), on standard input and output.
#include <unistd.h>

#include <filesystem>
#include <ostream>

#include "cli/LspServer.h"
#include "cli/Session.h"

namespace humanav::cli {
namespace {

// A path of the checkout the binary was built in (build/humanav -> docs/diagnostics/README.md):
// the directory that holds `marker`, that path joined to it, or "".
std::string findInCheckout(const std::filesystem::path& marker) {
  std::error_code error;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "";
  for (std::filesystem::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
    if (std::filesystem::is_regular_file(dir / marker, error)) return (dir / marker).string();
  return "";
}

std::string findDocsRoot() {
  std::string readme = findInCheckout(std::filesystem::path("docs") / "diagnostics" / "README.md");
  return readme.empty() ? "" : std::filesystem::path(readme).parent_path().string();
}

int runLsp(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("lsp", "humanav lsp [--stdio]",
                 "A Language Server Protocol 3.17 server on standard input and output, for editors: the\n"
                 "diagnostics of 'check' on every open document as it changes (code, the doc page and the\n"
                 "notes), fix-its as quick fixes, fix all, emit as clingo / DLV into a new document, hover on\n"
                 "knowledge-base predicates (with the handbook rules that define them) and diagnostic ids,\n"
                 "definitions and references of predicates in the file and the handbook, completion,\n"
                 "formatting, document symbols. initializationOptions (or the 'humanav' section of the\n"
                 "workspace configuration): dialect (auto, dlv, dlv2, clingo, core2), kb ('auto': the\n"
                 "built-in handbook when the file names one of its predicates; 'builtin', 'none' or a\n"
                 "file), horizon (junctions), scenario (a file or a list), solverChecks (default true).\n"
                 "Exit status: 0 after shutdown and exit, 1 when the client leaves without shutdown or the\n"
                 "input is not a Language Server Protocol stream.");
  args.flag("--stdio", "talk over standard input and output (the only transport; accepted for clients that pass it)");
  args.option("--max-document-size", "BYTES", "documents larger than this get one diagnostic, not the checks",
              std::to_string(std::size_t{4} << 20));
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  LspServerOptions options;
  auto limit = parseCount(args.value("--max-document-size"));
  if (!limit || *limit == 0)
    return args.usageError(
        context.err, "--max-document-size needs a number of bytes, got '" + args.value("--max-document-size") + "'");
  options.max_document_bytes = static_cast<std::size_t>(*limit);
  options.docs_root = findDocsRoot();
  options.handbook_path = findInCheckout(std::filesystem::path("kb") / "handbook.dl");
  context.out.flush();
  return serveLanguageClient(STDIN_FILENO, STDOUT_FILENO, context.err, options);
}

const bool registered = registerCommand({"lsp", "the language server for editors (LSP over stdio)", runLsp});

}  // namespace
}  // namespace humanav::cli
