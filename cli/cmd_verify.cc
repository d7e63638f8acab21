// `humanav verify`: do the constraints mean the intended maneuver sequence under the knowledge base?
#ifdef HUMANAV_HAVE_PLANNER
#include <ostream>
#include <sstream>

#include "cli/InstructionInput.h"
#include "cli/OutputFile.h"
#include "cli/PlannerFlags.h"
#include "cli/ReportPage.h"
#include "cli/Supervisor.h"
#include "planner/HtmlReport.h"
#include "planner/Verify.h"

namespace humanav::cli {
namespace {

int runVerify(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("verify",
                 "humanav verify --constraints FILE (--expect left,straight,right | --instruction TEXT) [options]",
                 "Checks that the constraints mean the expected maneuver sequence under the knowledge base,\n"
                 "symbolically, on every route from the sequence's length upward and for every sensor report\n"
                 "the scenario leaves open: sound (no plan breaks the sequence) and complete (no realisation\n"
                 "of the sequence is excluded). Verdicts: correct, under-constrained, over-constrained, wrong,\n"
                 "inconsistent, not-proven (no witness on the routes checked, but no bound covers longer\n"
                 "ones); with the witness plan, its route length and sensor report, or the smallest set of\n"
                 "conflicting constraints. The verdict line says what was proven.\n"
                 "Steps of --expect: left, straight, right, u_turn, exit N, any; 'roundabout:' or\n"
                 "'intersection:' before a step and '@LANDMARK' after it add requirements.\n"
                 "--horizon N narrows the claim to routes of exactly N junctions.\n"
                 "Exit status: 0 correct, 1 any other verdict or errors (also a limit hit or a solver crash),\n"
                 "2 usage or I/O error, 3 interrupted (SIGINT/SIGTERM).");
  addPlannerFlags(args, "");
  args.option("--expect", "STEPS", "the intended maneuvers, comma-separated");
  args.option("--instruction", "TEXT", "the intended maneuvers as a driving instruction (the built-in compiler)");
  args.flag("--enumerate",
            "the former check instead: the one horizon (--horizon, else the sequence's length) and the scenario's "
            "reports only, both plan sets enumerated (the test oracle and the benchmark baseline: 2^N plans for N "
            "junctions of unknown kind)");
  args.option("--report", "FILE.html",
              "also write one self-contained HTML page: the verdict, the counterexample and the missing plan drawn "
              "beside the intended one, the diagnostics with their source lines");
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.has("--expect") == args.has("--instruction"))
    return args.usageError(context.err, "give the intended maneuvers with --expect or --instruction (one of them)");
  if (!args.has("--constraints")) return args.usageError(context.err, "--constraints is required");
  if (args.has("--report"))
    if (auto problem = clobberProblem(args, {"--report"}, {"--constraints", "--scenario", "--kb"}, false))
      return args.usageError(context.err, *problem);
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  if (!startPlannerWork(args, *input, context.err)) return kExitUsage;
  Session session(context, *input);
  // The report's diagnostics, beside the ones printed.
  std::ostringstream report_diagnostics;
  JsonDiagnosticConsumer report_consumer(report_diagnostics);
  if (args.has("--report")) session.diagnostics().addConsumer(&report_consumer);
  std::string error;
  std::optional<ir::ManeuverSequence> expected;
  if (args.has("--expect")) {
    expected = ir::parseManeuverList(args.value("--expect"), &error);
    if (!expected) return args.usageError(context.err, "--expect: " + error);
  } else {
    auto compiled = compileInstructionArgument(session, args.value("--instruction"));
    if (!compiled) {
      session.finish();
      return kExitErrors;
    }
    expected = placeInstruction(*compiled, args.values("--scenario"), &error);
    if (!expected) {
      session.finish();
      return args.usageError(context.err, "--instruction: " + error);
    }
  }
  int horizon = static_cast<int>(expected->steps.size());
  planner::VerifyOptions verify_options;
  if (args.has("--horizon")) {
    auto given = horizonFlag(args);
    if (!given)
      return args.usageError(context.err,
                             "--horizon needs a number of junctions, got '" + args.value("--horizon") + "'");
    if (*given < horizon)
      return args.usageError(context.err, "--horizon " + std::to_string(*given) + " is shorter than the " +
                                              std::to_string(horizon) + " expected steps");
    horizon = *given;
    verify_options.exact_horizon = horizon;
  }
  int status = kExitOk;
  solver::Stats stats;
  solver::Stats* timing = args.has("--stats") ? &stats : nullptr;
  auto problem = loadPlannerProblem(args, session, status, horizon, timing);
  if (!problem) {
    session.finish();
    // The page says why nothing was verified: the diagnostics of the inputs.
    if (args.has("--report") && status == kExitErrors) {
      planner::ReportInput report;
      report.title = "humanav verify";
      report.command = commandLine("verify", argv);
      report.stages.push_back({{"name", "load"},
                               {"passed", false},
                               {"summary", "the inputs could not be loaded (see the diagnostics)"},
                               {"detail", nullptr}});
      nlohmann::ordered_json diagnostics = nlohmann::ordered_json::parse(report_diagnostics.str(), nullptr, false);
      if (!diagnostics.is_discarded() && diagnostics.contains("diagnostics"))
        report.diagnostics = diagnostics["diagnostics"];
      report.source_line = sourceLines(session.sources());
      if (!writeReportPage("verify", args.value("--report"), planner::reportToHtml(report), context.err))
        return kExitUsage;
    }
    return status;
  }
  reportPhase("verifying", constraintFiles(args));
  auto result = args.has("--enumerate")
                    ? planner::verifyByEnumeration(*problem, *expected, session.sources(), session.diagnostics())
                    : planner::verify(*problem, *expected, session.sources(), session.diagnostics(), verify_options);
  reportIdle();
  OutputSection output;
  session.finish();
  if (args.has("--report")) {
    planner::ReportInput report;
    report.title = "humanav verify";
    report.command = commandLine("verify", argv);
    report.passed = result && result->verdict == planner::Verdict::Correct;
    nlohmann::ordered_json stage;
    stage["name"] = "meaning";
    stage["passed"] = report.passed;
    if (result) {
      stage["summary"] = result->summary;
      nlohmann::ordered_json detail = planner::verifyResultToJson(*result);
      // What the proof ranged over, as far as this command knows it.
      detail["horizon"] = problem->horizon();
      detail["traffic"] = problem->traffic() == planner::Traffic::Left ? "left" : "right";
      detail["knowledge base"] = args.value("--kb");
      detail["scenarios"] = args.values("--scenario");
      stage["detail"] = nlohmann::ordered_json::array({detail});
    } else {
      stage["summary"] = "the verification could not be completed (see the diagnostics)";
      stage["detail"] = nullptr;
    }
    report.stages.push_back(stage);
    nlohmann::ordered_json diagnostics = nlohmann::ordered_json::parse(report_diagnostics.str(), nullptr, false);
    if (!diagnostics.is_discarded() && diagnostics.contains("diagnostics"))
      report.diagnostics = diagnostics["diagnostics"];
    report.source_line = sourceLines(session.sources());
    report.expected = expected;
    report.picture.traffic = problem->traffic();
    report.picture.signs = planner::roadSigns(problem->scenarioFacts());
    if (!writeReportPage("verify", args.value("--report"), planner::reportToHtml(report), context.err))
      return kExitUsage;
  }
  if (!result) return kExitErrors;
  if (args.value("--format") == "json") {
    nlohmann::ordered_json j = planner::verifyResultToJson(*result);
    if (timing) j["stats"] = statsToJson(stats);
    context.out << planner::dumpJson(j) << "\n";
  } else {
    context.out << planner::verifyResultToText(*result);
    if (timing) printStats(stats, context.err);
  }
  return result->verdict == planner::Verdict::Correct ? kExitOk : kExitErrors;
}

const bool registered =
    registerCommand({"verify", "check that constraints mean an intended maneuver sequence", runVerify,
                     /*supervised=*/true});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
