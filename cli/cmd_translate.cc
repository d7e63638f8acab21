// `humanav translate TEXT`: a driving instruction in English to constraints (DLV or clingo), by the
// built-in compiler (frontend/nl/Instruction.h), checked through the solver: the constraints are
// verified against the instruction's own maneuver sequence before they are printed.
#ifdef HUMANAV_HAVE_PLANNER
#include <fstream>
#include <iostream>
#include <ostream>

#include "backend/ManeuverLowering.h"
#include "cli/InstructionInput.h"
#include "cli/OutputFile.h"
#include "cli/PlannerFlags.h"
#include "cli/Supervisor.h"
#include "cli/TranslateLlm.h"
#include "frontend/nl/Instruction.h"
#include "kb/Scenario.h"
#include "planner/Verify.h"

namespace humanav::cli {
namespace {

int runTranslate(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args(
      "translate",
      "humanav translate TEXT [--to dlv|clingo] [--format text|json] [-o OUT]\n"
      "       humanav translate TEXT --llm URL --model NAME [--rounds N] [--transcript FILE] [--replay FILE]\n"
      "                         [--expect SEQ] [--to dlv|clingo] [--format text|json] [-o OUT]",
      "Translates a driving instruction in English into constraints over the knowledge base, with\n"
      "the built-in compiler (docs/instructions.md: what it reads and what each phrase means).\n"
      "TEXT '-' reads standard input; --file reads a file (lines starting with '%' are comments).\n"
      "The constraints are verified through the solver against the instruction's own maneuver\n"
      "sequence (the verdict); an instruction placed at a landmark is verified when --scenario\n"
      "says where the landmark is. Words it does not understand are underlined with what it\n"
      "expected; impossible or ambiguous instructions are refused with the reason.\n"
      "With --llm URL --model NAME a model at an OpenAI-compatible API writes the constraints\n"
      "instead (key: the environment variable HUMANAV_LLM_API_KEY, never printed or recorded);\n"
      "each reply is checked, repaired and verified against the built-in compiler's reading (or\n"
      "--expect), and the diagnostics and a counterexample go back to the model for up to\n"
      "--rounds rounds. --transcript FILE records every request and reply; --replay FILE answers\n"
      "from such a file with no network. docs/cli.md describes it.\n"
      "Exit status: 0 translated (and correct), 1 not understood, refused or not verified correct,\n"
      "2 usage or I/O error.");
  args.option("--to", "DIALECT", "the dialect of the constraints", "dlv").choices({"dlv", "clingo"});
  args.option("--format", "FORMAT", "output format", "text").choices({"text", "json"});
  args.option("-o", "OUT", "write the output to OUT instead of standard output").alias("--output");
  args.option("--file", "FILE", "read the instruction from FILE");
  args.repeated("--scenario", "FILE", "sensor facts (where a landmark is) for the verification");
  args.option("--traffic", "SIDE", "traffic side for the verification", "right").choices({"right", "left"});
  addLlmFlags(args);
  addInputFlags(args);
  addLimitFlags(args, "stop the verification after SECONDS (with --llm: of each round's reply)");
  args.positionals("TEXT", "the instruction ('-' reads standard input)");
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.positional().size() > 1)
    return args.usageError(context.err, "give the instruction as one argument (quote it)");
  if (args.positional().empty() == !args.has("--file"))
    return args.usageError(context.err, "give the instruction as TEXT or with --file FILE (one of them)");
  if (std::string misuse = llmFlagsMisused(args); !misuse.empty()) return args.usageError(context.err, misuse);
  // Before anything is read, asked or written: -o and --transcript replace no input and not each other.
  if (auto clobbers = clobberProblem(args, {"-o", "--transcript"}, {"--file", "--scenario", "--replay"}, false)) {
    context.err << "humanav translate: error: " << *clobbers << " [io-error]\n";
    return kExitUsage;
  }
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  auto limits = readLimitFlags(args, context.err);
  if (!limits) return kExitUsage;
  startSupervisedWork(*limits, input->diagnostics_format == DiagnosticFormat::Json);
  if (wantsLlm(args)) return runTranslateLlm(args, context);

