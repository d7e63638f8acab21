#include "cli/LspServer.h"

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
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cli/CheckRun.h"
#include "cli/JsonRpc.h"
#include "cli/LspEmit.h"
#include "cli/LspHandbook.h"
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

namespace humanav::cli {

namespace {

using lsp::Json;
using lsp::LineIndex;
using lsp::member;
using lsp::oneLine;
using lsp::ParamsError;
using lsp::pathToUri;
using lsp::stringMember;
using lsp::uriToPath;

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

Json checkedToJson(const CheckedDiagnostic& d) {
  Json fixes = Json::array();
  for (const auto& f : d.fixes) fixes.push_back({f.begin, f.end, f.replacement});
  return {{"lsp", d.lsp}, {"id", d.id}, {"message", d.message}, {"begin", d.begin}, {"end", d.end}, {"fixes", fixes}};
}

CheckedDiagnostic checkedFromJson(const Json& j) {
  CheckedDiagnostic d;
  d.lsp = j.at("lsp");
  d.id = j.at("id").get<std::string>();
  d.message = j.at("message").get<std::string>();
  d.begin = j.at("begin").get<std::size_t>();
  d.end = j.at("end").get<std::size_t>();
  for (const auto& f : j.at("fixes"))
    d.fixes.push_back({f.at(0).get<std::size_t>(), f.at(1).get<std::size_t>(), f.at(2).get<std::string>()});
  return d;
}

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

int lspSeverity(Severity severity) {
  switch (severity) {
    case Severity::Error:
    case Severity::Fatal: return 1;
    case Severity::Warning: return 2;
    default: return 3;
  }
}

class Server {
 public:
  Server(int in_fd, int out_fd, std::ostream& log, const LspServerOptions& options)
      : reader_(in_fd, options.max_message_bytes), reader_fd_(in_fd), writer_(out_fd), log_(log), options_(options) {}

  ~Server() { stopSolverRun(); }

  int run() {
    for (;;) {
      // Debounce: check only when no message waits, so a burst of changes is checked once.
      if (!reader_.pending(0)) checkDirty();
      if (solver_run_ && !waitForMessage()) continue;  // the solver-backed run ended first
      std::string body, error;
      ReadStatus status = reader_.read(body, error);
      if (status == ReadStatus::End) {
        log_ << "humanav lsp: the client closed the connection" << (shutdown_ ? "" : " without shutdown") << "\n";
        return shutdown_ ? 0 : 1;
      }
      if (status != ReadStatus::Message) {
        log_ << "humanav lsp: " << error << "; the session ends\n";
        return 1;
      }
      if (ir::jsonDepth(body) > ir::kMaxJsonDepth) {
        // LSP messages are a few levels deep; refusing early keeps every walk over them shallow.
        respondError(Json(nullptr), kInvalidRequest,
                     "the message nests deeper than " + std::to_string(ir::kMaxJsonDepth) + " levels");
        continue;
      }
      Json message = Json::parse(body, nullptr, /*allow_exceptions=*/false);
      if (message.is_discarded()) {
        respondError(Json(nullptr), kParseError, "the message is not valid JSON");
        continue;
      }
      if (auto code = dispatch(message)) return *code;
      if (writer_.failed()) {
        log_ << "humanav lsp: the client does not read its input any more; the session ends\n";
        return 1;
      }
    }
  }

 private:
  // The exit status when the session ends with this message.
  std::optional<int> dispatch(const Json& message) {
    if (!message.is_object()) {
      respondError(Json(nullptr), kInvalidRequest, "a message is a JSON object");
      return std::nullopt;
    }
    Json id = message.contains("id") ? message["id"] : Json();
    bool request = message.contains("id");
    if (request && !id.is_string() && !id.is_number_integer()) {
      respondError(Json(nullptr), kInvalidRequest, "the id is neither a number nor a string");
      return std::nullopt;
    }
    if (!message.contains("method")) {
      if (!request) respondError(Json(nullptr), kInvalidRequest, "a message without method nor id");
      return std::nullopt;  // a response to a request of ours: the server sends none
    }
    if (!message["method"].is_string()) {
      if (request) respondError(id, kInvalidRequest, "the method is not a string");
      return std::nullopt;
    }
    std::string method = message["method"].get<std::string>();
    const Json params = message.contains("params") ? message["params"] : Json::object();
    if (method == "exit") return shutdown_ ? 0 : 1;
    if (!initialized_ && method != "initialize") {
      if (request) respondError(id, kServerNotInitialized, "'" + method + "' before 'initialize'");
      return std::nullopt;
    }
    if (shutdown_ && request) {
      respondError(id, kInvalidRequest, "'" + method + "' after 'shutdown'");
      return std::nullopt;
    }
    try {
      if (request) {
        std::optional<Json> result = handleRequest(method, params);
        if (result)
          writer_.write({{"jsonrpc", "2.0"}, {"id", id}, {"result", *result}});
        else
          respondError(id, kMethodNotFound, "the server has no method '" + method + "'");
      } else {
        handleNotification(method, params);
      }
    } catch (const RequestFailed& e) {
      log_ << "humanav lsp: '" << method << "': " << e.what() << "\n";
      if (request) respondError(id, kRequestFailed, e.what());
    } catch (const ParamsError& e) {
      if (request)
        respondError(id, kInvalidParams, std::string("invalid params of '") + method + "': " + e.what());
      else
        log_ << "humanav lsp: invalid params of '" << method << "': " << e.what() << "\n";
    } catch (const std::exception& e) {
      // A JSON type error on params, or an allocation that failed: the session goes on.
      if (request)
        respondError(id, kInvalidParams, std::string("'") + method + "' failed: " + e.what());
      else
        log_ << "humanav lsp: '" << method << "' failed: " << e.what() << "\n";
    }
    return std::nullopt;
  }

