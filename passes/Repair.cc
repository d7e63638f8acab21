#include "passes/Repair.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "backend/Emitter.h"
#include "frontend/Reply.h"
#include "passes/PassManager.h"

namespace humanav::passes {
namespace {

RepairChange changeAt(const SourceManager& sources, const SourceRange& range, std::string id, std::string what) {
  PresumedLocation at = sources.presumedBegin(range);
  return RepairChange{std::string(at.file), at.line, at.column, std::move(id), std::move(what)};
}

// Ids whose fix-its restate what the parser already understood (applying them keeps the meaning),
// and, with a KB, undefined-predicate's rename to the one KB predicate that fits (which changes the
// answer sets on purpose: an undefined predicate is never true; the change line says so).
bool textRepair(DiagId id, bool with_kb) {
  static const std::set<std::string_view> ids = {"missing-period", "prolog-syntax", "gringo3-syntax", "dialect-feature",
                                                 "dialect-mixing"};
  std::string_view name = diagInfo(id).id;
  return ids.count(name) > 0 || (with_kb && name == "undefined-predicate");
}

bool markdownName(std::string_view path) {
  auto endsWith = [&](std::string_view suffix) {
    return path.size() >= suffix.size() && path.substr(path.size() - suffix.size()) == suffix;
  };
  return endsWith(".md") || endsWith(".markdown") || endsWith(".txt");
}

struct Round {
  ir::Program program;
  bool parse_ok = true;
  std::vector<Diagnostic> diagnostics;
};

// Parses the buffer and, when it parses, runs the static checks (with the knowledge base when given)
// into a private engine: their fix-its are what the round may apply.
Round parseRound(FileId code, SourceManager& sources, const frontend::ParseOptions& options, const Knowledge* knowledge,
                 std::optional<Dialect> target) {
  Round round;
  DiagnosticEngine engine(sources);
  CollectingDiagnosticConsumer collect;
  engine.addConsumer(&collect);
  frontend::ParseSummary summary;
  round.program = frontend::parseProgram(code, sources, engine, options, &summary);
  round.parse_ok = summary.ok;
  if (summary.ok) {
    auto manager = PassManager::create({});
    AnalysisManager analyses;
    PassContext context(sources, engine, analyses);
    context.dialect = round.program.dialect;
    context.requested = options.dialect;
    context.target = target;
    context.knowledge = knowledge;
    context.allow_scripts = options.allow_scripts;
    if (manager) manager->run(round.program, context);
  }
  engine.flush();
  round.diagnostics = std::move(collect.diagnostics);
  return round;
}

// Applies the non-overlapping text fix-its of `round` inside `code`; returns the new text, or
// nullopt when there is nothing to apply.
std::optional<std::string> applyTextFixes(const Round& round, FileId code, const SourceManager& sources, bool with_kb,
                                          std::vector<RepairChange>& changes) {
  struct Edit {
    std::uint32_t begin, end;
    std::string text;
  };
  // The fix-its of one diagnostic go together or not at all; one that overlaps an edit already
  // taken waits for the next round.
  std::vector<Edit> taken;
  auto overlaps = [&](const FixIt& f) {
    return std::any_of(taken.begin(), taken.end(), [&](const Edit& e) {
      return (f.range.begin < e.end && e.begin < f.range.end) ||
             (f.range.begin == f.range.end && e.begin == e.end && f.range.begin == e.begin);
    });
  };
  std::string_view text = sources.text(code);
  for (const Diagnostic& d : round.diagnostics) {
    if (!textRepair(d.diag, with_kb) || d.fixits.empty()) continue;
    bool usable = std::all_of(d.fixits.begin(), d.fixits.end(), [&](const FixIt& f) {
      return f.range.file == code && f.range.end <= text.size() && !overlaps(f);
    });
    if (!usable) continue;
    const FixIt& first = d.fixits.front();
    std::string old(text.substr(first.range.begin, first.range.end - first.range.begin));
    std::string what = first.range.begin == first.range.end ? "inserted '" + first.replacement + "'"
                       : first.replacement.empty()          ? "removed '" + old + "'"
                                                            : "replaced '" + old + "' with '" + first.replacement + "'";
    if (d.fixits.size() > 1) what += " (and " + std::to_string(d.fixits.size() - 1) + " more of the same)";
    if (d.diag == DiagId::UndefinedPredicate)
      what +=
          ": the one knowledge-base predicate that fits; this changes the answer sets (an undefined predicate is "
          "never true)";
    changes.push_back(changeAt(sources, first.range, std::string(diagInfo(d.diag).id), what));
    for (const FixIt& f : d.fixits) taken.push_back({f.range.begin, f.range.end, f.replacement});
  }
  if (taken.empty()) return std::nullopt;
  std::sort(taken.begin(), taken.end(),
            [](const Edit& a, const Edit& b) { return std::tie(a.begin, a.end) < std::tie(b.begin, b.end); });
  std::string out;
  std::uint32_t at = 0;
  for (const Edit& e : taken) {
    out.append(text.substr(at, e.begin - at));
    out += e.text;
    at = e.end;
  }
  out.append(text.substr(at));
  return out;
}

std::optional<KbRequest> requestAt(const RepairOptions& options, int horizon) {
  if (options.kb_request) return options.kb_request(horizon);
  KbRequest request;
  request.horizon = horizon;
  return request;
}

// The solver-backed work grounds the program with clingo, so it is for a program the static checks
// accept, as in `check`: an unsafe variable was reported a second time by clingo, once without a
// location. The probe's diagnostics are dropped (the final check reports them).
bool staticChecksFindNoError(ir::Program& program, SourceManager& sources, const RepairOptions& options) {
  DiagnosticEngine probe(sources);
  CheckEnvironment environment{sources, probe, options.diagnostic_options, options.parse.dialect,
                               options.parse.allow_scripts};
  return runAllChecks(program, environment, options.knowledge, nullptr, options.target, options.horizon) == 0;
}

// Removals the solver must prove harmless: subsumed constraints and rules nothing uses. Returns
// false when the KB request failed.
bool removeProvenRedundant(ir::Program& kept, SourceManager& sources, DiagnosticEngine& diagnostics,
                           const RepairOptions& options, std::vector<RepairChange>& changes) {
  const Knowledge* known = options.knowledge;
  auto request = requestAt(options, horizonOf(options.horizon, kept));
  if (!request) return false;
  std::optional<KbSetup> setup;
  if (!diagnostics.hasErrors() && staticChecksFindNoError(kept, sources, options))
    setup = loadKbSetup(sources, diagnostics, kept, *request);
  if (!setup) return true;
  auto& solver = setup->solverContext();
  DiagnosticEngine probe_engine(sources);
  const auto& findings = solver.findings(kept.dialect, probe_engine);
  std::vector<std::size_t> candidates;
  std::map<std::size_t, std::string> why;
  const auto& constraints = setup->problems.front().constraints();
  for (const auto& f : findings.subsumed) {
    candidates.push_back(f.index);
    why[f.index] = "subsumed-constraint";
  }
  // Rules whose head predicates nothing reads (no body, #show or KB predicate).
  std::set<std::pair<std::string, std::size_t>> used;
  for (const auto& statement : kept.statements) {
    if (statement.kind == ir::StatementKind::Show) {
      const auto& show = statement.as<ir::Show>();
      used.emplace(std::string(show.predicate.str()), show.arity);
    }
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool in_head, bool) {
      if (!in_head) used.emplace(std::string(atom.predicate.str()), atom.arity());
    });
  }
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const auto& statement = constraints[i].statement;
    if (statement.kind != ir::StatementKind::Rule || statement.as<ir::Rule>().head.kind == ir::HeadKind::None) continue;
    bool unused = true;
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool in_head, bool) {
      if (!in_head) return;
      std::string name(atom.predicate.str());
      if (used.count({name, atom.arity()}) || (known && known->knows(atom.predicate, atom.arity()))) unused = false;
    });
    if (unused && !why.count(i)) {
      candidates.push_back(i);
      why[i] = "unused-rule";
    }
  }
  std::vector<std::size_t> proven;
  if (!candidates.empty()) {
    // A removal that no route bound covers is not made: the same answer sets on a few horizons are
    // no proof.
    auto all_same = plansUnchangedWithout(solver.scenarios, candidates, sources, probe_engine);
    if (all_same && *all_same) {
      proven = candidates;
    } else {
      for (std::size_t c : candidates) {
        std::vector<std::size_t> trial = proven;
        trial.push_back(c);
        auto same = plansUnchangedWithout(solver.scenarios, trial, sources, probe_engine);
        if (same && *same) proven = trial;
      }
    }
  }
  std::set<std::size_t> gone(proven.begin(), proven.end());
  for (std::size_t i : proven)
    changes.push_back(changeAt(sources, constraints[i].range, why[i],
                               "removed '" + std::string(sources.text(constraints[i].range)) +
                                   "' (the solver proves the plans unchanged under the knowledge base on every "
                                   "route and sensor report)"));
  if (!gone.empty()) {
    ir::Program smaller;
    smaller.dialect = kept.dialect;
    smaller.features = kept.features;
    std::size_t index = 0;
    for (auto& statement : kept.statements) {
      // Neither #maxint nor #show is a statement of the planner's problem (Problem::load).
      bool is_maxint =
          statement.kind == ir::StatementKind::MaxInt || statement.kind == ir::StatementKind::Show ||
          (statement.kind == ir::StatementKind::Const && statement.as<ir::Const>().name.str() == "maxint" &&
           statement.as<ir::Const>().value.kind == ir::TermKind::Integer);
      if (is_maxint || !gone.count(index)) smaller.statements.push_back(statement);
      if (!is_maxint) ++index;
    }
    kept = std::move(smaller);
  }
  return true;
}

}  // namespace

