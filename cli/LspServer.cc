// `humanav lsp`: the protocol (messages, lifecycle, options); the other parts of the server are
// named in cli/LspServerImpl.h.
#include "cli/LspServer.h"

#include <ostream>

#include "cli/LspServerImpl.h"

namespace humanav::cli::lsp {

int Server::run() {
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

// The exit status when the session ends with this message.
std::optional<int> Server::dispatch(const Json& message) {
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

void Server::respondError(const Json& id, int code, const std::string& text) {
  writer_.write({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", text}}}});
}

std::optional<Json> Server::handleRequest(const std::string& method, const Json& params) {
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

void Server::handleNotification(const std::string& method, const Json& params) {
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

Json Server::initialize(const Json& params) {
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
void Server::configure(const Json& settings) {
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

Document& Server::document(const Json& params) {
  std::string uri = stringMember(member(params, "textDocument"), "uri");
  auto it = documents_.find(uri);
  if (it == documents_.end()) throw ParamsError("the document '" + uri + "' is not open");
  return it->second;
}

void Server::readClientCapabilities(const Json& params) {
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
  // Resource operations exist only inside documentChanges, so a client that lists "create" has
  // them (Neovim 0.7 lists it without saying documentChanges); only an explicit false says no.
  bool refuses_changes = changes && (!changes->is_boolean() || !changes->get<bool>());
  client_creates_files_ = creates && !refuses_changes;
  const Json* disabled = at(caps, {"textDocument", "codeAction", "disabledSupport"});
  client_shows_disabled_ = disabled && disabled->is_boolean() && disabled->get<bool>();
}

// `scenario`: a file or a list of files (as `check --scenario`): the checks read them, and
// completion offers their landmark names.
void Server::readScenarios(const Json& value) {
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
    CollectingDiagnosticConsumer collected;
    diagnostics.addConsumer(&collected);
    std::optional<kb::Scenario> scenario = kb::loadScenarioFile(path, sources, diagnostics);
    diagnostics.flush();
    if (!scenario || !scenario->ok) {
      // The first error, at its line, as `check --scenario` would report it.
      std::string why = "it cannot be read";
      for (const Diagnostic& d : collected.diagnostics) {
        if (d.severity < Severity::Error) continue;
        PresumedLocation where = sources.presumedBegin(d.range);
        why = (where.valid() ? "line " + std::to_string(where.line) + ": " : std::string()) + d.message;
        break;
      }
      throw ParamsError(why.find(path) != std::string::npos ? why : "the scenario '" + path + "': " + why);
    }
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

}  // namespace humanav::cli::lsp

namespace humanav::cli {

int serveLanguageClient(int in_fd, int out_fd, std::ostream& log, const LspServerOptions& options) {
  lsp::Server server(in_fd, out_fd, log, options);
  return server.run();
}

}  // namespace humanav::cli
