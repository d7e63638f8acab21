// `humanav emit --to D FILE... [-o OUT]`: translate between ASP dialects through the IR.
#include <ostream>

#include "cli/OutputFile.h"
#include "cli/Session.h"

namespace humanav::cli {
namespace {

int runEmit(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("emit", "humanav emit [--from DIALECT] --to DIALECT [-o OUT] FILE...",
                 "Translates ASP programs (or the code in LLM replies) into another dialect, preserving their\n"
                 "meaning; a construct the target cannot express is an error that names it. Diagnostics go\n"
                 "to standard error. Exit status: 0 written, 1 errors, 2 usage or I/O error.");
  args.option("--to", "DIALECT", "target dialect (required)").choices({"clingo", "dlv", "dlv2", "core2"});
  args.option("-o", "OUT", "write the program to OUT ('-': standard output), replacing it atomically")
      .alias("--output");
  args.flag("--no-comments", "do not copy '%' comments into the output");
  addInputFlags(args);
  args.positionals("FILE", "input files; '-' reads standard input", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (!args.has("--to")) return args.usageError(context.err, "missing --to DIALECT");
  std::optional<InputOptions> input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;

  std::string out_path = args.has("-o") ? args.value("-o") : "-";
  Session session(context, *input);
  if (auto same = clobberProblem(args, {"-o"}, {}, true)) {
    // Refused before anything is read or written: emit -o F F would destroy F.
    session.diagnostics().report(DiagId::IoError, {}, *same);
    session.finish();
    return kExitUsage;
  }
  LoadedProgram loaded = session.load(args.positional());
  if (std::optional<int> exit_code = session.stopAfterLoad(loaded)) return *exit_code;
  backend::EmitOptions options;
  options.target = *parseDialect(args.value("--to"));
  options.keep_comments = !args.has("--no-comments");
  options.maxint = input->maxint;
  backend::EmitResult result = backend::emit(loaded.program, options, session.diagnostics());
  if (!result.ok || session.diagnostics().hasErrors()) {
    session.finish();
    return kExitErrors;
  }
  if (out_path != "-") {
    if (auto failed = writeFileAtomically(out_path, result.text)) {
      session.diagnostics().report(DiagId::IoError, {}, *failed);
      session.finish();
      return kExitUsage;
    }
  } else {
    context.out << result.text;
  }
  session.finish();
  // DLV has no #show directive: what the program showed needs DLV's own options, so say which.
  // (Only with text diagnostics: standard error stays one JSON document with --diagnostics-format json.)
  if (!result.dlv_options.empty() && input->diagnostics_format == DiagnosticFormat::Text) {
    context.err << "humanav emit: run DLV with";
    for (const auto& option : result.dlv_options) context.err << " " << option;
    context.err << (result.dlv_options_for_aux ? " to hide the auxiliary predicates that the translation added\n"
                                               : " to show what the program's #show directives show\n");
  }
  return kExitOk;
}

const bool registered = registerCommand({"emit", "translate ASP between dialects (clingo, dlv, dlv2, core2)", runEmit});

}  // namespace
}  // namespace humanav::cli
