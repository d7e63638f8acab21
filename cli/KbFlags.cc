#include "cli/KbFlags.h"

#include <algorithm>

#include "kb/Scenario.h"
#include "kb/Schema.h"
#include "passes/PassManager.h"

namespace humanav::cli {

void addKbFlags(ArgParser& args, const std::string& kb_default) {
  args.option("--kb", "builtin|FILE", "the knowledge base: the built-in handbook or a file", kb_default);
  args.option("--horizon", "N", "number of junctions ahead (default: the largest junction the program names)");
  args.repeated("--scenario", "FILE", "sensor facts (ASP facts or JSON lines); repeatable, each one checked");
  args.option("--traffic", "SIDE", "traffic side", "right").choices({"right", "left"});
}

std::string kbFileOf(const ArgParser& args) {
  std::string kb = args.value("--kb");
  return kb == "builtin" ? std::string() : kb;
}

std::optional<int> horizonOf(const ArgParser& args, const ir::Program& program, int at_least) {
  if (args.has("--horizon")) {
    auto value = parseCount(args.value("--horizon"));
    if (!value || *value > 10000) return std::nullopt;
    return static_cast<int>(*value);
  }
  std::int64_t largest = std::max(1, at_least);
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
  return static_cast<int>(largest);
}

passes::SolverContext& KbSetup::solverContext() {
  if (!context_) {
    context_.emplace();
    context_->horizon = horizon;
    for (std::size_t i = 0; i < problems.size(); ++i)
      context_->scenarios.push_back({scenario_names[i], &problems[i], longer_route[i]});
  }
  return *context_;
}

std::optional<KbSetup> loadKbSetup(const ArgParser& args, Session& session, const ir::Program& program, int horizon,
                                   int& status) {
  KbSetup setup;
  setup.horizon = horizon;
  planner::ProblemOptions base;
  base.horizon = horizon;
  base.kb_file = kbFileOf(args);
  base.traffic = args.value("--traffic") == "left" ? planner::Traffic::Left : planner::Traffic::Right;
  base.constraints_dialect = program.dialect;
  base.constraint_programs.push_back(program);
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = horizon;
  scenario_options.dialect = session.options().parse.dialect;
  std::vector<std::pair<std::string, std::vector<planner::SensorFact>>> scenarios;
  for (const auto& path : args.values("--scenario")) {
    auto scenario = kb::loadScenarioFile(path, session.sources(), session.diagnostics(), scenario_options);
    if (!scenario) {
      status = kExitUsage;
      return std::nullopt;
    }
    std::vector<planner::SensorFact> facts;
    for (const auto& fact : scenario->facts) facts.push_back({fact.text(), fact.statement.range});
    scenarios.emplace_back(path, std::move(facts));
  }
  if (session.diagnostics().hasErrors()) {
    status = kExitErrors;
    return std::nullopt;
  }
  if (scenarios.empty()) scenarios.emplace_back("", std::vector<planner::SensorFact>{});
  for (bool longer : {false, true})
    for (auto& [name, facts] : scenarios) {
      planner::ProblemOptions options = base;
      options.scenario = facts;
      if (longer) options.horizon = horizon + 2;
      auto problem = planner::Problem::load(options, session.sources(), session.diagnostics());
      if (!problem) {
        status = kExitErrors;
        return std::nullopt;
      }
      setup.problems.push_back(std::move(*problem));
      setup.scenario_names.push_back(name);
      setup.longer_route.push_back(longer);
    }
  return setup;
}

}  // namespace humanav::cli

namespace humanav::cli {

std::size_t runAllChecks(ir::Program& program, Session& session, passes::SolverContext* solver) {
  std::size_t before = session.diagnostics().errorCount();
  auto manager = passes::PassManager::create({});
  if (!manager) return 0;
  passes::PassContext context{session.sources(), session.diagnostics(), program.dialect, solver};
  manager->runOnProgram(program, context);
  return session.diagnostics().errorCount() - before;
}

}  // namespace humanav::cli
