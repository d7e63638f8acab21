#include "passes/SolverAnalysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "backend/Emitter.h"
#include "ir/Printer.h"
#include "planner/Planner.h"
#include "planner/Verify.h"

namespace humanav::passes {

std::string SolverContext::scope(bool longer, std::string_view scenario) const {
  std::string routes = longer ? fmt::format("on routes of {} and {} junctions", horizon, horizon + 2)
                              : fmt::format("on a route of {} junction{}", horizon, horizon == 1 ? "" : "s");
  if (!scenario.empty()) return fmt::format("{}, in the scenario {}", routes, scenario);
  std::vector<std::string> named;
  for (const SolverScenario& s : scenarios)
    if (!s.name.empty() && std::find(named.begin(), named.end(), s.name) == named.end()) named.push_back(s.name);
  if (named.empty()) return routes + ", with no sensor report";
  if (named.size() == 1) return fmt::format("{}, in the scenario {}", routes, named.front());
  return fmt::format("{}, in each of the {} scenarios", routes, named.size());
}

const SolverFindings& SolverContext::findings(Dialect dialect, DiagnosticEngine& diagnostics) {
  if (!cached_) {
    // The probes' own solver warnings (an atom in no rule head, ...) repeat what the checks and the
    // real solve say about the program; errors and time-outs are passed on.
    DiagnosticEngine probe_engine(diagnostics.sources());
    CollectingDiagnosticConsumer collected;
    probe_engine.addConsumer(&collected);
    cached_ = analyseWithSolver(scenarios, dialect, probe_engine, options);
    probe_engine.flush();
    for (const Diagnostic& d : collected.diagnostics) {
      if (d.severity < Severity::Error && d.diag != DiagId::SolverTimeout) continue;
      Diagnostic& forwarded = diagnostics.report(d.diag, d.range, d.message);
      forwarded.notes = d.notes;
      forwarded.fixits = d.fixits;
    }
  }
  return *cached_;
}

std::optional<std::size_t> statementIndex(const planner::Problem& problem, const SourceRange& range) {
  const auto& constraints = problem.constraints();
  for (std::size_t i = 0; i < constraints.size(); ++i)
    if (constraints[i].range.file == range.file && constraints[i].range.begin == range.begin &&
        constraints[i].range.end == range.end)
      return i;
  return std::nullopt;
}

namespace {

bool isConstraint(const ir::Statement& statement) {
  return statement.kind == ir::StatementKind::Rule && statement.as<ir::Rule>().head.kind == ir::HeadKind::None;
}

bool simpleTerm(const ir::Term& term) {
  switch (term.kind) {
    case ir::TermKind::Integer:
    case ir::TermKind::String:
    case ir::TermKind::Constant:
    case ir::TermKind::Variable:
    case ir::TermKind::Anonymous: return true;
    case ir::TermKind::Function:
    case ir::TermKind::Tuple: return std::all_of(term.args.begin(), term.args.end(), simpleTerm);
    default: return false;
  }
}

// A body literal that can be probed on its own: a positive plain atom with simple arguments.
bool probeable(const ir::Literal& literal) {
  return literal.kind == ir::LiteralKind::Atom && literal.sign == ir::NafSign::None && !literal.conditional &&
         std::all_of(literal.atom.args.begin(), literal.atom.args.end(), simpleTerm);
}

ir::Literal probeAtom(const char* name, const std::vector<std::int64_t>& args) {
  ir::Atom atom;
  atom.predicate = Symbol::intern(name);
  for (std::int64_t a : args) atom.args.push_back(ir::Term::integer(a));
  return ir::Literal::ofAtom(atom);
}

std::string fireAtom(std::size_t i) { return fmt::format("hv_fire({})", i); }
std::string litAtom(std::size_t i, std::size_t k) { return fmt::format("hv_lit({},{})", i, k); }

// The probe rules of every integrity constraint, emitted for clingo (nullopt: they could not be, and
// no probe may then report anything).
std::optional<std::string> probeRules(const planner::Problem& problem, Dialect dialect, DiagnosticEngine& diagnostics) {
  ir::Program probes;
  probes.dialect = dialect;
  const auto& constraints = problem.constraints();
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const ir::Statement& statement = constraints[i].statement;
    if (!isConstraint(statement)) continue;
    ir::Statement fire = statement;
    fire.comments.clear();
    auto& rule = fire.as<ir::Rule>();
    rule.head.kind = ir::HeadKind::Disjunction;
    rule.head.disjuncts = {probeAtom("hv_fire", {static_cast<std::int64_t>(i)})};
    probes.statements.push_back(fire);
    const auto& body = statement.as<ir::Rule>().body;
    for (std::size_t k = 0; k < body.size(); ++k) {
      if (!probeable(body[k])) continue;
      ir::Statement lit = statement;
      lit.comments.clear();
      auto& lit_rule = lit.as<ir::Rule>();
      lit_rule.head.kind = ir::HeadKind::Disjunction;
      lit_rule.head.disjuncts = {probeAtom("hv_lit", {static_cast<std::int64_t>(i), static_cast<std::int64_t>(k)})};
      lit_rule.body = {body[k]};
      probes.statements.push_back(std::move(lit));
    }
  }
  backend::EmitResult emitted = backend::emit(probes, problem.besideKbEmitOptions(), diagnostics);
  if (!emitted.ok) return std::nullopt;
  return emitted.text;
}

// One scenario's grounding and the questions asked of it.
class Probe {
 public:
  Probe(const planner::Problem& problem, Dialect dialect, DiagnosticEngine& diagnostics,
        const SolverAnalysisOptions& options)
      : problem_(problem), ground_(problem, diagnostics, solveOptions(options)), options_(options) {
    auto probes = probeRules(problem, dialect, diagnostics);
    if (!probes) return;  // grounded_ stays false
    ground_.addText(*probes);
    ground_.addText("#defined hv_fire/1. #defined hv_lit/2.\n");
    grounded_ = ground_.ground();
  }
  bool grounded() const { return grounded_; }
  std::size_t size() const { return problem_.constraints().size(); }

