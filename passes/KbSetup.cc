#include "passes/KbSetup.h"

#include <algorithm>

#include "kb/Schema.h"
#include "passes/PassManager.h"

namespace humanav::passes {

std::string kbFileOf(const std::string& kb) { return kb == "builtin" ? std::string() : kb; }

int horizonOf(int given, const ir::Program& program, int at_least) {
  if (given > 0) return given;
  // A program that names no junction (the paper's Listing 1: only variables) gets plan's default of
  // 3 junctions: at 1, "left, then straight, then right" would be a contradiction of our making.
  constexpr std::int64_t kPlanDefault = 3;
  std::int64_t largest = 0;
  const kb::Schema& schema = kb::Schema::builtin();
  for (const auto& statement : program.statements)
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool, bool) {
      const ir::PredicateSignature* signature = schema.lookup(atom.predicate.str(), atom.arity());
      if (!signature) return;
      for (std::size_t i = 0; i < atom.args.size(); ++i) {
        bool step = signature->arguments[i] == ir::Sort::Step || signature->arguments[i] == ir::Sort::Stage;
        if (step && atom.args[i].kind == ir::TermKind::Integer && atom.args[i].value <= 100)
          largest = std::max(largest, atom.args[i].value);
      }
    });
  if (largest == 0) largest = at_least > 0 ? at_least : kPlanDefault;  // --expect's length, when given
  return static_cast<int>(std::max<std::int64_t>(largest, at_least));
}

SolverContext& KbSetup::solverContext() {
  if (!context_) {
    context_.emplace();
    context_->horizon = horizon;
    for (std::size_t i = 0; i < problems.size(); ++i)
      context_->scenarios.push_back({scenario_names[i], &problems[i], longer_route[i]});
  }
  return *context_;
}

std::optional<KbSetup> loadKbSetup(SourceManager& sources, DiagnosticEngine& diagnostics, const ir::Program& program,
                                   const KbRequest& request) {
  KbSetup setup;
  setup.horizon = request.horizon;
  planner::ProblemOptions base;
  base.horizon = request.horizon;
  base.kb_file = kbFileOf(request.kb);
  base.traffic = request.traffic;
  base.allow_outside_fragment = request.allow_outside_fragment;
  base.constraints_dialect = program.dialect;
  base.constraint_programs.push_back(program);
  auto scenarios = request.scenarios;
  if (scenarios.empty()) scenarios.emplace_back("", std::vector<planner::SensorFact>{});
  for (bool longer : {false, true})
    for (const auto& [name, facts] : scenarios) {
      planner::ProblemOptions options = base;
      options.scenario = facts;
      if (longer) options.horizon = request.horizon + 2;
      auto problem = planner::Problem::load(options, sources, diagnostics);
      if (!problem) return std::nullopt;
      setup.problems.push_back(std::move(*problem));
      setup.scenario_names.push_back(name);
      setup.longer_route.push_back(longer);
    }
  return setup;
}

std::size_t runAllChecks(ir::Program& program, const CheckEnvironment& environment, const Knowledge* knowledge,
                         SolverContext* solver, std::optional<Dialect> target, int horizon) {
  std::size_t before = environment.diagnostics.errorCount();
  PassManagerOptions options;
  options.diagnostics = environment.diagnostic_options;
  auto manager = PassManager::create(options);
  if (!manager) return 0;
  AnalysisManager analyses;
  PassContext context(environment.sources, environment.diagnostics, analyses);
  context.dialect = program.dialect;
  context.requested = environment.requested;
  context.target = target;
  context.knowledge = knowledge;
  context.horizon = horizon;
  context.allow_scripts = environment.allow_scripts;
  context.solver = solver;
  manager->run(program, context);
  return environment.diagnostics.errorCount() - before;
}

}  // namespace humanav::passes