  void respondError(const Json& id, int code, const std::string& text) {
    writer_.write({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", text}}}});
  }

  std::optional<Json> handleRequest(const std::string& method, const Json& params) {
    if (method == "initialize") return initialize(params);
    if (method == "shutdown") {
      shutdown_ = true;
      return Json(nullptr);
    }
    if (method == "textDocument/hover") return hover(params);
    if (method == "textDocument/definition") return definition(params);
    if (method == "textDocument/documentSymbol") return documentSymbols(params);
    if (method == "textDocument/codeAction") return codeActions(params);
    if (method == "textDocument/completion") return completion(params);
    if (method == "textDocument/references") return references(params);
    if (method == "textDocument/formatting") return formatting(params);
    return std::nullopt;
  }

  void handleNotification(const std::string& method, const Json& params) {
    if (method == "textDocument/didOpen") {
      const Json& item = member(params, "textDocument");
      Document& doc = documents_[stringMember(item, "uri")];
      doc.uri = stringMember(item, "uri");
      doc.name = uriToPath(doc.uri);
      doc.text = stringMember(item, "text");
      doc.version =
          item.contains("version") && item["version"].is_number_integer() ? item["version"].get<std::int64_t>() : 0;
      doc.dirty = true;
    } else if (method == "textDocument/didChange") {
      Document& doc = document(params);
      if (solver_run_ && solver_run_->uri == doc.uri) stopSolverRun();  // stale: a newer version comes
      const Json& changes = member(params, "contentChanges");
      if (!changes.is_array()) throw ParamsError("'contentChanges' is not an array");
      for (const auto& change : changes) {
        if (change.contains("range")) {
          // Incremental, though the server asked for full sync: applied all the same.
          LineIndex index(doc.text);
          std::size_t begin = index.offset(member(change["range"], "start"));
          std::size_t end = std::max(begin, index.offset(member(change["range"], "end")));
          doc.text.replace(begin, end - begin, stringMember(change, "text"));
        } else {
          doc.text = stringMember(change, "text");
        }
      }
      const Json& item = member(params, "textDocument");
      if (item.contains("version") && item["version"].is_number_integer())
        doc.version = item["version"].get<std::int64_t>();
      doc.dirty = true;
    } else if (method == "textDocument/didClose") {
      std::string uri = stringMember(member(params, "textDocument"), "uri");
      if (solver_run_ && solver_run_->uri == uri) stopSolverRun();
      if (documents_.erase(uri)) publish(uri, Json::array(), std::nullopt);
    } else if (method == "workspace/didChangeConfiguration") {
      if (params.contains("settings") && params["settings"].is_object()) {
        const Json& settings = params["settings"];
        configure(settings.contains("humanav") ? settings["humanav"] : settings);
        handbooks_.clear();  // a knowledge-base file is read again
        for (auto& [uri, doc] : documents_) {
          doc.dirty = true;
          doc.emitted.clear();
        }
      }
    }
    // Every other notification ($/cancelRequest, initialized, $/setTrace, ...) needs nothing.
  }

  Json initialize(const Json& params) {
    if (initialized_) throw ParamsError("'initialize' was sent twice");
    // Options that cannot be used are an error of this request; the client may initialize again.
    if (params.is_object() && params.contains("initializationOptions")) configure(params["initializationOptions"]);
    readClientCapabilities(params);
    initialized_ = true;
    Json capabilities = {
        {"textDocumentSync", {{"openClose", true}, {"change", 1}}},
        {"hoverProvider", true},
        {"definitionProvider", true},
        {"referencesProvider", true},
        {"documentSymbolProvider", true},
        {"documentFormattingProvider", true},
        {"codeActionProvider",
         {{"codeActionKinds", Json::array({"quickfix", "source.fixAll", kEmitClingoKind, kEmitDlvKind})}}},
        {"completionProvider", {{"triggerCharacters", Json::array({"#", "(", ","})}}},
        // Whether memoryLimit is applied in this build (not under AddressSanitizer).
        {"experimental", {{"humanavMemoryLimit", memoryLimitAvailable()}}},
    };
    return {{"capabilities", capabilities}, {"serverInfo", {{"name", "humanav"}, {"version", HUMANAV_VERSION}}}};
  }

  // dialect, kb ("auto", "none", "builtin" or a file), horizon, solverChecks.
  void configure(const Json& settings) {
    if (!settings.is_object()) return;
    if (settings.contains("dialect") && settings["dialect"].is_string()) {
      auto dialect = parseDialect(settings["dialect"].get<std::string>());
      if (!dialect) throw ParamsError("unknown dialect '" + settings["dialect"].get<std::string>() + "'");
      dialect_ = *dialect;
    }
    if (settings.contains("kb") && settings["kb"].is_string()) kb_ = settings["kb"].get<std::string>();
    if (settings.contains("horizon") && settings["horizon"].is_number_integer()) {
      auto horizon = settings["horizon"].get<std::int64_t>();
      if (horizon < 0 || horizon > 10000) throw ParamsError("horizon must be a number of junctions from 1 to 10000");
      horizon_ = static_cast<int>(horizon);
    }
    if (settings.contains("scenario")) readScenarios(settings["scenario"]);
    if (settings.contains("solverChecks") && settings["solverChecks"].is_boolean())
      solver_checks_ = settings["solverChecks"].get<bool>();
    if (settings.contains("timeLimit") && settings["timeLimit"].is_number_integer()) {
      auto seconds = settings["timeLimit"].get<std::int64_t>();
      if (seconds < 1 || seconds > 86400) throw ParamsError("timeLimit must be a number of seconds from 1 to 86400");
      time_limit_seconds_ = seconds;
    }
    if (settings.contains("memoryLimit") && settings["memoryLimit"].is_number_integer()) {
      auto mib = settings["memoryLimit"].get<std::int64_t>();
      if (mib < 64 || mib > (1 << 20)) throw ParamsError("memoryLimit must be a number of MiB from 64 to 1048576");
      memory_limit_mib_ = static_cast<rlim_t>(mib);
    }
  }

  Document& document(const Json& params) {
    std::string uri = stringMember(member(params, "textDocument"), "uri");
    auto it = documents_.find(uri);
    if (it == documents_.end()) throw ParamsError("the document '" + uri + "' is not open");
    return it->second;
  }

  void checkDirty() {
    for (auto& [uri, doc] : documents_) {
      if (!doc.dirty) continue;
      if (reader_.pending(0)) return;  // a newer message first
      bool solver = check(doc, false);
      doc.dirty = false;
      publishDocument(doc);
      if (solver) startSolverRun(doc);
    }
  }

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

  void startSolverRun(Document& doc) {
    stopSolverRun();
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      return;
    }
    if (pid == 0) {
      ::close(fds[0]);
      if (memoryLimitAvailable()) {  // not under AddressSanitizer, which reserves the address space
        rlimit memory{memory_limit_mib_ << 20, memory_limit_mib_ << 20};
        ::setrlimit(RLIMIT_AS, &memory);
      }
      Json list = Json::array();
      try {
        check(doc, true);
        for (const auto& d : doc.diagnostics) list.push_back(checkedToJson(d));
      } catch (...) {
        ::_exit(3);
      }
      std::string bytes = list.dump(-1, ' ', false, Json::error_handler_t::replace);
      const char* at = bytes.data();
      std::size_t left = bytes.size();
      while (left > 0) {
        ssize_t wrote = ::write(fds[1], at, left);
        if (wrote < 0 && errno == EINTR) continue;
        if (wrote <= 0) ::_exit(4);
        at += wrote;
        left -= static_cast<std::size_t>(wrote);
      }
      ::_exit(0);
    }
    ::close(fds[1]);
    solver_run_ =
        SolverRun{pid,         fds[0], doc.uri,
                  doc.version, "",     std::chrono::steady_clock::now() + std::chrono::seconds(time_limit_seconds_)};
  }

  void stopSolverRun() {
    if (!solver_run_) return;
    ::kill(solver_run_->pid, SIGKILL);
    ::waitpid(solver_run_->pid, nullptr, 0);
    ::close(solver_run_->fd);
    solver_run_.reset();
  }

  // Waits for a message or the solver-backed run, whichever comes first; true when a message waits.
  bool waitForMessage() {
    while (solver_run_) {
      if (reader_.pending(0)) return true;
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(solver_run_->deadline -
                                                                        std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        endSolverRun("the solver-backed checks stopped at the time limit of " + std::to_string(time_limit_seconds_) +
                         " s (initializationOptions.timeLimit); the static checks are shown",
                     "solver-timeout", 2);
        return false;
      }
      pollfd fds[2] = {{STDIN_FILENO, POLLIN, 0}, {solver_run_->fd, POLLIN, 0}};
      fds[0].fd = reader_fd_;
      int ready = ::poll(fds, 2, static_cast<int>(std::min<std::int64_t>(left.count(), 1000)));
      if (ready < 0 && errno != EINTR) return true;
      if (fds[1].revents != 0) {
        char chunk[1 << 16];
        ssize_t got = ::read(solver_run_->fd, chunk, sizeof chunk);
        if (got > 0) {
          solver_run_->output.append(chunk, static_cast<std::size_t>(got));
          continue;
        }
        if (got < 0 && errno == EINTR) continue;
        finishSolverRun();
        return false;
      }
      if (fds[0].revents != 0) return true;
    }
    return true;
  }

  void finishSolverRun() {
    int status = 0;
    ::waitpid(solver_run_->pid, &status, 0);
    ::close(solver_run_->fd);
    SolverRun run = std::move(*solver_run_);
    solver_run_.reset();
    auto it = documents_.find(run.uri);
    if (it == documents_.end() || it->second.version != run.version || it->second.dirty) return;  // stale
    Document& doc = it->second;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      Json list = Json::parse(run.output, nullptr, false);
      if (list.is_array()) {
        try {
          std::vector<CheckedDiagnostic> diagnostics;
          for (const auto& j : list) diagnostics.push_back(checkedFromJson(j));
          doc.diagnostics = std::move(diagnostics);
          doc.fix_all.reset();
          publishDocument(doc);
          return;
        } catch (const std::exception&) {
        }
      }
    }
    std::string why = WIFSIGNALED(status) ? "died by signal " + std::to_string(WTERMSIG(status))
                                          : "ended with status " + std::to_string(WEXITSTATUS(status));
    addRunDiagnostic(doc,
                     "the solver-backed checks " + why + " (a crash, or the memory limit of " +
                         std::to_string(memory_limit_mib_) + " MiB); the static checks are shown",
                     "solver-crashed", 1);
  }

