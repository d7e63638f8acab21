// `humanav solve FILE...`: parse, emit for clingo and solve with the embedded clingo; print the
// answer sets the way clingo does.
#include <ostream>

#include "cli/Session.h"
#include "cli/SolveOutput.h"
#include "cli/Supervisor.h"
#include "solver/Solver.h"

namespace humanav::cli {
namespace {

bool isOptimisation(const ir::Program& program) {
  for (const auto& statement : program.statements)
    if (statement.kind == ir::StatementKind::WeakConstraint || statement.kind == ir::StatementKind::Optimize)
      return true;
  return false;
}

int runSolve(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("solve", "humanav solve [-n N] [--from DIALECT] [--format text|json] [options] FILE...",
                 "Solves ASP programs (or the code in LLM replies) with the embedded clingo 5.4.1 and prints\n"
                 "the answer sets like clingo does (--format json: clingo's --outf=2 layout). Optimisation\n"
                 "problems print their optimal answer sets; DLV queries 'p(X)?' give brave consequences\n"
                 "(cautious with --cautious). Diagnostics go to standard error.\n"
                 "Grounding and solving run in a supervised child process: --time-limit and --memory-limit\n"
                 "hold during grounding too, and a crash inside libclingo becomes a diagnostic.\n"
                 "Exit status: 0 solved (whatever the result), 1 errors (also a limit hit or a solver crash),\n"
                 "2 usage or I/O error, 3 interrupted (SIGINT/SIGTERM; the models found so far are printed).");
  args.option("-n", "N", "compute at most N answer sets (0 = all)", "1").alias("--models");
  args.option("--format", "FORMAT", "output format", "text").choices({"text", "json"});
  addLimitFlags(args, "stop after SECONDS of grounding and solving (a search stopped in time gives UNKNOWN)");
  args.flag("--brave", "print the brave consequences (atoms in some answer set)");
  args.flag("--cautious", "print the cautious consequences (atoms in every answer set)");
  addInputFlags(args);
  args.positionals("FILE", "input files; '-' reads standard input", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  std::optional<std::uint64_t> models = parseCount(args.value("-n"));
  if (!models) return args.usageError(context.err, "-n needs a number of models, got '" + args.value("-n") + "'");
  std::optional<ResourceLimits> limits = readLimitFlags(args, context.err);
  if (!limits) return kExitUsage;
  if (args.has("--brave") && args.has("--cautious"))
    return args.usageError(context.err, "--brave and --cautious exclude each other");
  std::optional<InputOptions> input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;

  startSupervisedWork(*limits, input->diagnostics_format == DiagnosticFormat::Json);
  setInterruptMode(InterruptMode::Search);
  Session session(context, *input);
  LoadedProgram loaded = session.load(args.positional());
  if (std::optional<int> exit_code = session.stopAfterLoad(loaded)) return *exit_code;
  backend::EmitResult emitted = session.emitForClingo(loaded.program);
  if (!emitted.ok || session.diagnostics().hasErrors()) {
    session.finish();
    return kExitErrors;
  }

  SolveReport report;
  report.inputs = args.positional();
  report.optimising = isOptimisation(loaded.program);
  report.reasoning = args.has("--brave")      ? solver::Reasoning::Brave
                     : args.has("--cautious") ? solver::Reasoning::Cautious
                     : emitted.has_query      ? solver::Reasoning::Brave
                     : report.optimising      ? solver::Reasoning::Optimal
                                              : solver::Reasoning::Enumerate;
  solver::SolveOptions options;
  options.model_limit = static_cast<std::size_t>(*models);
  std::string inputs;
  for (const auto& path : args.positional()) inputs += (inputs.empty() ? "" : ", ") + path;
  reportPhase("grounding and solving", inputs);
  // The search gets what grounding left of the limit, so that it ends with UNKNOWN and its models
  // before the supervisor has to stop the process.
  options.time_limit_seconds = remainingSeconds();
  options.reasoning = report.reasoning;
  options.allow_scripts = input->parse.allow_scripts;
  report.result = solver::solveText(emitted.text, &emitted.map, session.diagnostics(), options);
  reportIdle();  // printing what was found is not limited
  // Nor cut: after SIGTERM the supervisor waits for the whole document (complete or absent).
  OutputSection output;
  session.finish();
  if (report.result.status == solver::SolveStatus::Error || session.diagnostics().hasErrors()) return kExitErrors;
  if (args.value("--format") == "json")
    writeClingoJson(report, context.out);
  else
    writeClingoText(report, context.out);
  return report.result.interrupted ? kExitInterrupted : kExitOk;
}

const bool registered =
    registerCommand({"solve", "solve ASP programs with the embedded clingo", runSolve, /*supervised=*/true});

}  // namespace
}  // namespace humanav::cli
