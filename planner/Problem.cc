#include "planner/Problem.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "frontend/Parser.h"
#include "frontend/Reply.h"
#include "kb/KnowledgeBase.h"
#include "kb/Schema.h"
#include "planner/CompiledKb.h"
#include "planner/Fragment.h"

namespace humanav::planner {

std::string guardAtom(std::size_t index) { return "hv_on(" + std::to_string(index) + ")"; }

std::optional<ir::Program> parseConstraintFile(FileId file, Dialect dialect, SourceManager& sources,
                                               DiagnosticEngine& diagnostics) {
  FileId code = file;
  std::string_view name = sources.buffer(file).name;
  bool markdown_name = name.ends_with(".md") || name.ends_with(".markdown") || name.ends_with(".txt");
  if (markdown_name || frontend::looksLikeReply(sources.text(file))) {
    auto extracted = frontend::extractReplyCode(file, sources, diagnostics);
    if (!extracted) return std::nullopt;
    code = *extracted;
  }
  frontend::ParseOptions options;
  options.dialect = dialect;
  std::size_t errors_before = diagnostics.errorCount();
  ir::Program program = frontend::parseProgram(code, sources, diagnostics, options);
  if (diagnostics.errorCount() > errors_before) return std::nullopt;
  return program;
}

ir::Statement withGuard(const ir::Statement& statement, const std::string& guard_predicate, std::int64_t index) {
  ir::Statement guarded = statement;
  ir::Atom atom;
  atom.predicate = Symbol::intern(guard_predicate);
  atom.args.push_back(ir::Term::integer(index));
  ir::Literal guard = ir::Literal::ofAtom(atom);
  switch (guarded.kind) {
    case ir::StatementKind::Rule: guarded.as<ir::Rule>().body.push_back(guard); break;
    case ir::StatementKind::WeakConstraint: guarded.as<ir::WeakConstraint>().body.push_back(guard); break;
    case ir::StatementKind::Optimize:
      for (auto& element : guarded.as<ir::Optimize>().elements) element.condition.push_back(guard);
      break;
    default: break;
  }
  return guarded;
}

namespace {

// The planner's own atoms (guards hv_on, expectation hv_expect, sensor bridges hv_in, explanation
// twins hv_support) share one prefix that user constraints may not use: a user atom `hv_on(1)` would
// switch a guard. Returns false (reported, located) when a statement uses it.
}  // namespace

bool isReservedPredicate(std::string_view name) {
  for (std::string_view reserved : kReservedPredicates)
    if (name == reserved) return true;
  return false;
}

namespace {

bool refuseReservedNames(const ir::Statement& statement, DiagnosticEngine& diagnostics) {
  bool ok = true;
  ir::forEachAtom(statement, [&](const ir::Atom& atom, bool, bool) {
    std::string_view name = atom.predicate.str();
    if (!isReservedPredicate(name)) return;
    ok = false;
    diagnostics
        .report(DiagId::ReservedName, atom.range,
                fmt::format("the predicate '{}/{}' is one of the planner's own atoms, which it reserves", name,
                            atom.arity()))
        .note(fmt::format("the planner's guards, expectations and sensor bridges are hv_on, hv_expect, hv_in, "
                          "hv_support, ...; rename the predicate, e.g. 'my_{}'",
                          name.substr(3)));
  });
  return ok;
}

// The predicates a --kb FILE defines (its rule heads), which constraints may read but not define.
std::set<std::pair<std::string, std::size_t>> definedPredicates(const ir::Program& kb) {
  std::set<std::pair<std::string, std::size_t>> defined;
  for (const auto& statement : kb.statements)
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool in_head, bool) {
      if (in_head) defined.emplace(std::string(atom.predicate.str()), atom.arity());
    });
  return defined;
}

// What every program of the problem is emitted with, for clingo.
backend::EmitOptions clingoOptions() {
  backend::EmitOptions options;
  options.target = Dialect::Clingo;
  options.keep_comments = false;
  return options;
}

// Emits one program; false when something could not be expressed (already diagnosed).
bool emitClingo(const ir::Program& program, const backend::EmitOptions& options, DiagnosticEngine& diagnostics,
                backend::EmitResult& out) {
  out = backend::emit(program, options, diagnostics);
  return out.ok;
}

