// `humanav check FILE...`: parse and check ASP programs or LLM replies; print the diagnostics.
#include <ostream>
#include <sstream>

#include "cli/Session.h"
#ifdef HUMANAV_HAVE_PASSES
#include "passes/PassManager.h"
#endif

namespace humanav::cli {
namespace {

std::vector<std::string> splitCommas(const std::vector<std::string>& values) {
  std::vector<std::string> result;
  for (const auto& value : values) {
    std::stringstream in(value);
    for (std::string item; std::getline(in, item, ',');)
      if (!item.empty()) result.push_back(item);
  }
  return result;
}

int runCheck(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("check", "humanav check [options] FILE...",
                 "Parses ASP programs (DLV, DLV2/ASP-Core-2, clingo) or raw LLM replies, runs the checks and\n"
                 "reports every problem found at the line and column of the file as given. Diagnostics go\n"
                 "to standard output. Exit status: 0 no errors, 1 errors, 2 usage or I/O error.");
  args.option("--format", "FORMAT", "diagnostic format", "text").choices({"text", "json", "sarif"});
  args.repeated("--passes", "A,B", "run only these checks (names as in --list-passes)");
  args.repeated("--disable-pass", "NAME", "do not run the check NAME");
  args.flag("--list-passes", "print the available checks and exit");
  addInputFlags(args);
  args.positionals("FILE", "input files; '-' reads standard input", 0);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);

#ifdef HUMANAV_HAVE_PASSES
  if (args.has("--list-passes")) {
    for (const auto& info : passes::registeredPasses()) {
      std::unique_ptr<passes::Pass> pass = info.create();
      context.out << pass->name() << "  " << pass->description() << "\n";
    }
    return kExitOk;
  }
  passes::PassManagerOptions pass_options;
  pass_options.only = splitCommas(args.values("--passes"));
  pass_options.disabled = splitCommas(args.values("--disable-pass"));
  std::vector<std::string> unknown;
  std::optional<passes::PassManager> manager = passes::PassManager::create(pass_options, &unknown);
  if (!manager) {
    std::string names;
    for (const auto& name : unknown) names += (names.empty() ? "" : ", ") + name;
    return args.usageError(context.err, "unknown check(s): " + names + " (see --list-passes)");
  }
#else
  if (args.has("--list-passes")) return kExitOk;  // built without the passes layer: no checks
  (void)splitCommas;
#endif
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

  bool io_failed = false;
  ir::Program program;
  for (const auto& path : args.positional()) {
    std::optional<FileId> file = session.read(path);
    if (!file) {
      io_failed = true;
      continue;
    }
#ifdef HUMANAV_HAVE_PASSES
    if (manager->streamable()) {
      // Statement-local checks only: never keep the statements (a million facts stay cheap).
      session.parseStreaming(*file, std::nullopt, [&](ir::Statement&& statement) {
        passes::PassContext pass_context{session.sources(), session.diagnostics(), input->parse.dialect};
        manager->runOnStatement(statement, pass_context);
      });
      continue;
    }
#endif
    session.parse(*file, std::nullopt, program);
  }
#ifdef HUMANAV_HAVE_PASSES
  if (!manager->streamable()) {
    passes::PassContext pass_context{session.sources(), session.diagnostics(), program.dialect};
    manager->runOnProgram(program, pass_context);
  }
#endif
  for (const auto& check : programChecks()) check.check(program, session);
  session.finish();
  if (io_failed) return kExitUsage;
  return session.diagnostics().hasErrors() ? kExitErrors : kExitOk;
}

const bool registered = registerCommand({"check", "report the problems in ASP programs or LLM replies", runCheck});

}  // namespace
}  // namespace humanav::cli
