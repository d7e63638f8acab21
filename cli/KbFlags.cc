#include "cli/KbFlags.h"

#include <algorithm>

#include "kb/Schema.h"
#include "passes/PassManager.h"

namespace humanav::cli {

void addKbFlags(ArgParser& args, const std::string& kb_default) {
  args.option("--kb", "builtin|FILE", "the knowledge base: the built-in handbook or a file", kb_default);
  args.option("--horizon", "N",
              "number of junctions ahead (default: the largest junction the program names, 3 when it names none)");
  args.repeated("--scenario", "FILE", "sensor facts (ASP facts or JSON lines); repeatable, each one checked");
  args.option("--traffic", "SIDE", "traffic side", "right").choices({"right", "left"});
  args.flag("--allow-outside-fragment",
            "let constraint statements outside the planner's fragment through (warned; gate's meaning stage then "
            "says the meaning is not proven)");
}

std::optional<int> kbHorizonFlag(const ArgParser& args) {
  if (!args.has("--horizon")) return 0;
  auto value = parseCount(args.value("--horizon"));
  if (!value || *value < 1 || *value > 10000) return std::nullopt;
  return static_cast<int>(*value);
}

std::vector<planner::SensorFact> sensorFacts(const kb::Scenario& scenario) {
  std::vector<planner::SensorFact> facts;
  for (const auto& fact : scenario.facts) facts.push_back({fact.text(), fact.statement.range});
  return facts;
}

std::optional<KbSetup> loadKbSetup(Session& session, const ir::Program& program, const KbRequest& request) {
  return passes::loadKbSetup(session.sources(), session.diagnostics(), program, request);
}

std::optional<KbRequest> kbRequestFromFlags(const ArgParser& args, Session& session, int horizon) {
  KbRequest request;
  request.kb = args.value("--kb").empty() ? "builtin" : args.value("--kb");
  request.horizon = horizon;
  request.allow_outside_fragment = args.has("--allow-outside-fragment");
  request.traffic = args.value("--traffic") == "left" ? planner::Traffic::Left : planner::Traffic::Right;
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = horizon;
  scenario_options.dialect = session.options().parse.dialect;
  for (const auto& path : args.values("--scenario")) {
    auto scenario = kb::loadScenarioFile(path, session.sources(), session.diagnostics(), scenario_options);
    if (!scenario) return std::nullopt;
    request.scenarios.emplace_back(path, sensorFacts(*scenario));
  }
  return request;
}

std::size_t runAllChecks(ir::Program& program, Session& session, const passes::Knowledge* knowledge,
                         passes::SolverContext* solver, std::optional<Dialect> target, int horizon) {
  passes::CheckEnvironment environment{session.sources(), session.diagnostics(), &session.options().diagnostics,
                                       session.options().parse.dialect, session.options().parse.allow_scripts};
  return passes::runAllChecks(program, environment, knowledge, solver, target, horizon);
}

}  // namespace humanav::cli