  void endSolverRun(const std::string& message, const std::string& id, int severity) {
    std::string uri = solver_run_->uri;
    std::int64_t version = solver_run_->version;
    stopSolverRun();
    auto it = documents_.find(uri);
    if (it == documents_.end() || it->second.version != version || it->second.dirty) return;
    addRunDiagnostic(it->second, message, id, severity);
  }

  void addRunDiagnostic(Document& doc, const std::string& message, const std::string& id, int severity) {
    CheckedDiagnostic d;
    d.id = id;
    d.message = message;
    LineIndex index(doc.text);
    d.lsp = {{"range", index.range(0, 0)},
             {"severity", severity},
             {"code", id},
             {"source", "humanav"},
             {"message", message}};
    if (!options_.docs_root.empty())
      d.lsp["codeDescription"] = {{"href", pathToUri(options_.docs_root + "/" + id + ".md")}};
    doc.diagnostics.push_back(std::move(d));
    publishDocument(doc);
  }

  void publishDocument(const Document& doc) {
    Json list = Json::array();
    for (const auto& d : doc.diagnostics) list.push_back(d.lsp);
    publish(doc.uri, list, doc.version);
  }

  void publish(const std::string& uri, const Json& diagnostics, std::optional<std::int64_t> version) {
    Json params = {{"uri", uri}, {"diagnostics", diagnostics}};
    if (version) params["version"] = *version;
    writer_.write({{"jsonrpc", "2.0"}, {"method", "textDocument/publishDiagnostics"}, {"params", params}});
  }

