// The language server's state and the declarations of its parts (internal to cli/: the entry point
// is cli/LspServer.h). One Server serves one client; its methods are defined by feature: the
// protocol in cli/LspServer.cc, diagnostics in cli/LspDiagnostics.cc, code actions and formatting
// in cli/LspActions.cc, hover / definition / references / symbols in cli/LspNavigation.cc,
// completion in cli/LspCompletion.cc.
#pragma once

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/CheckRun.h"
#include "cli/JsonRpc.h"
#include "cli/LspEmit.h"
#include "cli/LspHandbook.h"
#include "cli/LspServer.h"
#include "cli/LspText.h"
#include "cli/QuietSession.h"
#include "cli/Session.h"
#include "cli/Supervisor.h"
#include "ir/Ir.h"
#include "ir/JsonDepth.h"
#include "ir/Printer.h"
#include "kb/KnowledgeBase.h"
#include "kb/Scenario.h"
#include "kb/Schema.h"
#include "passes/Repair.h"

namespace humanav::cli::lsp {

// A request that is well-formed but cannot be answered (formatting that would lose text):
// answered with RequestFailed and the reason.
struct RequestFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct AtomUse {
  std::string name;
  std::size_t arity = 0;
  std::size_t begin = 0, end = 0;  // byte offsets in the document
  bool in_head = false;
};

// A variable's occurrence inside an atom: hover tells where the statement binds it.
struct VariableUse {
  std::string name;
  std::size_t begin = 0, end = 0;
  std::size_t statement = 0;  // index into Document::statements
  std::size_t atom_begin = 0, atom_end = 0;
  bool binds = false;  // in a positive body atom
};

struct StatementInfo {
  std::size_t begin = 0, end = 0;
  std::string name;
  int kind = 12;  // LSP SymbolKind
  std::string detail;
};

struct FixEdit {
  std::size_t begin = 0, end = 0;
  std::string replacement;
};

struct CheckedDiagnostic {
  Json lsp;  // the Diagnostic object as published
  std::string id;
  std::string message;
  std::size_t begin = 0, end = 0;
  std::vector<FixEdit> fixes;
};

struct Document {
  std::string uri;
  std::string name;  // the file path the URI names (decides .md replies)
  std::string text;
  std::int64_t version = 0;
  bool dirty = true;  // changed since its diagnostics were published
  std::vector<CheckedDiagnostic> diagnostics;
  std::vector<AtomUse> atoms;
  std::vector<VariableUse> variables;
  std::vector<StatementInfo> statements;
  Dialect dialect = Dialect::Auto;                       // what the document was read as
  std::string kb;                                        // the knowledge base its checks used ("" none)
  std::optional<std::pair<std::int64_t, Json>> fix_all;  // the "fix all" action of a version, once computed
  // The "emit as" programs of a version (clingo, DLV), once computed.
  std::map<Dialect, std::pair<std::int64_t, lsp::EmittedDocument>> emitted;
};

class Server {
 public:
  Server(int in_fd, int out_fd, std::ostream& log, const LspServerOptions& options)
      : reader_(in_fd, options.max_message_bytes), reader_fd_(in_fd), writer_(out_fd), log_(log), options_(options) {}
  ~Server() { stopSolverRun(); }
  int run();

 private:
  // The solver-backed checks run in a child process: typing is never blocked by them, a newer
  // version of the document ends them, and the time and memory limits (and a crash in libclingo)
  // end only the child. Its diagnostics come back as JSON over a pipe.
  struct SolverRun {
    pid_t pid = -1;
    int fd = -1;
    std::string uri;
    std::int64_t version = 0;
    std::string output;
    std::chrono::steady_clock::time_point deadline;
  };

  static constexpr const char* kEmitClingoKind = "source.emit.clingo";
  static constexpr const char* kEmitDlvKind = "source.emit.dlv";

  // the protocol: messages, lifecycle, options (cli/LspServer.cc)
  std::optional<int> dispatch(const Json& message);
  void respondError(const Json& id, int code, const std::string& text);
  std::optional<Json> handleRequest(const std::string& method, const Json& params);
  void handleNotification(const std::string& method, const Json& params);
  Json initialize(const Json& params);
  void configure(const Json& settings);
  Document& document(const Json& params);
  void readClientCapabilities(const Json& params);
  void readScenarios(const Json& value);

  // diagnostics: the checks, the solver-backed child, publishing (cli/LspDiagnostics.cc)
  void checkDirty();
  void startSolverRun(Document& doc);
  void stopSolverRun();
  bool waitForMessage();
  void finishSolverRun();
  void endSolverRun(const std::string& message, const std::string& id, int severity);
  void addRunDiagnostic(Document& doc, const std::string& message, const std::string& id, int severity);
  void publishDocument(const Document& doc);
  void publish(const std::string& uri, const Json& diagnostics, std::optional<std::int64_t> version);
  bool check(Document& doc, bool with_solver);
  static bool readsKnowledgeBase(const Document& doc);

  // code actions: quick fixes, fix all, emit as clingo / DLV; formatting (cli/LspActions.cc)
  Json codeActions(const Json& params);
  static bool hasFixes(const Document& doc);
  Json fixAll(Document& doc);
  Json formatting(const Json& params);
  const lsp::EmittedDocument& emittedAs(Document& doc, Dialect target);
  std::string newFileFor(const Document& doc, Dialect target);
  std::optional<Json> emitAction(Document& doc, Dialect target);
  static bool wanted(const Json& params, const std::string& kind);

  // hover, definition, references, document symbols, the handbook (cli/LspNavigation.cc)
  const AtomUse* atomAt(const Document& doc, std::size_t offset);
  static const VariableUse* variableAt(const Document& doc, std::size_t offset);
  std::string wordAt(const Document& doc, std::size_t offset);
  std::string pageOf(const std::string& id);
  Json hover(const Json& params);
  Json definition(const Json& params);
  Json documentSymbols(const Json& params);
  const lsp::HandbookIndex* handbookFor(const Document& doc);
  std::string handbookRules(const lsp::HandbookIndex& handbook, const std::string& name, std::size_t arity);
  Json handbookLocations(const Document& doc, const std::string& name, std::size_t arity, bool heads_only,
                         bool with_heads = true);
  Json references(const Json& params);

  // completion (cli/LspCompletion.cc)
  Json completion(const Json& params);
  static std::optional<std::pair<std::string, std::size_t>> enclosingArgument(const std::string& text,
                                                                              std::size_t offset);
  std::optional<Json> argumentCompletion(const Document& doc, std::size_t offset);

  MessageReader reader_;
  int reader_fd_;
  MessageWriter writer_;
  std::ostream& log_;
  LspServerOptions options_;
  bool initialized_ = false;
  bool shutdown_ = false;
  Dialect dialect_ = Dialect::Auto;
  std::string kb_ = "auto";
  int horizon_ = 0;
  bool solver_checks_ = true;
  std::int64_t time_limit_seconds_ = 20;
  rlim_t memory_limit_mib_ = 2048;
  std::optional<SolverRun> solver_run_;
  std::map<std::string, Document> documents_;
  std::vector<std::string> scenarios_;                                    // initializationOptions.scenario
  std::vector<std::string> landmarks_;                                    // the landmark names they report
  std::map<std::string, std::unique_ptr<lsp::HandbookIndex>> handbooks_;  // by knowledge base
  bool client_creates_files_ = false;   // workspaceEdit.documentChanges with resourceOperations "create"
  bool client_shows_disabled_ = false;  // codeAction.disabledSupport
};

}  // namespace humanav::cli::lsp