std::string repairChangeText(const RepairChange& c) {
  std::string where = c.file;
  if (c.line) where += ":" + std::to_string(c.line) + ":" + std::to_string(c.column);
  return where + ": fixed: " + c.what + (c.id.empty() ? "" : " [" + c.id + "]");
}

nlohmann::ordered_json repairChangeJson(const RepairChange& c) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["file"] = c.file;
  j["line"] = c.line ? Json(c.line) : Json(nullptr);
  j["column"] = c.line ? Json(c.column) : Json(nullptr);
  j["id"] = c.id.empty() ? Json(nullptr) : Json(c.id);
  j["change"] = c.what;
  return j;
}

RepairResult repair(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics, const RepairOptions& options) {
  RepairResult result;
  FileId code = file;
  const Buffer& buffer = sources.buffer(file);
  const std::string name = buffer.name;
  result.was_reply = options.reply == ReplyDetection::Always ||
                     (options.reply == ReplyDetection::Detect && buffer.text.find('\0') == std::string::npos &&
                      (markdownName(buffer.name) || frontend::looksLikeReply(buffer.text)));
  if (result.was_reply) {
    auto extracted = frontend::extractReplyCode(file, sources, diagnostics);
    if (!extracted) {
      result.failure = RepairResult::Failure::NoCode;
      return result;
    }
    code = *extracted;
    result.changes.push_back(
        RepairChange{name, 0, 0, "", "cut the ASP code out of the LLM reply (prose and fences removed)"});
  }
  const bool with_kb = options.knowledge != nullptr;

  // 1. Text repairs until stable.
  Round round = parseRound(code, sources, options.parse, options.knowledge, options.target);
  for (int i = 0; i < kMaxTextRounds; ++i) {
    auto repaired = applyTextFixes(round, code, sources, with_kb, result.changes);
    if (!repaired) break;
    code = sources.addBuffer(name + " (after fixes)", std::move(*repaired), Origin::Synthesised);
    round = parseRound(code, sources, options.parse, options.knowledge, options.target);
  }
  result.code = code;
  result.parse_ok = round.parse_ok;
  ir::Program& program = round.program;
  result.dialect = program.dialect;
  result.target = options.target                     ? *options.target
                  : program.dialect != Dialect::Auto ? program.dialect
                                                     : frontend::inferDialect(program.features).dialect;
  if (!round.parse_ok) {
    result.text = std::string(sources.text(code));  // what could not be repaired stays as written
    return result;
  }
  // 2. IR repairs. Duplicates (duplicate-rule: equal up to variable names and literal order) go
  // with their comments; that never changes the answer sets.
  std::set<std::size_t> removed;
  for (const Diagnostic& d : round.diagnostics) {
    if (d.diag != DiagId::DuplicateRule) continue;
    for (std::size_t i = 0; i < program.statements.size(); ++i) {
      const SourceRange& r = program.statements[i].range;
      if (r.file != d.range.file || r.begin != d.range.begin || r.end != d.range.end || removed.count(i)) continue;
      removed.insert(i);
      result.changes.push_back(
          changeAt(sources, r, "duplicate-rule",
                   "removed '" + std::string(sources.text(r)) + "', a duplicate of an earlier statement"));
    }
  }
  ir::Program kept;
  kept.dialect = program.dialect;
  kept.features = program.features;
  kept.end_comments = program.end_comments;
  for (std::size_t i = 0; i < program.statements.size(); ++i)
    if (!removed.count(i)) kept.statements.push_back(program.statements[i]);
  if (with_kb && !removeProvenRedundant(kept, sources, diagnostics, options, result.changes)) {
    result.failure = RepairResult::Failure::KbRequest;
    return result;
  }
  // 3. Emit in the target dialect.
  backend::EmitOptions emit_options;
  emit_options.target = result.target;
  emit_options.keep_comments = true;
  DiagnosticEngine emit_engine(sources);
  CollectingDiagnosticConsumer emit_collect;
  emit_engine.addConsumer(&emit_collect);
  backend::EmitResult emitted = backend::emit(kept, emit_options, emit_engine);
  emit_engine.flush();
  result.text = emitted.ok ? emitted.text : std::string(sources.text(code));
  return result;
}

std::size_t checkRepaired(const RepairResult& result, FileId repaired, SourceManager& sources,
                          DiagnosticEngine& diagnostics, const RepairOptions& options) {
  frontend::ParseOptions final_options = options.parse;
  final_options.dialect = result.target;
  std::size_t errors_before = diagnostics.errorCount();
  frontend::ParseSummary summary;
  ir::Program final_program = frontend::parseProgram(repaired, sources, diagnostics, final_options, &summary);
  if (summary.ok) {
    std::optional<KbSetup> setup;
    if (options.knowledge) {
      auto request = requestAt(options, horizonOf(options.horizon, final_program));
      if (request && !diagnostics.hasErrors() && staticChecksFindNoError(final_program, sources, options))
        setup = loadKbSetup(sources, diagnostics, final_program, *request);
    }
    CheckEnvironment environment{sources, diagnostics, options.diagnostic_options, options.parse.dialect,
                                 options.parse.allow_scripts};
    runAllChecks(final_program, environment, options.knowledge, setup ? &setup->solverContext() : nullptr,
                 options.target, options.horizon);
  }
  return diagnostics.errorCount() - errors_before;
}

}  // namespace humanav::passes