  // Runs the checks on `doc`; true when the solver-backed checks would add to them.
  bool check(Document& doc, bool with_solver) {
    doc.diagnostics.clear();
    doc.atoms.clear();
    doc.variables.clear();
    doc.statements.clear();
    LineIndex index(doc.text);
    if (doc.text.size() > options_.max_document_bytes) {
      CheckedDiagnostic d;
      d.id = "limit-exceeded";
      d.message = "the document is " + std::to_string(doc.text.size()) + " bytes; the editor's checks stop at " +
                  std::to_string(options_.max_document_bytes) + " bytes: run 'humanav check' on the file";
      d.lsp = {
          {"range", index.range(0, 0)}, {"severity", 2}, {"code", d.id}, {"source", "humanav"}, {"message", d.message}};
      doc.diagnostics.push_back(std::move(d));
      return false;
    }
    std::string kb = kb_ == "none" ? "" : kb_;
    if (kb == "auto") kb = readsKnowledgeBase(doc) ? "builtin" : "";
    QuietSession quiet(dialect_);
    Session& session = quiet.session;
    CollectingDiagnosticConsumer collected;
    session.diagnostics().addConsumer(&collected);
    FileId file = session.sources().addBuffer(doc.name, doc.text);
    CheckFlags flags;
    flags.kb = kb;
    flags.horizon = horizon_;
    flags.scenarios = scenarios_;
    // In the child the server's deadline (timeLimit) ends the run: no limit per solve, which lets
    // clingo search in this thread instead of handing each result over from its own.
    if (with_solver) flags.solver_time_limit = 0.0;
    CheckRun run = runChecksOnBuffers(session, flags, {file}, /*keep_program=*/true, with_solver);
    session.finish();
    doc.dialect = run.program.dialect;
    doc.kb = kb;
    doc.fix_all.reset();
    const SourceManager& sources = session.sources();
    auto inDocument = [&](const SourceRange& range, std::size_t& begin, std::size_t& end) {
      if (!range.valid()) return false;
      SourceRange spelled = sources.spelling(range);
      if (spelled.file != file) return false;
      begin = spelled.begin;
      end = std::max(spelled.begin, spelled.end);
      return true;
    };
    for (const Diagnostic& diagnostic : collected.diagnostics) {
      if (diagnostic.severity == Severity::Ignored) continue;
      CheckedDiagnostic d;
      d.id = std::string(diagInfo(diagnostic.diag).id);
      d.message = diagnostic.message;
      if (!inDocument(diagnostic.range, d.begin, d.end)) {
        PresumedLocation where = sources.presumedBegin(diagnostic.range);
        if (where.valid()) d.message += " (at " + std::string(where.file) + ":" + std::to_string(where.line) + ")";
      }
      d.lsp = {{"range", index.range(d.begin, d.end)},
               {"severity", lspSeverity(diagnostic.severity)},
               {"code", d.id},
               {"source", "humanav"},
               {"message", d.message}};
      if (!options_.docs_root.empty())
        d.lsp["codeDescription"] = {{"href", pathToUri(options_.docs_root + "/" + d.id + ".md")}};
      Json related = Json::array();
      for (const DiagNote& note : diagnostic.notes) {
        std::size_t begin = d.begin, end = d.end;
        inDocument(note.range, begin, end);
        related.push_back(
            {{"location", {{"uri", doc.uri}, {"range", index.range(begin, end)}}}, {"message", note.message}});
      }
      if (!related.empty()) d.lsp["relatedInformation"] = related;
      for (const FixIt& fix : diagnostic.fixits) {
        FixEdit edit;
        if (inDocument(fix.range, edit.begin, edit.end)) {
          edit.replacement = fix.replacement;
          d.fixes.push_back(std::move(edit));
        }
      }
      doc.diagnostics.push_back(std::move(d));
    }
    for (const ir::Statement& statement : run.program.statements) {
      StatementInfo info;
      if (!inDocument(statement.range, info.begin, info.end)) continue;
      info.name = oneLine(std::string_view(doc.text).substr(info.begin, info.end - info.begin), 80);
      info.detail = std::string(ir::statementKindName(statement.kind));
      if (statement.kind == ir::StatementKind::Rule) {
        const auto& rule = statement.as<ir::Rule>();
        info.kind = rule.isFact() ? 14 : rule.head.kind == ir::HeadKind::None ? 24 : 12;  // Constant, Event, Function
        info.detail = rule.isFact() ? "fact" : rule.head.kind == ir::HeadKind::None ? "constraint" : "rule";
      } else if (statement.kind == ir::StatementKind::WeakConstraint) {
        info.kind = 24;
      } else {
        info.kind = 20;  // Key: a directive
      }
      doc.statements.push_back(std::move(info));
      ir::forEachAtom(statement, [&](const ir::Atom& atom, bool in_head, bool positive) {
        AtomUse use;
        if (!inDocument(atom.range, use.begin, use.end)) return;
        use.name = std::string(atom.predicate.str());
        use.arity = atom.arity();
        use.in_head = in_head;
        for (const ir::Term& arg : atom.args)
          ir::forEachVariable(arg, [&](const ir::Term& variable) {
            VariableUse v;
            if (variable.name.str() == "_" || !inDocument(variable.range, v.begin, v.end)) return;
            v.name = std::string(variable.name.str());
            v.statement = doc.statements.size() - 1;
            v.atom_begin = use.begin;
            v.atom_end = use.end;
            v.binds = positive && !in_head;
            doc.variables.push_back(std::move(v));
          });
        doc.atoms.push_back(std::move(use));
      });
    }
    return with_solver ? false : solver_checks_ && !kb.empty() && !session.diagnostics().hasErrors();
  }

  // Whether the document names a predicate of the built-in knowledge base (a cheap scan of names).
  static bool readsKnowledgeBase(const Document& doc) {
    const kb::Schema& schema = kb::Schema::builtin();
    const std::string& text = doc.text;
    for (std::size_t i = 0; i < text.size();) {
      if (!(std::islower(static_cast<unsigned char>(text[i])))) {
        ++i;
        continue;
      }
      std::size_t start = i;
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
      if (start > 0 && (std::isalnum(static_cast<unsigned char>(text[start - 1])) || text[start - 1] == '_')) continue;
      if (i < text.size() && text[i] == '(' &&
          !schema.lookupName(std::string_view(text).substr(start, i - start)).empty())
        return true;
    }
    return false;
  }

  const AtomUse* atomAt(const Document& doc, std::size_t offset) {
    for (const auto& atom : doc.atoms)
      if (offset >= atom.begin && offset < std::max(atom.end, atom.begin + atom.name.size())) return &atom;
    return nullptr;
  }

  static const VariableUse* variableAt(const Document& doc, std::size_t offset) {
    for (const auto& v : doc.variables)
      if (offset >= v.begin && offset < std::max(v.end, v.begin + 1)) return &v;
    return nullptr;
  }

  std::string wordAt(const Document& doc, std::size_t offset) {
    auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
    std::size_t begin = offset, end = offset;
    while (begin > 0 && word(doc.text[begin - 1])) --begin;
    while (end < doc.text.size() && word(doc.text[end])) ++end;
    return doc.text.substr(begin, end - begin);
  }

  std::string pageOf(const std::string& id) {
    if (options_.docs_root.empty()) return "docs/diagnostics/" + id + ".md";
    return "[docs/diagnostics/" + id + ".md](" + pathToUri(options_.docs_root + "/" + id + ".md") + ")";
  }