// `#const maxint = N.`: clingo's spelling of DLV's `#maxint = N.` (what `fix --to clingo` writes).
// The handbook declares the one bound of the program, so the constraints' bound is merged into it
// (the larger wins) instead of being declared twice, which clingo refuses.
bool isMaxIntConst(const ir::Statement& statement) {
  return statement.kind == ir::StatementKind::Const && statement.as<ir::Const>().name.str() == "maxint" &&
         statement.as<ir::Const>().value.kind == ir::TermKind::Integer;
}

// The largest `#maxint` among the statements (0 when none).
std::int64_t maxIntOf(const ir::Program& program) {
  std::int64_t value = 0;
  for (const auto& statement : program.statements) {
    if (statement.kind == ir::StatementKind::MaxInt) value = std::max(value, statement.as<ir::MaxIntDecl>().value);
    if (isMaxIntConst(statement)) value = std::max(value, statement.as<ir::Const>().value.value);
  }
  return value;
}

}  // namespace

std::optional<Problem> Problem::load(const ProblemOptions& options, SourceManager& sources,
                                     DiagnosticEngine& diagnostics) {
  Problem problem;
  problem.horizon_ = std::max(0, options.horizon);
  problem.traffic_ = options.traffic;
  problem.stats_ = options.stats;
  std::size_t errors_before = diagnostics.errorCount();
  const bool builtin_kb = options.kb_file.empty() && options.kb_buffer == kInvalidFile;
  const bool compiled = options.compiled_kb && builtin_kb;

  // The intrinsic knowledge base (unless it was compiled at build time: then only its buffer, for
  // the file:line of notes and explanations).
  FileId handbook_file = kInvalidFile;
  if (compiled) {
    handbook_file = *kb::addHandbookBuffer(sources, diagnostics);
  } else {
    const bool from_buffer = options.kb_buffer != kInvalidFile;
    solver::ScopedStat stat(options.stats, "parse",
                            from_buffer               ? std::string(sources.buffer(options.kb_buffer).name)
                            : options.kb_file.empty() ? std::string(kb::kHandbookName)
                                                      : options.kb_file);
    auto handbook = from_buffer ? kb::loadHandbookBuffer(options.kb_buffer, sources, diagnostics)
                                : kb::loadHandbook(sources, diagnostics, options.kb_file);
    if (!handbook) return std::nullopt;
    problem.kb_program_ = std::move(*handbook);
  }

  // The constraints, statement by statement (a #maxint among them is merged into the horizon's).
  std::int64_t constraint_maxint = 0;
  ir::Program guarded_program;
  std::vector<ir::Program> programs = options.constraint_programs;
  for (FileId file : options.constraint_files) {
    solver::ScopedStat stat(options.stats, "parse", std::string(sources.buffer(file).name));
    auto parsed = parseConstraintFile(file, options.constraints_dialect, sources, diagnostics);
    if (!parsed) return std::nullopt;
    programs.push_back(std::move(*parsed));
  }
  for (const auto& parsed : programs) constraint_maxint = std::max(constraint_maxint, maxIntOf(parsed));
  // The one bound of the whole program, computed here only: the horizon's (the pose grid) or the
  // constraints' own #maxint when larger. The handbook's horizon facts declare it (both paths
  // below), and the constraints are emitted beside it (besideKbEmitOptions).
  problem.maxint_ = std::max(kb::horizonLayout(problem.horizon_).maxint, constraint_maxint);
  const backend::EmitOptions beside_kb = problem.besideKbEmitOptions();
  {
    solver::ScopedStat stat(options.stats, "emit", "the constraints, statement by statement");
    for (auto& parsed : programs) {
      ir::Program* program = &parsed;
      guarded_program.dialect = program->dialect;
      bool reserved_ok = true;
      for (const auto& statement : program->statements)
        reserved_ok = refuseReservedNames(statement, diagnostics) && reserved_ok;
      FragmentOptions fragment;
      fragment.builtin_kb = builtin_kb;
      fragment.horizon_steps = problem.horizon_;
      fragment.allow_outside = options.allow_outside_fragment;
      if (!builtin_kb) fragment.kb_defined = definedPredicates(problem.kb_program_);
      FragmentResult checked = checkConstraintFragment(*program, fragment, diagnostics);
      if (!reserved_ok || !checked.ok) return std::nullopt;
      problem.outside_fragment_.insert(problem.outside_fragment_.end(), checked.outside.begin(), checked.outside.end());
      for (auto& statement : program->statements) {
        // #maxint is merged into the horizon's; #show is the planner's own (a constraint's `#show
        // cross_left(2) : cross_right(2).` would show an atom the answer set does not hold).
        if (statement.kind == ir::StatementKind::MaxInt || statement.kind == ir::StatementKind::Show ||
            isMaxIntConst(statement))
          continue;
        ConstraintStatement constraint;
        std::size_t index = problem.constraints_.size();
        constraint.guard = guardAtom(index);
        constraint.range = statement.range;
        ir::Program single;
        single.dialect = program->dialect;
        single.statements.push_back(statement);
        backend::EmitResult emitted;
        if (!emitClingo(single, beside_kb, diagnostics, emitted)) return std::nullopt;
        constraint.clingo = emitted.text;
        guarded_program.statements.push_back(withGuard(statement, "hv_on", static_cast<std::int64_t>(index)));
        constraint.statement = std::move(statement);
        problem.constraints_.push_back(std::move(constraint));
      }
    }
    if (!emitClingo(guarded_program, beside_kb, diagnostics, problem.guarded_)) return std::nullopt;
  }

  problem.compiled_ = compiled;
  problem.builtin_kb_ = builtin_kb;
  problem.handbook_file_ = handbook_file;
  problem.handbook_statements_ = problem.kb_program_.statements.size();
  if (!problem.emitKb(problem.horizon_, /*with_start=*/true, sources, diagnostics)) return std::nullopt;

  problem.scenario_facts_ = options.scenario;
  if (diagnostics.errorCount() > errors_before) return std::nullopt;
  return problem;
}

