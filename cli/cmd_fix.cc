// `humanav fix`: applies the repairs that keep the meaning and writes the repaired program.
//
//  1. Text repairs, on the source buffer (they need re-parsing): the fix-its of the syntactic
//     diagnostics (missing '.', Prolog's is/\=/\+/=<, gringo 3 syntax, constructs of another dialect).
//     Applied, re-parsed, repeated until nothing changes (at most kMaxRounds).
//  2. IR repairs: a predicate the program never defines renamed to the one KB predicate that fits
//     it by name and arity (with --kb); duplicate statements removed (always equal); unused rules
//     and subsumed constraints removed only when the solver proves, under the KB and every
//     scenario, that the answer sets stay the same (with --kb; otherwise they stay suggestions).
//  3. The program is emitted in the target dialect (--to, else the dialect it was read as): that
//     is the dialect rewrite, and it cuts the code out of an LLM reply (prose and fences go).
//  4. The result is checked again; exit 0 when no error is left, 1 when some are (it is still
//     written), 2 for usage and I/O errors.
#ifdef HUMANAV_HAVE_PLANNER
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>

#include "cli/KbFlags.h"
#include "cli/OutputFile.h"
#include "cli/UnifiedDiff.h"
#include "frontend/Reply.h"
#include "ir/Printer.h"
#include "kb/KnowledgeBase.h"
#include "kb/Schema.h"
#include "passes/PassManager.h"