  Json hover(const Json& params) {
    Document& doc = document(params);
    LineIndex index(doc.text);
    std::size_t offset = index.offset(member(params, "position"));
    std::vector<std::string> parts;
    if (const VariableUse* variable = variableAt(doc, offset)) {
      std::string text = "variable `" + variable->name + "`";
      std::vector<std::string> binders;
      for (const auto& v : doc.variables)
        if (v.statement == variable->statement && v.name == variable->name && v.binds) {
          std::string atom = oneLine(std::string_view(doc.text).substr(v.atom_begin, v.atom_end - v.atom_begin), 60);
          std::string where = "`" + atom + "` (line " +
                              std::to_string(index.position(v.atom_begin)["line"].get<std::size_t>() + 1) + ")";
          if (std::find(binders.begin(), binders.end(), where) == binders.end()) binders.push_back(where);
        }
      if (binders.empty()) {
        text += ": no positive body atom of this statement binds it (only a comparison such as `" + variable->name +
                " = ...` can; otherwise it is unsafe)";
      } else {
        text += ": bound by ";
        for (std::size_t i = 0; i < binders.size(); ++i) text += (i ? ", " : "") + binders[i];
      }
      parts.push_back(text);
    } else if (const AtomUse* atom = atomAt(doc, offset)) {
      const kb::Schema& schema = kb::Schema::builtin();
      const ir::PredicateSignature* signature = schema.lookup(atom->name, atom->arity);
      if (signature) {
        std::string text = "```\n" + signature->typed() + "\n```\n" +
                           std::string(ir::predicateRoleName(signature->role)) +
                           " predicate of the knowledge base: " + signature->doc;
        for (std::size_t i = 0; i < signature->arguments.size(); ++i)
          text += "\n- argument " + std::to_string(i + 1) + ": " + std::string(ir::sortName(signature->arguments[i])) +
                  " (" + std::string(ir::sortDescription(signature->arguments[i])) + ")";
        if (const lsp::HandbookIndex* handbook = handbookFor(doc)) {
          std::string rules = handbookRules(*handbook, atom->name, atom->arity);
          if (!rules.empty())
            text += "\n\n" + rules;
          else if (signature->role == ir::PredicateRole::Input)
            text += "\n\nno rule of " + handbook->displayName() + " defines it: the scenario (perception) reports it";
        }
        parts.push_back(text);
      } else {
        std::string text = "`" + atom->name + "/" + std::to_string(atom->arity) + "`";
        auto others = schema.lookupName(atom->name);
        if (!others.empty()) text += ": the knowledge base has " + others.front()->display() + ", not this arity";
        std::vector<std::size_t> lines;
        for (const auto& use : doc.atoms)
          if (use.in_head && use.name == atom->name && use.arity == atom->arity)
            lines.push_back(static_cast<std::size_t>(index.position(use.begin)["line"].get<std::size_t>()) + 1);
        if (lines.empty()) {
          text += others.empty() ? ": no rule of this file defines it" : "";
        } else {
          text += ": defined on line";
          text += lines.size() > 1 ? "s" : "";
          for (std::size_t i = 0; i < lines.size() && i < 10; ++i) text += (i ? ", " : " ") + std::to_string(lines[i]);
        }
        parts.push_back(text);
      }
    }
    std::string word = wordAt(doc, offset);
    if (const DiagInfo* info = findDiagnostic(word))
      parts.push_back("`" + std::string(info->id) + "` (" + std::string(severityName(info->default_severity)) +
                      "): " + std::string(info->summary) + ". " + pageOf(std::string(info->id)));
    for (const auto& d : doc.diagnostics)
      if (offset >= d.begin && offset <= std::max(d.end, d.begin + 1))
        parts.push_back("[" + d.id + "] " + d.message + " — " + pageOf(d.id));
    if (parts.empty()) return Json(nullptr);
    std::string value;
    for (const auto& part : parts) value += (value.empty() ? "" : "\n\n---\n\n") + part;
    return {{"contents", {{"kind", "markdown"}, {"value", value}}}};
  }

  Json definition(const Json& params) {
    Document& doc = document(params);
    LineIndex index(doc.text);
    const AtomUse* atom = atomAt(doc, index.offset(member(params, "position")));
    if (!atom) return Json(nullptr);
    Json locations = Json::array();
    for (const auto& use : doc.atoms)
      if (use.in_head && use.name == atom->name && use.arity == atom->arity)
        locations.push_back({{"uri", doc.uri}, {"range", index.range(use.begin, use.end)}});
    for (auto& location : handbookLocations(doc, atom->name, atom->arity, true)) locations.push_back(location);
    return locations.empty() ? Json(nullptr) : locations;
  }

  Json documentSymbols(const Json& params) {
    Document& doc = document(params);
    LineIndex index(doc.text);
    Json symbols = Json::array();
    for (const auto& s : doc.statements) {
      Json range = index.range(s.begin, s.end);
      symbols.push_back({{"name", s.name.empty() ? s.detail : s.name},
                         {"detail", s.detail},
                         {"kind", s.kind},
                         {"range", range},
                         {"selectionRange", range}});
    }
    return symbols;
  }

  Json codeActions(const Json& params) {
    Document& doc = document(params);
    LineIndex index(doc.text);
    const Json& range = member(params, "range");
    std::size_t begin = index.offset(member(range, "start")), end = index.offset(member(range, "end"));
    Json actions = Json::array();
    for (const auto& d : doc.diagnostics) {
      if (!wanted(params, "quickfix")) break;
      if (d.fixes.empty() || d.end < begin || d.begin > end) continue;
      Json edits = Json::array();
      std::string title;
      for (const auto& fix : d.fixes) {
        edits.push_back({{"range", index.range(fix.begin, fix.end)}, {"newText", fix.replacement}});
        std::string old = doc.text.substr(fix.begin, fix.end - fix.begin);
        std::string what = fix.begin == fix.end ? "insert '" + fix.replacement + "'"
                           : fix.replacement.empty()
                               ? "delete '" + oneLine(old, 40) + "'"
                               : "replace '" + oneLine(old, 40) + "' with '" + oneLine(fix.replacement, 40) + "'";
        title += (title.empty() ? "" : ", ") + what;
      }
      actions.push_back({{"title", title + " [" + d.id + "]"},
                         {"kind", "quickfix"},
                         {"diagnostics", Json::array({d.lsp})},
                         {"isPreferred", true},
                         {"edit", {{"changes", {{doc.uri, edits}}}}}});
    }
    if ((!actions.empty() || hasFixes(doc)) && wanted(params, "source.fixAll")) {
      Json all = fixAll(doc);
      if (!all.is_null()) actions.push_back(all);
    }
    if (doc.text.size() <= options_.max_document_bytes) {
      if (wanted(params, kEmitClingoKind))
        if (auto action = emitAction(doc, Dialect::Clingo)) actions.push_back(*action);
      if (wanted(params, kEmitDlvKind))
        if (auto action = emitAction(doc, Dialect::Dlv)) actions.push_back(*action);
    }
    return actions;
  }

