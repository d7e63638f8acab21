// `humanav plan`: the answer sets of KB + scenario + constraints as maneuver plans (and, with
// --explain, why each maneuver is what it is). Also defines the flags shared with verify and drive.
#ifdef HUMANAV_HAVE_PLANNER
#include <ostream>

#include "cli/PlannerFlags.h"
#include "kb/Scenario.h"
#include "planner/Explain.h"
#include "planner/Planner.h"

namespace humanav::cli {

void addPlannerFlags(ArgParser& args, const std::string& default_horizon) {
  args.repeated("--constraints", "FILE", "constraints (any dialect, or a raw LLM reply); '-' reads standard input");
  args.repeated("--scenario", "FILE", "sensor facts: ASP facts or JSON lines");
  args.option("--horizon", "N", "number of junctions ahead", default_horizon);
  args.option("--traffic", "SIDE", "traffic side", "right").choices({"right", "left"});
  args.option("--kb", "builtin|FILE", "the knowledge base: the built-in handbook (default) or a file", "builtin");
  args.option("--format", "FORMAT", "output format", "text").choices({"text", "json"});
  addInputFlags(args);
}

std::optional<int> horizonFlag(const ArgParser& args) {
  auto value = parseCount(args.value("--horizon"));
  if (!value || *value > 10000) return std::nullopt;
  return static_cast<int>(*value);
}

std::optional<planner::Problem> loadPlannerProblem(const ArgParser& args, Session& session, int& status,
                                                   std::optional<int> horizon_override) {
  planner::ProblemOptions options;
  options.horizon = horizon_override ? *horizon_override : horizonFlag(args).value_or(3);
  options.traffic = args.value("--traffic") == "left" ? planner::Traffic::Left : planner::Traffic::Right;
  options.kb_file = args.value("--kb") == "builtin" ? std::string() : args.value("--kb");
  options.constraints_dialect = session.options().parse.dialect;
  for (const auto& path : args.values("--constraints")) {
    auto file = session.read(path);
    if (!file) {
      status = kExitUsage;
      return std::nullopt;
    }
    ir::Program program;
    auto parsed = session.parse(*file, std::nullopt, program);
    if (!parsed || !parsed->summary.ok) {
      status = kExitErrors;
      return std::nullopt;
    }
    options.constraint_programs.push_back(std::move(program));
  }
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = options.horizon;
  scenario_options.dialect = session.options().parse.dialect;
  for (const auto& path : args.values("--scenario")) {
    auto scenario = kb::loadScenarioFile(path, session.sources(), session.diagnostics(), scenario_options);
    if (!scenario) {
      status = kExitUsage;
      return std::nullopt;
    }
    for (const auto& fact : scenario->facts) options.scenario.push_back({fact.text(), fact.statement.range});
  }
  if (session.diagnostics().hasErrors()) {
    status = kExitErrors;
    return std::nullopt;
  }
  auto problem = planner::Problem::load(options, session.sources(), session.diagnostics());
  if (!problem) status = kExitErrors;
  return problem;
}

namespace {

int runPlan(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("plan", "humanav plan --constraints FILE [--scenario FILE] [--horizon N] [options]",
                 "Plans maneuvers: the answer sets of the driving knowledge base, the scenario's sensor facts\n"
                 "and the constraints, one plan per answer set (junction kind, maneuver, exit, detour per step),\n"
                 "sorted. --explain says for each maneuver which KB rules and sensor facts support it and which\n"
                 "constraints rule out the other maneuvers (file:line of each).\n"
                 "Exit status: 0 plans found, 1 no plan or errors, 2 usage or I/O error.");
  addPlannerFlags(args, "3");
  // A cap, not "all": a long horizon with unknown junctions has 2^H plans, and plan must not hang.
  args.option("-n", "N", "compute at most N answer sets (0 = all)", "1000").alias("--models");
  args.flag("--explain", "explain every maneuver of every plan");
  args.flag("--emit-program", "print the clingo program (KB + horizon + scenario + constraints) instead of solving");
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok) return args.exitCode(status, context.out);
  if (!horizonFlag(args)) return args.usageError(context.err, "--horizon needs a number of junctions, got '" + args.value("--horizon") + "'");
  auto models = parseCount(args.value("-n"));
  if (!models) return args.usageError(context.err, "-n needs a number of models, got '" + args.value("-n") + "'");
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;

  Session session(context, *input);
  int status = kExitOk;
  auto problem = loadPlannerProblem(args, session, status);
  if (!problem) {
    session.finish();
    return status;
  }
  bool json = args.value("--format") == "json";
  if (args.has("--emit-program")) {
    session.finish();
    context.out << problem->baseText();
    for (const auto& constraint : problem->constraints()) context.out << constraint.clingo;
    return kExitOk;
  }
  if (args.has("--explain")) {
    auto explanations = planner::explain(*problem, session.sources(), session.diagnostics(), *models);
    session.finish();
    if (!explanations) return kExitErrors;
    if (json) {
      nlohmann::ordered_json j;
      j["answer_sets"] = explanations->size();
      nlohmann::ordered_json plans = nlohmann::ordered_json::array();
      for (const auto& e : *explanations) plans.push_back(planner::explanationToJson(e));
      j["plans"] = plans;
      context.out << planner::dumpJson(j) << "\n";
    } else {
      for (std::size_t i = 0; i < explanations->size(); ++i)
        context.out << "Plan " << i + 1 << ": " << planner::explanationToText((*explanations)[i]);
      context.out << "Plans: " << explanations->size() << "\n";
    }
    return explanations->empty() ? kExitErrors : kExitOk;
  }
  auto result = planner::plan(*problem, session.diagnostics(), *models);
  session.finish();
  if (!result) return kExitErrors;
  if (json) context.out << planner::dumpJson(planner::planResultToJson(*result)) << "\n";
  else context.out << planner::planResultToText(*result);
  return result->answer_sets == 0 ? kExitErrors : kExitOk;
}

const bool registered = registerCommand({"plan", "plan maneuvers from constraints and sensor facts", runPlan});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