  Session session(context, *input);
  std::string text = args.has("--file") ? args.value("--file") : args.positional().front();
  auto sequence = compileInstructionArgument(session, text, args.has("--file"));
  if (!sequence) {
    bool io = session.diagnostics().hasErrors() && !session.diagnostics().pending().empty() &&
              session.diagnostics().pending().front().diag == DiagId::IoError;
    session.finish();
    return io ? kExitUsage : kExitErrors;
  }
  Dialect target = args.value("--to") == "clingo" ? Dialect::Clingo : Dialect::Dlv;
  backend::EmitResult emitted = backend::emitManeuvers(*sequence, target, session.diagnostics());

  // The verification: the lowered IR under the knowledge base against the sequence itself.
  std::string place_error;
  bool scenario_unusable = false;
  auto placed = placeInstruction(*sequence, args.values("--scenario"), &place_error, &scenario_unusable);
  if (scenario_unusable) {  // read again, reported this time: a bad scenario is an error, not "unverified"
    for (const auto& path : args.values("--scenario"))
      (void)kb::loadScenarioFile(path, session.sources(), session.diagnostics(), kb::ScenarioOptions{});
    if (!session.diagnostics().hasErrors()) context.err << "humanav translate: error: " << place_error << "\n";
    session.finish();
    return kExitUsage;
  }
  std::optional<planner::VerifyResult> verdict;
  if (placed) {
    planner::ProblemOptions options;
    options.horizon = std::max<int>(1, static_cast<int>(placed->steps.size()));
    options.traffic = args.value("--traffic") == "left" ? planner::Traffic::Left : planner::Traffic::Right;
    options.constraint_programs.push_back(backend::lowerManeuvers(*sequence));
    kb::ScenarioOptions scenario_options;
    scenario_options.horizon = options.horizon;
    for (const auto& path : args.values("--scenario")) {
      auto scenario = kb::loadScenarioFile(path, session.sources(), session.diagnostics(), scenario_options);
      if (!scenario) {
        session.finish();
        return kExitUsage;
      }
      for (const auto& fact : scenario->facts) options.scenario.push_back({fact.text(), fact.statement.range});
    }
    if (!session.diagnostics().hasErrors()) {
      reportPhase("verifying the constraints translated from",
                  args.has("--file") ? args.value("--file") : "the instruction");
      auto problem = planner::Problem::load(options, session.sources(), session.diagnostics());
      if (problem) verdict = planner::verify(*problem, *placed, session.sources(), session.diagnostics());
    }
  }
  bool errors = session.diagnostics().hasErrors() || !emitted.ok;
  session.finish();
  if (errors) return kExitErrors;

  std::string maneuvers = ir::formatManeuverSequence(placed ? *placed : *sequence);
  std::string out;
  if (args.value("--format") == "json") {
    nlohmann::ordered_json j =
        translateResult(std::string(session.sources().text(sequence->range.file)), placed ? *placed : *sequence, target,
                        emitted.text, "builtin",
                        verdict ? nlohmann::ordered_json(std::string(planner::verdictName(verdict->verdict)))
                                : nlohmann::ordered_json(nullptr));
    if (!verdict) j["unverified"] = place_error.empty() ? "the verification failed" : place_error;
    j["rounds"] = nlohmann::ordered_json::array();
    out = planner::dumpJson(j) + "\n";
  } else {
    out = "% humanav translate (built-in): " + maneuvers + "\n";
    out += verdict ? "% verified: " + std::string(planner::verdictName(verdict->verdict)) + "\n"
                   : "% not verified: " + place_error + "\n";
    out += emitted.text;
    if (!out.empty() && out.back() != '\n') out += '\n';
  }
  if (int written = writeTranslateOutput(args, context, out); written != kExitOk) return written;
  if (verdict && verdict->verdict != planner::Verdict::Correct) {
    context.err << "humanav translate: the constraints are " << planner::verdictName(verdict->verdict) << " for "
                << maneuvers << " (an internal error of the built-in compiler)\n";
    return kExitErrors;
  }
  return kExitOk;
}

const bool registered =
    registerCommand({"translate", "translate a driving instruction in English into verified constraints", runTranslate,
                     /*supervised=*/true});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