  // Satisfiable with exactly the guards in `on` switched on, plus the extra assumptions?
  std::optional<bool> sat(const std::vector<bool>& on, const std::vector<std::string>& extra = {}) {
    solver::SolveOptions o = solveOptions(options_);
    o.model_limit = 1;
    auto result = ground_.solver().solve(o, assumptions(on, extra));
    if (result.status == solver::SolveStatus::Satisfiable) return true;
    if (result.status == solver::SolveStatus::Unsatisfiable) return false;
    return std::nullopt;
  }

  // Every answer set (its shown atoms), or nullopt when undecided or above the model limit.
  std::optional<std::set<std::vector<std::string>>> models(const std::vector<bool>& on) {
    solver::SolveOptions o = solveOptions(options_);
    o.model_limit = options_.max_models + 1;
    auto result = ground_.solver().solve(o, assumptions(on, {}));
    if (result.status == solver::SolveStatus::Error || result.status == solver::SolveStatus::Unknown)
      return std::nullopt;
    if (result.models.size() > options_.max_models) return std::nullopt;
    std::set<std::vector<std::string>> all;
    for (auto& model : result.models) all.insert(std::move(model.atoms));
    return all;
  }

 private:
  static solver::SolveOptions solveOptions(const SolverAnalysisOptions& options) {
    solver::SolveOptions o;
    o.time_limit_seconds = options.time_limit_seconds;
    return o;
  }
  std::vector<std::string> assumptions(const std::vector<bool>& on, const std::vector<std::string>& extra) const {
    std::vector<std::string> all;
    for (std::size_t j = 0; j < on.size(); ++j) all.push_back((on[j] ? "" : "-") + planner::guardAtom(j));
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  }

