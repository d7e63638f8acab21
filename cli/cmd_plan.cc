// `humanav plan`: the answer sets of KB + scenario + constraints as maneuver plans (and, with
// --explain, why each maneuver is what it is). Also defines the flags shared with verify and drive.
#ifdef HUMANAV_HAVE_PLANNER
#include <algorithm>
#include <cstdio>
#include <ostream>

#include "backend/ManeuverLowering.h"
#include "cli/InstructionInput.h"
#include "cli/PlannerFlags.h"
#include "cli/Supervisor.h"
#include "frontend/nl/Instruction.h"
#include "kb/Scenario.h"
#include "planner/Explain.h"
#include "planner/PlanPicture.h"
#include "planner/Planner.h"

namespace humanav::cli {

void addPlannerFlags(ArgParser& args, const std::string& default_horizon, const std::vector<std::string>& formats,
                     const std::string& default_format) {
  args.repeated("--constraints", "FILE", "constraints (any dialect, or a raw LLM reply); '-' reads standard input");
  args.repeated("--scenario", "FILE", "sensor facts: ASP facts or JSON lines");
  args.option("--horizon", "N", "number of junctions ahead", default_horizon);
  args.option("--traffic", "SIDE", "traffic side", "right").choices({"right", "left"});
  args.option("--kb", "builtin|FILE", "the knowledge base: the built-in handbook (default) or a file", "builtin");
  args.option("--format", "FORMAT",
              formats.size() > 2 ? "output format (svg: the plans drawn as roads)" : "output format", default_format)
      .choices(formats);
  args.flag("--stats", "time every parse, ground and solve (standard error; with --format json, a \"stats\" member)");
  args.flag("--allow-outside-fragment",
            "let statements outside the constraint fragment through (warned; verify and gate then say the meaning "
            "is not proven)");
  addInputFlags(args);
  addLimitFlags(args, "stop when grounding and solving take longer than SECONDS (drive: each event)");
}

bool startPlannerWork(const ArgParser& args, const InputOptions& input, std::ostream& err) {
  std::optional<ResourceLimits> limits = readLimitFlags(args, err);
  if (!limits) return false;
  startSupervisedWork(*limits, input.diagnostics_format == DiagnosticFormat::Json);
  return true;
}

std::optional<PlannerWork> startPlannerWork(const ArgParser& args, std::ostream& err, int& exit,
                                            const std::function<std::optional<int>()>& check) {
  if (!horizonFlag(args)) {
    exit = args.usageError(err, "--horizon needs a number of junctions, got '" + args.value("--horizon") + "'");
    return std::nullopt;
  }
  auto models = parseCount(args.value("-n"));
  if (!models) {
    exit = args.usageError(err, "-n needs a number of models, got '" + args.value("-n") + "'");
    return std::nullopt;
  }
  auto input = readInputFlags(args, err);
  if (!input) {
    exit = kExitUsage;
    return std::nullopt;
  }
  if (check)
    if (auto failed = check()) {
      exit = *failed;
      return std::nullopt;
    }
  if (!startPlannerWork(args, *input, err)) {
    exit = kExitUsage;
    return std::nullopt;
  }
  return PlannerWork{std::move(*input), *models};
}

PlannerRun::PlannerRun(const ArgParser& args, CommandContext& context, const InputOptions& input)
    : session(context, input), timing(args.has("--stats") ? &stats : nullptr), args_(args) {}

std::optional<planner::Problem> PlannerRun::load(int& status, std::optional<int> horizon_override, bool kb_ir,
                                                 const ir::Program* extra) {
  auto problem = loadPlannerProblem(args_, session, status, horizon_override, timing, kb_ir, extra);
  if (!problem) session.finish();
  return problem;
}

std::string constraintFiles(const ArgParser& args) {
  std::string files;
  for (const auto& path : args.values("--constraints")) files += (files.empty() ? "" : ", ") + path;
  return files;
}

nlohmann::ordered_json statsToJson(const solver::Stats& stats, std::size_t from) {
  nlohmann::ordered_json calls = nlohmann::ordered_json::array();
  std::vector<std::pair<std::string, double>> totals;
  const auto& all = stats.calls();
  for (std::size_t i = from; i < all.size(); ++i) {
    const solver::CallStat& call = all[i];
    nlohmann::ordered_json c;
    c["phase"] = call.phase;
    c["what"] = call.what;
    c["ms"] = call.seconds * 1000.0;
    if (call.models) c["models"] = *call.models;
    if (call.ground_atoms) c["atoms"] = *call.ground_atoms;
    if (call.ground_rules) c["rules"] = *call.ground_rules;
    calls.push_back(c);
    auto it = std::find_if(totals.begin(), totals.end(), [&](const auto& t) { return t.first == call.phase; });
    if (it == totals.end())
      totals.emplace_back(call.phase, call.seconds);
    else
      it->second += call.seconds;
  }
  nlohmann::ordered_json total = nlohmann::ordered_json::object();
  for (const auto& [phase, seconds] : totals) total[phase] = seconds * 1000.0;
  nlohmann::ordered_json j;
  j["calls"] = calls;
  j["total_ms"] = total;
  return j;
}

void printStats(const solver::Stats& stats, std::ostream& err, std::size_t from) {
  nlohmann::ordered_json j = statsToJson(stats, from);
  char buffer[64];
  for (const auto& call : j["calls"]) {
    std::snprintf(buffer, sizeof buffer, "%-7s %9.3f ms  ", call["phase"].get<std::string>().c_str(),
                  call["ms"].get<double>());
    err << "stats: " << buffer << call["what"].get<std::string>();
    if (call.contains("models")) err << ", " << call["models"].get<std::size_t>() << " model(s)";
    if (call.contains("atoms"))
      err << ", program " << call["atoms"].get<std::int64_t>() << " atoms / " << call["rules"].get<std::int64_t>()
          << " rules";
    err << "\n";
  }
  for (const auto& [phase, ms] : j["total_ms"].items()) {
    std::snprintf(buffer, sizeof buffer, "%-7s %9.3f ms", phase.c_str(), ms.get<double>());
    err << "stats: total " << buffer << "\n";
  }
}

std::optional<int> horizonFlag(const ArgParser& args) {
  auto value = parseCount(args.value("--horizon"));
  if (!value || *value > 10000) return std::nullopt;
  return static_cast<int>(*value);
}

std::optional<planner::Problem> loadPlannerProblem(const ArgParser& args, Session& session, int& status,
                                                   std::optional<int> horizon_override, solver::Stats* stats,
                                                   bool kb_ir, const ir::Program* extra) {
  planner::ProblemOptions options;
  options.stats = stats;
  options.compiled_kb = !kb_ir;
  options.allow_outside_fragment = args.has("--allow-outside-fragment");
  options.horizon = horizon_override ? *horizon_override : horizonFlag(args).value_or(3);
  options.traffic = args.value("--traffic") == "left" ? planner::Traffic::Left : planner::Traffic::Right;
  if (args.has("--kb") && args.value("--kb") != "builtin") {
    // Read like every other input (size limit, '-', not a directory): an unreadable --kb is exit 2.
    auto kb_file = session.read(args.value("--kb"), Origin::KnowledgeBase);
    if (!kb_file) {
      status = kExitUsage;
      return std::nullopt;
    }
    options.kb_buffer = *kb_file;
  }
  options.constraints_dialect = session.options().parse.dialect;
  for (const auto& path : args.values("--constraints")) {
    auto file = session.read(path);
    if (!file) {
      status = kExitUsage;
      return std::nullopt;
    }
    ir::Program program;
    solver::ScopedStat stat(stats, "parse", path);
    auto parsed = session.parse(*file, std::nullopt, program);
    if (!parsed || !parsed->summary.ok) {
      status = kExitErrors;
      return std::nullopt;
    }
    options.constraint_programs.push_back(std::move(program));
  }
  if (extra) options.constraint_programs.push_back(*extra);
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = options.horizon;
  scenario_options.dialect = session.options().parse.dialect;
  for (const auto& path : args.values("--scenario")) {
    // Every input may be '-' (standard input, read once).
    auto file = session.read(path, Origin::Scenario);
    if (!file) {
      status = kExitUsage;
      return std::nullopt;
    }
    kb::Scenario scenario = kb::loadScenario(*file, session.sources(), session.diagnostics(), scenario_options);
    for (const auto& fact : scenario.facts) options.scenario.push_back({fact.text(), fact.statement.range});
  }
  if (session.diagnostics().hasErrors()) {
    status = kExitErrors;
    return std::nullopt;
  }
  auto problem = planner::Problem::load(options, session.sources(), session.diagnostics());
  if (!problem) status = kExitErrors;
  return problem;
}

std::optional<InstructionConstraints> instructionConstraints(const ArgParser& args, Session& session, std::ostream& err,
                                                             std::string_view command, int& exit) {
  exit = kExitErrors;
  auto sequence = compileInstructionArgument(session, args.value("--instruction"));
  if (!sequence) {
    session.finish();
    return std::nullopt;
  }
  InstructionConstraints out;
  std::string unsupported;
  out.program = backend::lowerManeuvers(*sequence, &unsupported);
  if (!unsupported.empty()) {  // never plan with part of the instruction
    session.finish();
    err << "humanav " << command << ": error: " << unsupported << "; translate --scenario places and lowers it\n";
    return std::nullopt;
  }
  std::optional<int> junctions = frontend::sequenceJunctions(*sequence);
  if (!args.has("--horizon")) {
    out.horizon = junctions.value_or(std::max<int>(3, static_cast<int>(sequence->steps.size()) + 1));
  } else if (int given = *horizonFlag(args); given > 0) {
    // Each step is a junction of its own: a shorter horizon leaves no plan, and says only UNSATISFIABLE.
    int needed = junctions.value_or(static_cast<int>(sequence->steps.size()));
    if (needed > given) {
      session.finish();
      exit = args.usageError(err, "the instruction needs " + std::string(junctions ? "" : "at least ") +
                                      std::to_string(needed) + " junction" + (needed == 1 ? "" : "s") +
                                      " but --horizon is " + std::to_string(given) + "; give --horizon " +
                                      std::to_string(needed) + " or more, or leave it out");
      return std::nullopt;
    }
  }
  out.sequence = std::move(*sequence);
  exit = kExitOk;
  return out;
}

namespace {

int runPlan(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("plan",
                 "humanav plan (--constraints FILE | --instruction TEXT) [--scenario FILE] [--horizon N] [options]",
                 "Plans maneuvers: the answer sets of the driving knowledge base, the scenario's sensor facts\n"
                 "and the constraints, one plan per answer set (junction kind, maneuver, exit, detour per step),\n"
                 "sorted. --explain says for each maneuver which KB rules and sensor facts support it and which\n"
                 "constraints rule out the other maneuvers (file:line of each).\n"
                 "Exit status: 0 plans found, 1 no plan or errors (also a limit hit or a solver crash), 2 usage\n"
                 "or I/O error, 3 interrupted (SIGINT/SIGTERM).");
  addPlannerFlags(args, "3", {"text", "json", "svg"});
  // A cap, not "all": a long horizon with unknown junctions has 2^H plans, and plan must not hang.
  args.option("-n", "N", "compute at most N answer sets (0 = all)", "1000").alias("--models");
  args.option("--instruction", "TEXT",
              "plan from this driving instruction (the built-in compiler; '-' reads standard input)");
  args.flag("--explain", "explain every maneuver of every plan");
  args.flag("--emit-program", "print the clingo program (KB + horizon + scenario + constraints) instead of solving");
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  int exit = kExitOk;
  auto exclusive = [&]() -> std::optional<int> {
    if (args.has("--instruction") && args.has("--constraints"))
      return args.usageError(context.err, "--constraints and --instruction exclude each other; give one of them");
    if (args.value("--format") == "svg" && (args.has("--explain") || args.has("--emit-program")))
      return args.usageError(context.err, std::string("--format svg draws plans; it cannot show ") +
                                              (args.has("--explain") ? "--explain" : "--emit-program") +
                                              "; use --format text or json with it");
    return std::nullopt;
  };
  auto work = startPlannerWork(args, context.err, exit, exclusive);
  if (!work) return exit;
  const std::uint64_t models = work->models;

  PlannerRun run(args, context, work->input);
  Session& session = run.session;
  int status = kExitOk;
  solver::Stats& stats = run.stats;
  solver::Stats* timing = run.timing;
  std::optional<InstructionConstraints> instruction;
  if (args.has("--instruction")) {
    instruction = instructionConstraints(args, session, context.err, "plan", status);
    if (!instruction) return status;
  }
  std::optional<int> horizon = instruction ? instruction->horizon : std::nullopt;
  auto problem = run.load(status, horizon, args.has("--explain"), instruction ? &instruction->program : nullptr);
  if (!problem) return status;
  bool json = args.value("--format") == "json";
  reportPhase("grounding and solving the plans of", constraintFiles(args));
  if (args.has("--emit-program")) {
    session.finish();
    context.out << problem->baseText();
    for (const auto& constraint : problem->constraints()) context.out << constraint.clingo;
    return kExitOk;
  }
  if (args.has("--explain")) {
    auto explanations = planner::explain(*problem, session.sources(), session.diagnostics(), models);
    reportIdle();
    OutputSection output;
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
  auto result = planner::plan(*problem, session.diagnostics(), models);
  reportIdle();
  OutputSection output;
  session.finish();
  if (!result) return kExitErrors;
  if (args.value("--format") == "svg") {
    planner::PictureOptions picture;
    picture.title = "humanav plan: " + std::to_string(result->plans.size()) + " plan" +
                    (result->plans.size() == 1 ? "" : "s") + (result->exhausted ? "" : " (stopped at the model limit)");
    picture.traffic = problem->traffic();
    picture.signs = planner::roadSigns(problem->scenarioFacts());
    context.out << planner::plansToSvg(result->plans, picture);
    if (timing) printStats(stats, context.err);
  } else if (json) {
    nlohmann::ordered_json j = planner::planResultToJson(*result);
    if (timing) j["stats"] = statsToJson(stats);
    context.out << planner::dumpJson(j) << "\n";
  } else {
    context.out << planner::planResultToText(*result);
    if (timing) printStats(stats, context.err);
  }
  return result->answer_sets == 0 ? kExitErrors : kExitOk;
}

const bool registered =
    registerCommand({"plan", "plan maneuvers from constraints and sensor facts", runPlan, /*supervised=*/true});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