  static bool hasFixes(const Document& doc) {
    return std::any_of(doc.diagnostics.begin(), doc.diagnostics.end(), [](const auto& d) { return !d.fixes.empty(); });
  }

  // What `humanav fix` would do to the document (passes/Repair.h, with the document's knowledge
  // base): the whole text replaced by the repaired program. Computed once per version.
  Json fixAll(Document& doc) {
    if (doc.fix_all && doc.fix_all->first == doc.version) return doc.fix_all->second;
    QuietSession quiet(dialect_);
    Session& session = quiet.session;
    FileId file = session.sources().addBuffer(doc.name, doc.text);
    passes::RepairOptions options;
    options.parse.dialect = dialect_;
    std::optional<passes::Knowledge> knowledge;
    if (doc.kb == "builtin") {
      knowledge = passes::Knowledge::builtin();
    } else if (!doc.kb.empty()) {
      auto program = kb::loadHandbook(session.sources(), session.diagnostics(), doc.kb, Dialect::Auto);
      if (program) knowledge = passes::Knowledge::fromProgram(*program, doc.kb);
    }
    options.knowledge = knowledge ? &*knowledge : nullptr;
    options.horizon = horizon_;
    passes::RepairResult repaired = passes::repair(file, session.sources(), session.diagnostics(), options);
    session.finish();
    Json action(nullptr);
    if (repaired.failure == passes::RepairResult::Failure::None && !repaired.changes.empty() &&
        repaired.text != doc.text) {
      LineIndex index(doc.text);
      std::string title = "fix all: " + std::to_string(repaired.changes.size()) + " repair" +
                          (repaired.changes.size() == 1 ? "" : "s") + " (what humanav fix does)";
      action = {
          {"title", title},
          {"kind", "source.fixAll"},
          {"edit",
           {{"changes",
             {{doc.uri, Json::array({{{"range", index.range(0, doc.text.size())}, {"newText", repaired.text}}})}}}}}};
    }
    doc.fix_all = std::make_pair(doc.version, action);
    return action;
  }

  // Knowledge-base predicates as snippets with their sorts, and the directives of the dialect.
  Json completion(const Json& params) {
    Document& doc = document(params);
    LineIndex index(doc.text);
    std::size_t offset = params.contains("position") ? index.offset(params["position"]) : doc.text.size();
    if (auto values = argumentCompletion(doc, offset)) return {{"isIncomplete", false}, {"items", *values}};
    // Typing '(' or ',' outside such an argument asks for nothing.
    if (params.contains("context") && params["context"].is_object() && params["context"].contains("triggerCharacter") &&
        params["context"]["triggerCharacter"] != "#")
      return {{"isIncomplete", false}, {"items", Json::array()}};
    Json items = Json::array();
    for (const auto& signature : kb::Schema::builtin().signatures()) {
      if (signature.role == ir::PredicateRole::Internal) continue;
      std::string name(signature.name.str());
      std::string snippet = name;
      if (!signature.arguments.empty()) {
        snippet += "(";
        for (std::size_t i = 0; i < signature.arguments.size(); ++i) {
          std::string sort(ir::sortName(signature.arguments[i]));
          snippet += (i ? ", " : "") + std::string("${") + std::to_string(i + 1) + ":" + sort + "}";
        }
        snippet += ")";
      }
      items.push_back({{"label", name},
                       {"kind", 3},  // Function
                       {"detail", signature.typed()},
                       {"documentation", std::string(ir::predicateRoleName(signature.role)) + ": " + signature.doc},
                       {"insertText", snippet},
                       {"insertTextFormat", 2}});
    }
    static const std::vector<std::string> kClingo = {"#show",    "#const",   "#external",  "#minimize", "#maximize",
                                                     "#count",   "#sum",     "#min",       "#max",      "#program",
                                                     "#defined", "#include", "#heuristic", "#project"};
    static const std::vector<std::string> kDlv = {"#maxint", "#int", "#succ",  "#prec", "#count",   "#sum",
                                                  "#min",    "#max", "#times", "#mod",  "#absdiff", "#rand"};
    static const std::vector<std::string> kCore2 = {"#count", "#sum", "#min", "#max", "#show", "#const"};
    const auto& directives = doc.dialect == Dialect::Dlv ? kDlv : doc.dialect == Dialect::Clingo ? kClingo : kCore2;
    for (const auto& directive : directives)
      items.push_back(
          {{"label", directive}, {"kind", 14}, {"detail", std::string(dialectName(doc.dialect)) + " directive"}});
    return {{"isIncomplete", false}, {"items", items}};
  }

  // ------------------------------------------------------------------ client, scenario, handbook

  void readClientCapabilities(const Json& params) {
    if (!params.is_object() || !params.contains("capabilities") || !params["capabilities"].is_object()) return;
    const Json& caps = params["capabilities"];
    auto at = [](const Json& object, std::initializer_list<const char*> path) -> const Json* {
      const Json* j = &object;
      for (const char* key : path) {
        if (!j->is_object() || !j->contains(key)) return nullptr;
        j = &(*j)[key];
      }
      return j;
    };
    const Json* changes = at(caps, {"workspace", "workspaceEdit", "documentChanges"});
    const Json* operations = at(caps, {"workspace", "workspaceEdit", "resourceOperations"});
    bool creates = operations && operations->is_array() &&
                   std::any_of(operations->begin(), operations->end(), [](const Json& o) { return o == "create"; });
    client_creates_files_ = changes && changes->is_boolean() && changes->get<bool>() && creates;
    const Json* disabled = at(caps, {"textDocument", "codeAction", "disabledSupport"});
    client_shows_disabled_ = disabled && disabled->is_boolean() && disabled->get<bool>();
  }