  const planner::Problem& problem_;
  planner::GroundProblem ground_;
  SolverAnalysisOptions options_;
  bool grounded_ = false;
};

// The smallest (subset-minimal) set of guards in `candidates` that keeps `unsat(on)` true.
template <class Unsat>
std::optional<std::vector<std::size_t>> shrink(const std::vector<std::size_t>& candidates, std::size_t n, Unsat unsat) {
  std::vector<std::size_t> kept = candidates;
  for (std::size_t c : candidates) {
    std::vector<bool> on(n, false);
    for (std::size_t k : kept)
      if (k != c) on[k] = true;
    auto still = unsat(on);
    if (!still) return std::nullopt;
    if (*still) kept.erase(std::find(kept.begin(), kept.end(), c));
  }
  return kept;
}

std::string atomText(const ir::Atom& atom) {
  std::string text = (atom.classical_negation ? "-" : "") + std::string(atom.predicate.str());
  if (!atom.args.empty()) {
    text += "(";
    for (std::size_t i = 0; i < atom.args.size(); ++i) text += (i ? "," : "") + ir::dumpTerm(atom.args[i]);
    text += ")";
  }
  return text;
}

struct ScenarioFindings {
  std::map<std::size_t, StatementFinding> vacuous, subsumed, no_effect;
};

// Vacuous, subsumed and no-effect statements of one scenario. `base` says which statements are on.
bool examine(Probe& probe, const planner::Problem& problem, const SolverAnalysisOptions& options,
             ScenarioFindings& found) {
  const auto& constraints = problem.constraints();
  std::size_t n = constraints.size();
  std::vector<bool> on(n, true);
  auto all_models = probe.models(on);
  for (std::size_t i = n; i-- > 0;) {
    const ir::Statement& statement = constraints[i].statement;
    if (isConstraint(statement)) {
      std::vector<bool> off(n, false);
      auto fires_alone = probe.sat(off, {fireAtom(i)});
      if (!fires_alone) return false;
      if (!*fires_alone) {
        StatementFinding finding{i, constraints[i].range, {}, ""};
        const auto& body = statement.as<ir::Rule>().body;
        for (std::size_t k = 0; k < body.size() && finding.reason.empty(); ++k) {
          if (!probeable(body[k])) continue;
          auto holds = probe.sat(off, {litAtom(i, k)});
          if (!holds) return false;
          if (!*holds)
            finding.reason = fmt::format("'{}' is never true under the knowledge base", atomText(body[k].atom));
        }
        if (!finding.reason.empty()) {
          found.vacuous.emplace(i, std::move(finding));
        } else {
          finding.reason = "the knowledge base already excludes every answer set this constraint would remove";
          found.subsumed.emplace(i, std::move(finding));
        }
        on[i] = false;
        continue;
      }
      std::vector<bool> others = on;
      others[i] = false;
      auto fires = probe.sat(others, {fireAtom(i)});
      if (!fires) return false;
      if (!*fires) {
        std::vector<std::size_t> candidates;
        for (std::size_t j = 0; j < n; ++j)
          if (others[j]) candidates.push_back(j);
        auto core = shrink(candidates, n, [&](const std::vector<bool>& subset) -> std::optional<bool> {
          auto s = probe.sat(subset, {fireAtom(i)});
          if (!s) return std::nullopt;
          return !*s;
        });
        if (!core) return false;
        StatementFinding finding{i, constraints[i].range, {}, "implied by the other statements"};
        for (std::size_t j : *core) finding.because.push_back(constraints[j].range);
        found.subsumed.emplace(i, std::move(finding));
        on[i] = false;
        continue;
      }
    }
    // no-effect: the same answer sets without the statement (only directives without meaning skipped).
    if (statement.kind != ir::StatementKind::Rule || !all_models) continue;
    std::vector<bool> without = on;
    without[i] = false;
    auto models = probe.models(without);
    if (!models) continue;
    if (*models == *all_models) {
      found.no_effect.emplace(i,
                              StatementFinding{i, constraints[i].range, {}, "removing it leaves the same answer sets"});
      on[i] = false;
    }
  }
  (void)options;
  return true;
}

}  // namespace

