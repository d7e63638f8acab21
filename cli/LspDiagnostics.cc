// `humanav lsp`: diagnostics: the checks of a document, the solver-backed checks in a child
// process, and publishing them.
#include "cli/LspServerImpl.h"

namespace humanav::cli::lsp {

namespace {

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

int lspSeverity(Severity severity) {
  switch (severity) {
    case Severity::Error:
    case Severity::Fatal: return 1;
    case Severity::Warning: return 2;
    default: return 3;
  }
}

}  // namespace

void Server::checkDirty() {
  for (auto& [uri, doc] : documents_) {
    if (!doc.dirty) continue;
    if (reader_.pending(0)) return;  // a newer message first
    bool solver = check(doc, false);
    doc.dirty = false;
    publishDocument(doc);
    if (solver) startSolverRun(doc);
  }
}

void Server::startSolverRun(Document& doc) {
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

void Server::stopSolverRun() {
  if (!solver_run_) return;
  ::kill(solver_run_->pid, SIGKILL);
  ::waitpid(solver_run_->pid, nullptr, 0);
  ::close(solver_run_->fd);
  solver_run_.reset();
}

// Waits for a message or the solver-backed run, whichever comes first; true when a message waits.
bool Server::waitForMessage() {
  while (solver_run_) {
    if (reader_.pending(0)) return true;
    auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(solver_run_->deadline - std::chrono::steady_clock::now());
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

void Server::finishSolverRun() {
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

void Server::endSolverRun(const std::string& message, const std::string& id, int severity) {
  std::string uri = solver_run_->uri;
  std::int64_t version = solver_run_->version;
  stopSolverRun();
  auto it = documents_.find(uri);
  if (it == documents_.end() || it->second.version != version || it->second.dirty) return;
  addRunDiagnostic(it->second, message, id, severity);
}

void Server::addRunDiagnostic(Document& doc, const std::string& message, const std::string& id, int severity) {
  CheckedDiagnostic d;
  d.id = id;
  d.message = message;
  LineIndex index(doc.text);
  d.lsp = {
      {"range", index.range(0, 0)}, {"severity", severity}, {"code", id}, {"source", "humanav"}, {"message", message}};
  if (!options_.docs_root.empty())
    d.lsp["codeDescription"] = {{"href", pathToUri(options_.docs_root + "/" + id + ".md")}};
  doc.diagnostics.push_back(std::move(d));
  publishDocument(doc);
}

void Server::publishDocument(const Document& doc) {
  Json list = Json::array();
  for (const auto& d : doc.diagnostics) list.push_back(d.lsp);
  publish(doc.uri, list, doc.version);
}

void Server::publish(const std::string& uri, const Json& diagnostics, std::optional<std::int64_t> version) {
  Json params = {{"uri", uri}, {"diagnostics", diagnostics}};
  if (version) params["version"] = *version;
  writer_.write({{"jsonrpc", "2.0"}, {"method", "textDocument/publishDiagnostics"}, {"params", params}});
}

// Runs the checks on `doc`; true when the solver-backed checks would add to them.
bool Server::check(Document& doc, bool with_solver) {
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
    return spelledIn(sources, range, file, begin, end);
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
bool Server::readsKnowledgeBase(const Document& doc) {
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

}  // namespace humanav::cli::lsp