  // `scenario`: a file or a list of files (as `check --scenario`): the checks read them, and
  // completion offers their landmark names.
  void readScenarios(const Json& value) {
    std::vector<std::string> paths;
    if (value.is_string()) {
      paths.push_back(value.get<std::string>());
    } else if (value.is_array()) {
      for (const auto& item : value) {
        if (!item.is_string()) throw ParamsError("'scenario' is a file or a list of files");
        paths.push_back(item.get<std::string>());
      }
    } else if (!value.is_null()) {
      throw ParamsError("'scenario' is a file or a list of files");
    }
    if (paths.size() > 64) throw ParamsError("'scenario' names more than 64 files");
    std::vector<std::string> landmarks;
    for (const auto& path : paths) {
      SourceManager sources;
      DiagnosticEngine diagnostics(sources);
      std::optional<kb::Scenario> scenario = kb::loadScenarioFile(path, sources, diagnostics);
      if (!scenario) throw ParamsError("cannot read the scenario '" + path + "'");
      for (const kb::ScenarioFact& fact : scenario->facts) {
        const ir::Atom& atom = fact.atom();
        if (atom.predicate.str() != "landmark" || atom.arity() != 2) continue;
        std::string name = ir::dumpTerm(atom.args[1]);
        if (std::find(landmarks.begin(), landmarks.end(), name) == landmarks.end()) landmarks.push_back(name);
      }
    }
    scenarios_ = std::move(paths);
    landmarks_ = std::move(landmarks);
  }

  // The index of the knowledge base the document was checked against (nullptr: none, or unreadable).
  const lsp::HandbookIndex* handbookFor(const Document& doc) {
    if (doc.kb.empty()) return nullptr;
    auto it = handbooks_.find(doc.kb);
    if (it == handbooks_.end())
      it = handbooks_.emplace(doc.kb, lsp::HandbookIndex::build(doc.kb, options_.handbook_path)).first;
    return it->second.get();
  }

  // The rules of the handbook that define a predicate, for hover.
  std::string handbookRules(const lsp::HandbookIndex& handbook, const std::string& name, std::size_t arity) {
    constexpr std::size_t kShown = 6;
    std::vector<std::size_t> rules;
    for (const auto& use : handbook.uses())
      if (use.in_head && use.name == name && use.arity == arity &&
          std::find(rules.begin(), rules.end(), use.rule) == rules.end())
        rules.push_back(use.rule);
    if (rules.empty()) return "";
    LineIndex index(handbook.text());
    std::string lines;
    std::string text = "```asp\n";
    for (std::size_t i = 0; i < rules.size(); ++i) {
      const auto& rule = handbook.rules()[rules[i]];
      lines += (i ? ", " : "") + std::to_string(index.line(rule.begin));
      if (i < kShown)
        text += oneLine(std::string_view(handbook.text()).substr(rule.begin, rule.end - rule.begin), 300) + "\n";
    }
    text += "```";
    std::string head = std::to_string(rules.size()) + " rule" + (rules.size() == 1 ? "" : "s") + " of " +
                       handbook.displayName() + " define" + (rules.size() == 1 ? "s" : "") + " it (line" +
                       (rules.size() == 1 ? " " : "s ") + lines + ")";
    if (rules.size() > kShown) head += "; the first " + std::to_string(kShown) + ":";
    return head + "\n" + text;
  }

  // Locations in the handbook of `name/arity`: its heads (definitions) or every use.
  Json handbookLocations(const Document& doc, const std::string& name, std::size_t arity, bool heads_only,
                         bool with_heads = true) {
    Json locations = Json::array();
    const lsp::HandbookIndex* handbook = handbookFor(doc);
    if (!handbook || handbook->uri().empty() || !handbook->mentions(name, arity)) return locations;
    LineIndex index(handbook->text());
    for (const auto& use : handbook->uses()) {
      if (use.name != name || use.arity != arity || (heads_only && !use.in_head) || (!with_heads && use.in_head))
        continue;
      locations.push_back({{"uri", handbook->uri()}, {"range", index.range(use.begin, use.end)}});
    }
    return locations;
  }

  // ------------------------------------------------------------------ references, formatting

  Json references(const Json& params) {
    Document& doc = document(params);
    LineIndex index(doc.text);
    const AtomUse* atom = atomAt(doc, index.offset(member(params, "position")));
    if (!atom) return Json(nullptr);
    bool declarations = true;
    if (params.contains("context") && params["context"].is_object() &&
        params["context"].contains("includeDeclaration") && params["context"]["includeDeclaration"].is_boolean())
      declarations = params["context"]["includeDeclaration"].get<bool>();
    const std::string name = atom->name;
    const std::size_t arity = atom->arity;
    Json locations = Json::array();
    for (const auto& use : doc.atoms)
      if (use.name == name && use.arity == arity && (declarations || !use.in_head))
        locations.push_back({{"uri", doc.uri}, {"range", index.range(use.begin, use.end)}});
    for (auto& location : handbookLocations(doc, name, arity, false, declarations)) locations.push_back(location);
    return locations;
  }

  // The emitter in the document's own dialect; refused (RequestFailed, and logged) rather than
  // losing text: a reply's prose, what does not parse, a comment the emitter would drop.
  Json formatting(const Json& params) {
    Document& doc = document(params);
    if (doc.text.size() > options_.max_document_bytes)
      throw RequestFailed("the document is " + std::to_string(doc.text.size()) + " bytes; formatting stops at " +
                          std::to_string(options_.max_document_bytes) + " bytes");
    lsp::EmittedDocument formatted = lsp::formatDocument(doc.name, doc.text, dialect_);
    if (!formatted.ok) throw RequestFailed("formatting refused: " + formatted.problem);
    if (formatted.text == doc.text) return Json::array();
    LineIndex index(doc.text);
    return Json::array({{{"range", index.range(0, doc.text.size())}, {"newText", formatted.text}}});
  }

  // ------------------------------------------------------------------ emit as clingo / DLV

  static constexpr const char* kEmitClingoKind = "source.emit.clingo";
  static constexpr const char* kEmitDlvKind = "source.emit.dlv";