SolverFindings analyseWithSolver(const std::vector<SolverScenario>& scenarios, Dialect dialect,
                                 DiagnosticEngine& diagnostics, const SolverAnalysisOptions& options) {
  SolverFindings findings;
  std::optional<ScenarioFindings> common;
  bool robust = true;  // the longer routes confirm subsumed and no-effect findings
  std::optional<ScenarioFindings> longer;
  for (const SolverScenario& scenario : scenarios) {
    const planner::Problem& problem = *scenario.problem;
    Probe probe(problem, dialect, diagnostics, options);
    if (!probe.grounded()) {
      findings.decided = false;
      return findings;
    }
    std::size_t n = probe.size();
    if (scenario.longer_route) {
      auto whole = probe.sat(std::vector<bool>(n, true));
      ScenarioFindings found;
      if (!whole || !*whole || n > options.max_statements || !examine(probe, problem, options, found)) {
        robust = false;
        continue;
      }
      if (!longer) {
        longer = std::move(found);
        continue;
      }
      for (auto pair :
           {std::make_pair(&longer->subsumed, &found.subsumed), std::make_pair(&longer->no_effect, &found.no_effect)})
        for (auto it = pair.first->begin(); it != pair.first->end();)
          it = pair.second->count(it->first) ? std::next(it) : pair.first->erase(it);
      continue;
    }
    auto kb_alone = probe.sat(std::vector<bool>(n, false));
    if (!kb_alone) {
      findings.decided = false;
      return findings;
    }
    if (!*kb_alone) {
      findings.kb_inconsistent = true;
      findings.inconsistent_scenario = scenario.name;
      return findings;
    }
    auto whole = probe.sat(std::vector<bool>(n, true));
    if (!whole) {
      findings.decided = false;
      return findings;
    }
    if (!*whole) {
      std::vector<std::size_t> all(n);
      for (std::size_t j = 0; j < n; ++j) all[j] = j;
      auto core = shrink(all, n, [&](const std::vector<bool>& on) -> std::optional<bool> {
        auto s = probe.sat(on);
        if (!s) return std::nullopt;
        return !*s;
      });
      if (!core) {
        findings.decided = false;
        return findings;
      }
      for (std::size_t j : *core) findings.conflict.push_back(problem.constraints()[j].range);
      findings.inconsistent_scenario = scenario.name;
      return findings;  // with no answer set, nothing else is meaningful
    }
    if (n > options.max_statements) continue;
    ScenarioFindings found;
    if (!examine(probe, problem, options, found)) {
      findings.decided = false;
      return findings;
    }
    if (!common) {
      common = std::move(found);
      continue;
    }
    // Only what holds in every scenario (the same statement indices: one program, several scenarios).
    for (auto pair :
         {std::make_pair(&common->vacuous, &found.vacuous), std::make_pair(&common->subsumed, &found.subsumed),
          std::make_pair(&common->no_effect, &found.no_effect)})
      for (auto it = pair.first->begin(); it != pair.first->end();)
        it = pair.second->count(it->first) ? std::next(it) : pair.first->erase(it);
  }
  bool any_longer =
      std::any_of(scenarios.begin(), scenarios.end(), [](const SolverScenario& s) { return s.longer_route; });
  if (common && any_longer) {
    if (!robust || !longer) {
      common->subsumed.clear();
      common->no_effect.clear();
    } else {
      for (auto pair : {std::make_pair(&common->subsumed, &longer->subsumed),
                        std::make_pair(&common->no_effect, &longer->no_effect)})
        for (auto it = pair.first->begin(); it != pair.first->end();)
          it = pair.second->count(it->first) ? std::next(it) : pair.first->erase(it);
    }
  }
  if (common) {
    for (auto& [index, finding] : common->vacuous) findings.vacuous.push_back(finding);
    for (auto& [index, finding] : common->subsumed) findings.subsumed.push_back(finding);
    for (auto& [index, finding] : common->no_effect) findings.no_effect.push_back(finding);
  }
  return findings;
}

std::optional<bool> plansUnchangedWithout(const std::vector<SolverScenario>& scenarios,
                                          const std::vector<std::size_t>& removed, SourceManager& sources,
                                          DiagnosticEngine& diagnostics) {
  for (const SolverScenario& scenario : scenarios) {
    if (scenario.longer_route) continue;
    auto same = planner::removalKeepsPlans(*scenario.problem, removed, sources, diagnostics);
    if (!same || !*same) return same;
  }
  return true;
}

}  // namespace humanav::passes
