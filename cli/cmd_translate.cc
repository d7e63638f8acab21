// `humanav translate TEXT`: a driving instruction in English to constraints (DLV or clingo), by the
// built-in compiler (frontend/nl/Instruction.h), checked through the solver: the constraints are
// verified against the instruction's own maneuver sequence before they are printed.
#ifdef HUMANAV_HAVE_PLANNER
#include <fmt/format.h>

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
  frontend::ReadingReport reading;
  auto sequence = compileInstructionArgument(session, text, args.has("--file"), &reading);
  if (!sequence) {
    bool io = session.diagnostics().hasErrors() && !session.diagnostics().pending().empty() &&
              session.diagnostics().pending().front().diag == DiagId::IoError;
    session.finish();
    return io ? kExitUsage : kExitErrors;
  }
  Dialect target = args.value("--to") == "clingo" ? Dialect::Clingo : Dialect::Dlv;
  std::string place_error;
  bool scenario_unusable = false;
  auto placed = placeInstruction(*sequence, args.values("--scenario"), &place_error, &scenario_unusable);
  // A second landmark or counted feature is lowered only as the scenario placed it.
  std::string unsupported;
  (void)backend::lowerManeuvers(*sequence, &unsupported);
  if (!unsupported.empty() && !placed && !scenario_unusable) {
    session.finish();
    context.err << "humanav translate: error: " << unsupported << "; "
                << (place_error.empty() ? "give --scenario" : place_error) << "\n";
    return kExitErrors;
  }
  const ir::ManeuverSequence& lowered = unsupported.empty() || !placed ? *sequence : *placed;
  backend::EmitResult emitted = backend::emitManeuvers(lowered, target, session.diagnostics());
  if (scenario_unusable) {  // read again, reported this time: a bad scenario is an error, not "unverified"
    for (const auto& path : args.values("--scenario"))
      (void)kb::loadScenarioFile(path, session.sources(), session.diagnostics(), kb::ScenarioOptions{});
    if (!session.diagnostics().hasErrors()) context.err << "humanav translate: error: " << place_error << "\n";
    session.finish();
    return kExitUsage;
  }
  std::optional<planner::VerifyResult> verdict;
  std::vector<std::string> scenario_facts;             // named when the scenario forbids the instruction
  std::optional<ir::ManeuverSequence> shown = placed;  // the instruction's junctions, before the free ones
  if (placed && !args.values("--scenario").empty()) {
    // Features and landmarks reported beyond the instruction's last junction are part of the
    // scenario too: the horizon reaches them, and the expected sequence leaves those junctions free.
    frontend::FeatureJunctions features;
    std::map<int, ir::JunctionKind> kinds;
    int last = 0;
    for (const auto& [name, junction] : scenarioLandmarks(args.values("--scenario"), nullptr, &features, &kinds))
      last = std::max(last, junction);
    for (const auto& [feature, junctions] : features)
      if (!junctions.empty()) last = std::max(last, junctions.back());
    if (!kinds.empty()) last = std::max(last, kinds.rbegin()->first);
    last = std::min(last, 12);
    while (static_cast<int>(placed->steps.size()) < last) {
      ir::ManeuverStep free;
      free.action = ir::Action::Any;
      placed->steps.push_back(free);
    }
  }
  if (placed) {
    planner::ProblemOptions options;
    options.horizon = std::max<int>(1, static_cast<int>(placed->steps.size()));
    options.traffic = args.value("--traffic") == "left" ? planner::Traffic::Left : planner::Traffic::Right;
    options.constraint_programs.push_back(backend::lowerManeuvers(lowered));
    kb::ScenarioOptions scenario_options;
    scenario_options.horizon = options.horizon;
    for (const auto& path : args.values("--scenario")) {
      auto scenario = kb::loadScenarioFile(path, session.sources(), session.diagnostics(), scenario_options);
      if (!scenario) {
        session.finish();
        return kExitUsage;
      }
      for (const auto& fact : scenario->facts) {
        options.scenario.push_back({fact.text(), fact.statement.range});
        scenario_facts.push_back(fact.text());
      }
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

  std::string maneuvers = ir::formatManeuverSequence(shown ? *shown : *sequence);
  const SourceManager& sources = session.sources();
  auto column = [&](SourceRange r) { return r.valid() ? sources.presumedBegin(r).column : 0u; };
  std::string out;
  if (args.value("--format") == "json") {
    nlohmann::ordered_json j =
        translateResult(std::string(session.sources().text(sequence->range.file)), shown ? *shown : *sequence, target,
                        emitted.text, "builtin",
                        verdict ? nlohmann::ordered_json(std::string(planner::verdictName(verdict->verdict)))
                                : nlohmann::ordered_json(nullptr));
    if (!verdict) j["unverified"] = place_error.empty() ? "the verification failed" : place_error;
    // What the reader set aside and what it expects the car to see: checkable in one look.
    j["unused"] = nlohmann::ordered_json::array();
    for (const auto& span : reading.unused)
      j["unused"].push_back({{"text", span.text}, {"column", column(span.range)}, {"why", span.why}});
    j["sightings"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < sequence->sightings.size(); ++i) {
      const ir::Sighting& seen = sequence->sightings[i];
      // Placed, a sighting's step is its junction (what drive --sighting NAME@N checks).
      std::size_t junction = placed ? placed->sightings[i].after_step : 0;
      j["sightings"].push_back({{"landmark", seen.landmark},
                                {"after_step", seen.after_step},
                                {"where", seen.between ? "on the road after it" : "at its junction"},
                                {"junction", junction > 0 ? nlohmann::ordered_json(junction) : nullptr},
                                {"column", column(seen.range)}});
    }
    j["stop"] = sequence->stop.said
                    ? nlohmann::ordered_json({{"landmark", sequence->stop.landmark.empty()
                                                               ? nlohmann::ordered_json(nullptr)
                                                               : nlohmann::ordered_json(sequence->stop.landmark)}})
                    : nlohmann::ordered_json(nullptr);
    j["rounds"] = nlohmann::ordered_json::array();
    out = planner::dumpJson(j) + "\n";
  } else {
    out = "% humanav translate (built-in): " + maneuvers + "\n";
    out += verdict ? "% verified: " + std::string(planner::verdictName(verdict->verdict)) + "\n"
                   : "% not verified: " + place_error + "\n";
    for (const auto& span : reading.unused)
      out += fmt::format("% unused (column {}): '{}': {}\n", column(span.range), span.text, span.why);
    for (std::size_t i = 0; i < sequence->sightings.size(); ++i) {
      const ir::Sighting& seen = sequence->sightings[i];
      out += fmt::format("% sighting: the {} {} step {}", seen.landmark,
                         seen.between ? "on the road after" : "at the junction of", seen.after_step);
      // Placed, a sighting's step is its junction: the check drive makes of it (docs/cli.md).
      if (placed && !seen.between && placed->sightings[i].after_step > 0)
        out += fmt::format(" (drive --sighting {}@{})", seen.landmark, placed->sightings[i].after_step);
      out += "\n";
    }
    if (sequence->stop.said)
      out += sequence->stop.landmark.empty() ? std::string("% stop: after the last maneuver\n")
                                             : "% stop: at the " + sequence->stop.landmark + "\n";
    if (&lowered != &*sequence)
      out += "% lowered as the scenario places it: " + ir::formatManeuverSequence(lowered) + "\n";
    out += emitted.text;
    if (!out.empty() && out.back() != '\n') out += '\n';
  }
  if (int written = writeTranslateOutput(args, context, out); written != kExitOk) return written;
  if (verdict && verdict->verdict != planner::Verdict::Correct) {
    // No plan realises the instruction: the scenario (a sign, a closed road) forbids it.
    if (!verdict->expected_possible || verdict->verdict == planner::Verdict::Inconsistent) {
      context.err << "humanav translate: the scenario forbids " << maneuvers
                  << ": no plan under the knowledge base and the scenario realises it";
      std::string facts;
      for (const auto& fact : scenario_facts) facts += (facts.empty() ? "" : ", ") + fact;
      if (!facts.empty()) context.err << "; the scenario reports " << facts;
      context.err << "\n";
      return kExitErrors;
    }
    if (verdict->verdict == planner::Verdict::NotProven) {
      context.err << "humanav translate: the constraints for " << maneuvers << " are " << planner::verdictLine(*verdict)
                  << ": " << verdict->scope.not_proven << "\n";
      return kExitErrors;
    }
    context.err << "humanav translate: the constraints are " << planner::verdictLine(*verdict) << " for " << maneuvers
                << " (an internal error of the built-in compiler)\n";
    return kExitErrors;
  }
  // 0 means translated and verified correct; an unverified translation says why, and exits 1.
  if (!verdict) {
    context.err << "humanav translate: not verified: "
                << (place_error.empty() ? std::string("the verification failed") : place_error) << "\n";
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
