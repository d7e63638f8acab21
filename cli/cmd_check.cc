// `humanav check FILE...`: parse and check ASP programs or LLM replies; print the diagnostics.
#include <ostream>

#include "cli/CheckRun.h"
#include "cli/Session.h"

namespace humanav::cli {
namespace {

int runCheck(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("check", "humanav check [options] FILE...",
                 "Parses ASP programs (DLV, DLV2/ASP-Core-2, clingo) or raw LLM replies, runs the checks and\n"
                 "reports every problem found at the line and column of the file as given. Diagnostics go\n"
                 "to standard output. Without --kb it is a general ASP linter; with --kb it also checks\n"
                 "predicate names, arities and sorts against the knowledge base.\n"
                 "Exit status: 0 no errors, 1 errors, 2 usage or I/O error.");
  args.option("--format", "FORMAT", "diagnostic format", "text").choices({"text", "json", "sarif"});
  addCheckFlags(args);
  addInputFlags(args);
  args.positionals("FILE", "input files; '-' reads standard input", 0);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  std::optional<CheckFlags> flags = readCheckFlags(args, context.err);
  if (!flags) return kExitUsage;
  if (flags->list_passes) {
    listPasses(context.out);
    return kExitOk;
  }
  if (args.positional().empty()) return args.usageError(context.err, "missing FILE argument");
  std::optional<InputOptions> input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;

  Session session(context, *input);
  if (args.value("--format") == "json")
    session.useJsonOutput(context.out);
  else if (args.value("--format") == "sarif")
    session.useSarifOutput(context.out);
  else
    session.useTextOutput(context.out);

  CheckRun run = runChecks(session, *flags, args.positional());
  if (run.usage_failed) return kExitUsage;
  session.finish();
  if (flags->passes.time_passes) printTimings(run.timings, context.err);
  if (run.io_failed) return kExitUsage;
  return session.diagnostics().hasErrors() ? kExitErrors : kExitOk;
}

const bool registered = registerCommand({"check", "report the problems in ASP programs or LLM replies", runCheck});

}  // namespace
}  // namespace humanav::cli