namespace humanav::cli {
namespace {

using Json = nlohmann::ordered_json;
constexpr int kMaxRounds = 8;

struct Change {
  std::string file;
  std::uint32_t line = 0, column = 0;
  std::string id;  // the diagnostic id the change answers (may be empty)
  std::string what;
};

std::string changeText(const Change& c) {
  std::string where = c.file;
  if (c.line) where += ":" + std::to_string(c.line) + ":" + std::to_string(c.column);
  return where + ": fixed: " + c.what + (c.id.empty() ? "" : " [" + c.id + "]");
}

Json changeJson(const Change& c) {
  Json j;
  j["file"] = c.file;
  j["line"] = c.line ? Json(c.line) : Json(nullptr);
  j["column"] = c.line ? Json(c.column) : Json(nullptr);
  j["id"] = c.id.empty() ? Json(nullptr) : Json(c.id);
  j["change"] = c.what;
  return j;
}

Change changeAt(const SourceManager& sources, const SourceRange& range, std::string id, std::string what) {
  PresumedLocation at = sources.presumedBegin(range);
  return Change{std::string(at.file), at.line, at.column, std::move(id), std::move(what)};
}

// Ids whose fix-its restate what the parser already understood (applying them keeps the meaning),
// and, with --kb, undefined-predicate's rename to the one KB predicate that fits (which changes the
// answer sets on purpose: an undefined predicate is never true; the change line says so).
bool textRepair(DiagId id, bool with_kb) {
  static const std::set<std::string_view> ids = {"missing-period", "prolog-syntax", "gringo3-syntax", "dialect-feature",
                                                 "dialect-mixing"};
  std::string_view name = diagInfo(id).id;
  return ids.count(name) > 0 || (with_kb && name == "undefined-predicate");
}

struct Round {
  ir::Program program;
  bool parse_ok = true;
  std::vector<Diagnostic> diagnostics;
};

// Parses the buffer and, when it parses, runs the static checks (with the knowledge base when given)
// into a private engine: their fix-its are what the round may apply.
Round parseRound(FileId code, SourceManager& sources, const frontend::ParseOptions& options,
                 const passes::Knowledge* knowledge, std::optional<Dialect> target) {
  Round round;
  DiagnosticEngine engine(sources);
  CollectingDiagnosticConsumer collect;
  engine.addConsumer(&collect);
  frontend::ParseSummary summary;
  round.program = frontend::parseProgram(code, sources, engine, options, &summary);
  round.parse_ok = summary.ok;
  if (summary.ok) {
    auto manager = passes::PassManager::create({});
    passes::AnalysisManager analyses;
    passes::PassContext context{sources,      engine,  analyses, Dialect::Auto, Dialect::Auto,
                                std::nullopt, nullptr, 0,        false,         nullptr};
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
                                          std::vector<Change>& changes) {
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

struct Options {
  std::optional<Dialect> target;
  bool with_kb = false;
};

}  // namespace

int runFix(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("fix", "humanav fix [--to D] [--kb builtin|FILE] [-o OUT | --in-place] [--dry-run] FILE",
                 "Repairs what can be repaired without changing the meaning and writes the program: cuts the\n"
                 "code out of an LLM reply, rewrites it in the target dialect, adds missing periods, turns\n"
                 "Prolog's is, \\=, \\+ and =< into ASP, and (with --kb) renames a predicate to the one KB\n"
                 "predicate that fits, and removes duplicates, unused rules and subsumed constraints when the\n"
                 "solver proves the answer sets unchanged. One line per change on standard error; the\n"
                 "diagnostics left afterwards follow. Exit status: 0 no error left, 1 errors left (the\n"
                 "program is still written), 2 usage or I/O error.");
  args.option("--to", "DIALECT", "the dialect to write (default: the one the input was read as)")
      .choices({"clingo", "dlv", "dlv2", "core2"});
  args.option("-o", "OUT", "write the repaired program to OUT (default: standard output)").alias("--output");
  args.flag("--in-place", "write the repaired program over FILE (a temporary file, then rename)");
  args.flag("--dry-run", "print a unified diff of the repair and write nothing");
  addKbFlags(args, "");
  addInputFlags(args);
  args.positionals("FILE", "the program or LLM reply to repair; '-' reads standard input", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.positional().size() != 1) return args.usageError(context.err, "fix takes exactly one FILE");
  const std::string path = args.positional().front();
  if (args.has("-o") && args.has("--in-place"))
    return args.usageError(context.err, "-o and --in-place exclude each other");
  if (args.has("--in-place") && path == "-")
    return args.usageError(context.err, "--in-place needs a file, not standard input");
  auto given_horizon = kbHorizonFlag(args);
  if (!given_horizon)
    return args.usageError(
        context.err, "--horizon needs a number of junctions from 1 to 10000, got '" + args.value("--horizon") + "'");
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  Options options;
  if (args.has("--to")) options.target = parseDialect(args.value("--to"));
  options.with_kb = args.has("--kb") && !args.value("--kb").empty();

  bool json = input->diagnostics_format == DiagnosticFormat::Json;
  std::ostringstream captured;
  Session session(context, *input);
  if (json)
    session.useJsonOutput(captured);
  else if (input->diagnostics_format == DiagnosticFormat::Sarif)
    session.useSarifOutput(context.err);
  std::vector<Change> changes;
  auto finish = [&](int code) {
    if (!json) {
      for (const auto& c : changes) context.err << changeText(c) << "\n";
      session.finish();
      return code;
    }
    session.finish();
    Json doc = Json::parse(captured.str(), nullptr, false);
    Json out;
    out["changes"] = Json::array();
    for (const auto& c : changes) out["changes"].push_back(changeJson(c));
    out["diagnostics"] = doc.is_discarded() ? Json::array() : doc["diagnostics"];
    out["errors"] = doc.is_discarded() ? Json(0) : doc["errors"];
    out["warnings"] = doc.is_discarded() ? Json(0) : doc["warnings"];
    context.err << out.dump() << "\n";
    return code;
  };

  std::error_code ec;
  if (path != "-" && std::filesystem::is_directory(path, ec)) {
    session.diagnostics().report(DiagId::IoError, {}, "cannot read '" + path + "': it is a directory");
    return finish(kExitUsage);
  }
  auto file = session.read(path);
  if (!file) return finish(kExitUsage);
  SourceManager& sources = session.sources();
  const std::string original(sources.text(*file));
  FileId code = *file;
  const Buffer& buffer = sources.buffer(*file);
  bool reply = input->reply == ReplyMode::Always ||
               (input->reply == ReplyMode::Detect && buffer.text.find('\0') == std::string::npos &&
                (hasMarkdownExtension(buffer.name) || frontend::looksLikeReply(buffer.text)));
  if (reply) {
    auto extracted = frontend::extractReplyCode(*file, sources, session.diagnostics());
    if (!extracted) return finish(kExitErrors);
    code = *extracted;
    changes.push_back(
        Change{buffer.name, 0, 0, "", "cut the ASP code out of the LLM reply (prose and fences removed)"});
  }

  // The knowledge the static checks use for names and sorts (--kb).
  std::optional<passes::Knowledge> knowledge;
  if (options.with_kb) {
    if (args.value("--kb") == "builtin") {
      knowledge = passes::Knowledge::builtin();
    } else {
      auto kb_program = kb::loadHandbook(sources, session.diagnostics(), args.value("--kb"), Dialect::Auto);
      if (!kb_program) return finish(kExitUsage);
      knowledge = passes::Knowledge::fromProgram(*kb_program, args.value("--kb"));
    }
  }
  const passes::Knowledge* known = knowledge ? &*knowledge : nullptr;

  // 1. Text repairs until stable.
  frontend::ParseOptions parse_options = input->parse;
  Round round = parseRound(code, sources, parse_options, known, options.target);
  for (int i = 0; i < kMaxRounds; ++i) {
    auto repaired = applyTextFixes(round, code, sources, options.with_kb, changes);
    if (!repaired) break;
    code = sources.addBuffer(std::string(buffer.name) + " (after fixes)", std::move(*repaired), Origin::Synthesised);
    round = parseRound(code, sources, parse_options, known, options.target);
  }

  std::string output;
  ir::Program& program = round.program;
  Dialect target = options.target                     ? *options.target
                   : program.dialect != Dialect::Auto ? program.dialect
                                                      : frontend::inferDialect(program.features).dialect;
  if (!round.parse_ok) {
    output = std::string(sources.text(code));  // what could not be repaired stays as written
  } else {
    // 2. IR repairs. Duplicates (duplicate-rule: equal up to variable names and literal order) go
    // with their comments; that never changes the answer sets.
    std::set<std::size_t> removed;
    for (const Diagnostic& d : round.diagnostics) {
      if (d.diag != DiagId::DuplicateRule) continue;
      for (std::size_t i = 0; i < program.statements.size(); ++i) {
        const SourceRange& r = program.statements[i].range;
        if (r.file != d.range.file || r.begin != d.range.begin || r.end != d.range.end || removed.count(i)) continue;
        removed.insert(i);
        changes.push_back(
            changeAt(sources, r, "duplicate-rule",
                     "removed '" + std::string(sources.text(r)) + "', a duplicate of an earlier statement"));
      }
    }
    ir::Program kept;
    kept.dialect = program.dialect;
    kept.features = program.features;
    for (std::size_t i = 0; i < program.statements.size(); ++i)
      if (!removed.count(i)) kept.statements.push_back(program.statements[i]);

    if (options.with_kb) {
      // Removals the solver must prove harmless: subsumed constraints and rules nothing uses.
      auto request = kbRequestFromFlags(args, session, horizonOf(*given_horizon, kept));
      if (!request) return finish(kExitUsage);
      std::optional<KbSetup> setup;
      if (!session.diagnostics().hasErrors()) setup = loadKbSetup(session, kept, *request);
      if (setup) {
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
          if (statement.kind != ir::StatementKind::Rule || statement.as<ir::Rule>().head.kind == ir::HeadKind::None)
            continue;
          bool unused = true;
          ir::forEachAtom(statement, [&](const ir::Atom& atom, bool in_head, bool) {
            if (!in_head) return;
            std::string name(atom.predicate.str());
            if (used.count({name, atom.arity()}) || (known && known->knows(atom.predicate, atom.arity())))
              unused = false;
          });
          if (unused && !why.count(i)) {
            candidates.push_back(i);
            why[i] = "unused-rule";
          }
        }
        std::vector<std::size_t> proven;
        if (!candidates.empty()) {
          auto all_same = passes::sameAnswerSetsWithout(solver.scenarios, candidates, probe_engine);
          if (all_same && *all_same) {
            proven = candidates;
          } else {
            for (std::size_t c : candidates) {
              std::vector<std::size_t> trial = proven;
              trial.push_back(c);
              auto same = passes::sameAnswerSetsWithout(solver.scenarios, trial, probe_engine);
              if (same && *same) proven = trial;
            }
          }
        }
        std::set<std::size_t> gone(proven.begin(), proven.end());
        for (std::size_t i : proven)
          changes.push_back(changeAt(sources, constraints[i].range, why[i],
                                     "removed '" + std::string(sources.text(constraints[i].range)) +
                                         "' (the solver proves the answer sets unchanged under the knowledge base)"));
        if (!gone.empty()) {
          ir::Program smaller;
          smaller.dialect = kept.dialect;
          smaller.features = kept.features;
          std::size_t index = 0;
          for (auto& statement : kept.statements) {
            bool is_maxint = statement.kind == ir::StatementKind::MaxInt;
            if (is_maxint || !gone.count(index)) smaller.statements.push_back(statement);
            if (!is_maxint) ++index;
          }
          kept = std::move(smaller);
        }
      }
    }
    // 3. Emit in the target dialect.
    backend::EmitOptions emit_options;
    emit_options.target = target;
    emit_options.keep_comments = true;
    DiagnosticEngine emit_engine(sources);
    CollectingDiagnosticConsumer emit_collect;
    emit_engine.addConsumer(&emit_collect);
    backend::EmitResult emitted = backend::emit(kept, emit_options, emit_engine);
    emit_engine.flush();
    output = emitted.ok ? emitted.text : std::string(sources.text(code));
  }

  // 4. Write (or diff), then check the result again.
  std::string out_name = args.has("-o") ? args.value("-o") : args.has("--in-place") ? path : std::string("<repaired>");
  if (args.has("--dry-run")) {
    context.out << unifiedDiff(original, output, path, path + " (repaired)");
  } else if ((args.has("-o") && out_name != "-") || args.has("--in-place")) {
    if (args.has("-o")) {
      // -o over the input (the same file, a symlink or a hard link) would lose the original.
      if (auto same = outputIsInput(out_name, {path})) {
        session.diagnostics().report(DiagId::IoError, {}, *same);
        return finish(kExitUsage);
      }
    }
    if (auto failed = writeFileAtomically(out_name, output)) {
      session.diagnostics().report(DiagId::IoError, {}, *failed);
      return finish(kExitUsage);
    }
  } else {
    context.out << output;
  }
  FileId result = sources.addBuffer(out_name, output, Origin::User);
  frontend::ParseOptions final_options = input->parse;
  final_options.dialect = target;
  ir::Program final_program;
  std::size_t errors_before = session.diagnostics().errorCount();
  frontend::ParseSummary summary;
  final_program = frontend::parseProgram(result, sources, session.diagnostics(), final_options, &summary);
  if (summary.ok) {
    std::optional<KbSetup> setup;
    if (options.with_kb) {
      auto request = kbRequestFromFlags(args, session, horizonOf(*given_horizon, final_program));
      if (request && !session.diagnostics().hasErrors()) setup = loadKbSetup(session, final_program, *request);
    }
    runAllChecks(final_program, session, known, setup ? &setup->solverContext() : nullptr, options.target,
                 *given_horizon);
  }
  bool errors_left = session.diagnostics().errorCount() > errors_before;
  return finish(errors_left ? kExitErrors : kExitOk);
}

namespace {
const bool registered = registerCommand({"fix", "repair a program or LLM reply without changing its meaning", runFix});
}  // namespace

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