  const lsp::EmittedDocument& emittedAs(Document& doc, Dialect target) {
    auto it = doc.emitted.find(target);
    if (it == doc.emitted.end() || it->second.first != doc.version)
      it = doc.emitted
               .insert_or_assign(target,
                                 std::make_pair(doc.version, lsp::emitDocument(doc.name, doc.text, dialect_, target)))
               .first;
    return it->second.second;
  }

  // A file next to the document that neither exists nor is open: x.lp -> x.clingo.lp, x.dlv.dl
  // (x.clingo-2.lp, ... when taken). "" when the document is no file.
  std::string newFileFor(const Document& doc, Dialect target) {
    if (!doc.uri.starts_with("file://")) return "";
    std::filesystem::path path(doc.name);
    std::string stem = (path.parent_path() / path.stem()).string();
    std::string middle = target == Dialect::Dlv ? ".dlv" : ".clingo";
    std::string extension = target == Dialect::Dlv ? ".dl" : ".lp";
    for (int n = 1; n <= 100; ++n) {
      std::string candidate = stem + middle + (n == 1 ? "" : "-" + std::to_string(n)) + extension;
      std::error_code error;
      if (!std::filesystem::exists(candidate, error) && !error && !documents_.count(pathToUri(candidate)))
        return candidate;
    }
    return "";
  }

  // "emit as clingo / DLV": the program `humanav emit --to D` prints, as a new document when the
  // client can create files (CreateFile + TextDocumentEdit), else replacing this document's text.
  std::optional<Json> emitAction(Document& doc, Dialect target) {
    const char* kind = target == Dialect::Dlv ? kEmitDlvKind : kEmitClingoKind;
    std::string title = target == Dialect::Dlv ? "emit as DLV" : "emit as clingo";
    const lsp::EmittedDocument& emitted = emittedAs(doc, target);
    if (!emitted.ok) {
      if (!client_shows_disabled_) return std::nullopt;
      return Json{{"title", title}, {"kind", kind}, {"disabled", {{"reason", emitted.problem}}}};
    }
    std::string note;
    if (!emitted.dlv_options.empty()) {
      note = " (run DLV with";
      for (const auto& option : emitted.dlv_options) note += " " + option;
      note += ")";
    }
    std::string file = client_creates_files_ ? newFileFor(doc, target) : "";
    if (!file.empty()) {
      std::string uri = pathToUri(file);
      Json edit = {{"range", {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}}},
                   {"newText", emitted.text}};
      Json changes = Json::array(
          {{{"kind", "create"}, {"uri", uri}, {"options", {{"overwrite", false}, {"ignoreIfExists", false}}}},
           {{"textDocument", {{"uri", uri}, {"version", nullptr}}}, {"edits", Json::array({edit})}}});
      return Json{{"title", title + ": a new document " + std::filesystem::path(file).filename().string() + note},
                  {"kind", kind},
                  {"edit", {{"documentChanges", changes}}}};
    }
    LineIndex index(doc.text);
    return Json{
        {"title", title + " (replaces this document's text)" + note},
        {"kind", kind},
        {"edit",
         {{"changes",
           {{doc.uri, Json::array({{{"range", index.range(0, doc.text.size())}, {"newText", emitted.text}}})}}}}}};
  }

  // Whether a code action of `kind` was asked for (context.only; none: every kind).
  static bool wanted(const Json& params, const std::string& kind) {
    if (!params.contains("context") || !params["context"].is_object() || !params["context"].contains("only") ||
        !params["context"]["only"].is_array())
      return true;
    for (const auto& only : params["context"]["only"]) {
      if (!only.is_string()) continue;
      const std::string prefix = only.get<std::string>();
      if (kind == prefix || (kind.starts_with(prefix) && kind[prefix.size()] == '.')) return true;
    }
    return false;
  }

  // ------------------------------------------------------------------ completion of arguments

  // The atom whose argument list holds `offset`: its name and the 0-based argument.
  static std::optional<std::pair<std::string, std::size_t>> enclosingArgument(const std::string& text,
                                                                              std::size_t offset) {
    constexpr std::size_t kLookBack = 2000;
    int depth = 0;
    std::size_t argument = 0;
    offset = std::min(offset, text.size());
    for (std::size_t i = offset; i-- > 0 && offset - i < kLookBack;) {
      char c = text[i];
      if (c == ')') {
        ++depth;
      } else if (c == '(') {
        if (depth > 0) {
          --depth;
          continue;
        }
        std::size_t end = i;
        while (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_')) --i;
        if (i == end || !std::islower(static_cast<unsigned char>(text[i]))) return std::nullopt;
        return std::make_pair(text.substr(i, end - i), argument);
      } else if (c == ',' && depth == 0) {
        ++argument;
      } else if (c == '.' && (i + 1 >= text.size() || text[i + 1] != '.') && (i == 0 || text[i - 1] != '.')) {
        return std::nullopt;  // the end of the statement before
      } else if (c == '"' || c == '%') {
        return std::nullopt;  // a string or a comment: not worth the guess
      }
    }
    return std::nullopt;
  }

  // Inside a KB atom's argument: the values of its sort (landmark names from the scenario, the
  // constants of an enumerated sort). nullopt: not inside one.
  std::optional<Json> argumentCompletion(const Document& doc, std::size_t offset) {
    auto argument = enclosingArgument(doc.text, offset);
    if (!argument) return std::nullopt;
    std::optional<ir::Sort> sort;
    for (const ir::PredicateSignature* signature : kb::Schema::builtin().lookupName(argument->first))
      if (argument->second < signature->arguments.size()) {
        sort = signature->arguments[argument->second];
        break;
      }
    if (!sort) return std::nullopt;
    Json items = Json::array();
    if (*sort == ir::Sort::Landmark) {
      for (const auto& landmark : landmarks_)
        items.push_back({{"label", landmark}, {"kind", 21}, {"detail", "landmark of the scenario"}});
    } else {
      for (std::string_view constant : ir::sortConstants(*sort))
        items.push_back(
            {{"label", std::string(constant)},
             {"kind", 21},
             {"detail", std::string(ir::sortName(*sort)) + ": " + std::string(ir::sortDescription(*sort))}});
    }
    if (items.empty()) return std::nullopt;
    return items;
  }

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

}  // namespace

int serveLanguageClient(int in_fd, int out_fd, std::ostream& log, const LspServerOptions& options) {
  Server server(in_fd, out_fd, log, options);
  return server.run();
}

}  // namespace humanav::cli
