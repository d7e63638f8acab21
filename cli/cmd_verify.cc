// `humanav verify`: do the constraints mean the intended maneuver sequence under the knowledge base?
#ifdef HUMANAV_HAVE_PLANNER
#include <ostream>

#include "cli/InstructionInput.h"
#include "cli/PlannerFlags.h"
#include "cli/Supervisor.h"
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
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.has("--expect") == args.has("--instruction"))
    return args.usageError(context.err, "give the intended maneuvers with --expect or --instruction (one of them)");
  if (!args.has("--constraints")) return args.usageError(context.err, "--constraints is required");
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  if (!startPlannerWork(args, *input, context.err)) return kExitUsage;
  Session session(context, *input);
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
    return status;
  }
  reportPhase("verifying", constraintFiles(args));
  auto result = planner::verify(*problem, *expected, session.sources(), session.diagnostics(), verify_options);
  reportIdle();
  OutputSection output;
  session.finish();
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
