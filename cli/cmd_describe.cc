// `humanav describe --constraints FILE`: constraints (an LLM's, a person's) read back into words,
// by solving them under the knowledge base and lifting the plans into the Maneuver IR
// (planner/Describe.h). The reading is proven with verify; when there is no single one, the
// readings that the constraints allow are listed with the junction kinds each needs.
#ifdef HUMANAV_HAVE_PLANNER
#include <ostream>

#include "cli/PlannerFlags.h"
#include "planner/Describe.h"
#include "planner/PlanPicture.h"

namespace humanav::cli {
namespace {

int runDescribe(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("describe",
                 "humanav describe --constraints FILE [--horizon N] [--scenario F] [--format text|json|svg]",
                 "Reads constraints back into words: solves them under the knowledge base (and the scenario)\n"
                 "over the horizon, lifts the plans into a maneuver sequence (what every plan does at each\n"
                 "junction, the junction kinds the constraints require) and proves that reading with verify.\n"
                 "When the plans do not follow one sequence, lists the readings they allow, each with its\n"
                 "number of plans and the junction kinds it needs. Readings name directions: an exit comes\n"
                 "back as the direction it leads to ('roundabout:straight' for exit 2 in right-hand traffic).\n"
                 "Exit status: 0 one proven reading, 1 ambiguous, inconsistent or errors, 2 usage or I/O error.");
  addPlannerFlags(args, "3", {"text", "json", "svg"});
  args.option("-n", "N", "enumerate at most N answer sets", "20000").alias("--models");
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (!args.has("--constraints")) return args.usageError(context.err, "--constraints is required");
  if (!horizonFlag(args) || *horizonFlag(args) < 1 || *horizonFlag(args) > 12)
    return args.usageError(context.err,
                           "--horizon needs a number of junctions from 1 to 12, got '" + args.value("--horizon") + "'");
  auto models = parseCount(args.value("-n"));
  if (!models || *models == 0)
    return args.usageError(context.err, "-n needs a positive number of answer sets, got '" + args.value("-n") + "'");
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  if (!startPlannerWork(args, *input, context.err)) return kExitUsage;

  Session session(context, *input);
  int status = kExitOk;
  auto problem = loadPlannerProblem(args, session, status);
  if (!problem) {
    session.finish();
    return status;
  }
  planner::DescribeOptions options;
  options.model_limit = *models;
  auto result = planner::describe(*problem, session.sources(), session.diagnostics(), options);
  session.finish();
  if (!result) return kExitErrors;
  if (args.value("--format") == "svg") {
    planner::PictureOptions picture;
    picture.traffic = problem->traffic();
    picture.signs = planner::roadSigns(problem->scenarioFacts());
    context.out << planner::readingsToSvg(*result, problem->horizon(), picture);
  } else if (args.value("--format") == "json")
    context.out << planner::dumpJson(planner::describeResultToJson(*result)) << "\n";
  else
    context.out << planner::describeResultToText(*result);
  return result->proven ? kExitOk : kExitErrors;
}

const bool registered =
    registerCommand({"describe", "read constraints back into words (the maneuvers they mean)", runDescribe,
                     /*supervised=*/true});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