bool Problem::emitKb(int steps, bool with_start, SourceManager& sources, DiagnosticEngine& diagnostics) {
  if (compiled_) {
    // The handbook as compiled by the build, with the horizon and traffic facts printed directly.
    solver::ScopedStat stat(stats_, "emit", "the compiled handbook and the horizon facts");
    kb_emitted_ = assembleKb(builtinCompiledKb(), handbook_file_, steps, maxint_, traffic_, sources, with_start);
    return true;
  }
  // Horizon and traffic facts, emitted for clingo like the handbook (they carry DLV's #maxint).
  kb_program_.statements.resize(handbook_statements_);
  auto facts_program = kb::horizonFacts(steps, sources, diagnostics, with_start);
  if (!facts_program) return false;
  for (auto& statement : facts_program->statements)
    if (statement.kind == ir::StatementKind::MaxInt) statement.as<ir::MaxIntDecl>().value = maxint_;
  if (traffic_ == Traffic::Left) {
    auto traffic = kb::trafficFacts(Traffic::Left, sources, diagnostics);
    if (!traffic) return false;
    kb::appendProgram(*facts_program, std::move(*traffic));
  }
  // One program with the handbook, so that #int and the #maxint constant are emitted together.
  kb::appendProgram(kb_program_, std::move(*facts_program));
  solver::ScopedStat stat(stats_, "emit", "the knowledge base and the horizon facts");
  return emitClingo(kb_program_, clingoOptions(), diagnostics, kb_emitted_);
}

namespace {

std::string routeLengthText(int from, int to) {
  return "1 { hv_len(N) : N = " + std::to_string(from) + ".." + std::to_string(to) +
         " } 1.\n"
         "step(T) :- hv_len(N), T = 1..N.\n"
         "start(O,O,n) :- hv_len(N), O = 2*N+1.\n";
}

}  // namespace

std::optional<Problem> Problem::overRouteLengths(int from, int to, SourceManager& sources,
                                                 DiagnosticEngine& diagnostics) const {
  if (from < 1 || to < from) return std::nullopt;
  Problem problem = *this;
  problem.horizon_ = to;
  problem.route_from_ = from;
  problem.maxint_ = std::max(maxint_, kb::horizonLayout(to).maxint);
  if (!problem.emitKb(0, /*with_start=*/false, sources, diagnostics)) return std::nullopt;
  problem.horizon_text_ = routeLengthText(from, to);
  return problem;
}

std::string Problem::scenarioText() const {
  std::string text;
  for (const auto& fact : scenario_facts_) text += fact.atom + ".\n";
  return text;
}

backend::EmitOptions Problem::besideKbEmitOptions() const {
  backend::EmitOptions options = clingoOptions();
  options.maxint = maxint_;
  options.maxint_declared_elsewhere = true;
  return options;
}

std::string Problem::guardExternals() const {
  std::string text;
  for (const auto& constraint : constraints_)
    text += "#external " + constraint.guard + ". [free]\n";  // free: switched by assumptions
  return text;
}

std::string Problem::baseText() const { return kb_emitted_.text + "\n" + horizon_text_ + "\n" + scenarioText(); }

}  // namespace humanav::planner
