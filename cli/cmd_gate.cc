// `humanav gate`: the check a CI job or a vehicle's deployment step runs before constraints go to
// the car. Stages: parse (in the target dialect), lint (every check, with the knowledge base),
// consistent (a plan exists with the KB in every scenario), meaning (with --expect: the verdict of
// `verify` is "correct" in every scenario). Exit 0 when every stage passed, 1 when one failed, 2 usage.
#ifdef HUMANAV_HAVE_PLANNER
#include <filesystem>
#include <ostream>
#include <sstream>

#include "cli/InstructionInput.h"
#include "cli/KbFlags.h"
#include "cli/OutputFile.h"
#include "cli/ReportPage.h"
#include "ir/Sarif.h"
#include "planner/HtmlReport.h"
#include "planner/Planner.h"
#include "planner/Verify.h"
#include "solver/Solver.h"

namespace humanav::cli {
namespace {

// The static checks (no solver) on the constraints, with the built-in handbook's names when the
// knowledge base is the built-in one. Returns the errors they report into `diagnostics`.
std::size_t staticChecks(ir::Program& program, Session& session, DiagnosticEngine& diagnostics, const std::string& kb,
                         std::optional<Dialect> target, int horizon) {
  std::optional<passes::Knowledge> builtin;
  if (kb == "builtin") builtin = passes::Knowledge::builtin();
  passes::CheckEnvironment environment{session.sources(), diagnostics, &session.options().diagnostics,
                                       session.options().parse.dialect, session.options().parse.allow_scripts};
  return passes::runAllChecks(program, environment, builtin ? &*builtin : nullptr, nullptr, target, horizon);
}

void runStaticChecks(ir::Program& program, Session& session, const std::string& kb, std::optional<Dialect> target,
                     int horizon) {
  staticChecks(program, session, session.diagnostics(), kb, target, horizon);
}

// Whether a constraint has an unsafe variable: clingo then refuses to ground it, and said so in
// every stage that grounds (three times, twice without a location, beside [unsafe-variable]).
bool hasUnsafeVariable(ir::Program& program, Session& session, const std::string& kb, std::optional<Dialect> target,
                       int horizon) {
  DiagnosticEngine probe(session.sources());
  CollectingDiagnosticConsumer collected;
  probe.addConsumer(&collected);
  staticChecks(program, session, probe, kb, target, horizon);
  probe.flush();
  return std::any_of(collected.diagnostics.begin(), collected.diagnostics.end(), [](const Diagnostic& d) {
    return d.diag == DiagId::UnsafeVariable && d.severity == Severity::Error;
  });
}

using Json = nlohmann::ordered_json;

struct Stage {
  std::string name;
  bool passed = false;
  bool skipped = false;
  std::string summary;             // one line for the text report
  std::vector<std::string> lines;  // further lines (conflicts, counterexamples)
  Json detail;
};

Json scenarioName(const std::string& name) { return name.empty() ? Json(nullptr) : Json(name); }
std::string inScenario(const std::string& name) { return name.empty() ? "" : " (scenario " + name + ")"; }

// The statements of the smallest set that leaves no plan (constraints first, else scenario facts).
std::vector<planner::ConflictEntry> conflictOf(const planner::Problem& problem, Session& session) {
  // The statements are solved here without their source map: their warnings were reported, with
  // locations, by the solve that found no plan; errors and time-outs are passed on.
  DiagnosticEngine quiet(session.sources());
  CollectingDiagnosticConsumer collected;
  quiet.addConsumer(&collected);
  std::vector<planner::ConflictEntry> conflict = planner::findConflict(problem, session.sources(), quiet);
  quiet.flush();
  for (const Diagnostic& d : collected.diagnostics)
    if (d.severity >= Severity::Error || d.diag == DiagId::SolverTimeout)
      session.diagnostics().report(d.diag, d.range, d.message).notes = d.notes;
  return conflict;
}

Stage consistentStage(KbSetup& setup, Session& session) {
  Stage stage{"consistent", true, false, "", {}, Json::array()};
  std::size_t failed = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < setup.problems.size(); ++i) {
    if (setup.longer_route[i]) continue;  // only for the subsumed and no-effect checks
    ++n;
    const planner::Problem& problem = setup.problems[i];
    const std::string& name = setup.scenario_names[i];
    planner::GroundProblem ground(problem, session.diagnostics());
    Json entry;
    entry["scenario"] = scenarioName(name);
    if (!ground.ground()) {
      entry["consistent"] = false;
      entry["error"] = "the program could not be grounded";
      stage.lines.push_back("the program could not be grounded" + inScenario(name));
      stage.passed = false;
      ++failed;
      stage.detail.push_back(entry);
      continue;
    }
    auto plans = planner::collectPlans(ground, {}, 1);
    bool consistent = plans.status == solver::SolveStatus::Satisfiable;
    entry["consistent"] = consistent;
    if (!consistent) {
      stage.passed = false;
      ++failed;
      auto conflict = conflictOf(problem, session);
      entry["conflict"] = planner::conflictToJson(conflict);
      stage.lines.push_back("no plan with the knowledge base" + inScenario(name) + "; smallest conflicting set:");
      for (const auto& c : conflict) stage.lines.push_back("  " + planner::conflictEntryToText(c));
    }
    stage.detail.push_back(entry);
  }
  stage.summary =
      stage.passed
          ? (n == 1 ? "a plan exists with the knowledge base"
                    : "a plan exists with the knowledge base in each of the " + std::to_string(n) + " scenarios")
          : (n == 1 ? "no plan exists with the knowledge base"
                    : "no plan in " + std::to_string(failed) + " of the " + std::to_string(n) + " scenarios");
  return stage;
}

Stage meaningStage(KbSetup& setup, Session& session, const ir::ManeuverSequence& expected, const std::string& text,
                   const planner::VerifyOptions& options) {
  Stage stage{"meaning", true, false, "", {}, Json::array()};
  std::vector<std::string> verdicts;
  std::string scope;
  for (std::size_t i = 0; i < setup.problems.size(); ++i) {
    if (setup.longer_route[i]) continue;
    const std::string& name = setup.scenario_names[i];
    auto result = planner::verify(setup.problems[i], expected, session.sources(), session.diagnostics(), options);
    Json entry;
    entry["scenario"] = scenarioName(name);
    if (!result) {
      entry["verdict"] = nullptr;
      stage.passed = false;
      stage.lines.push_back("the verification could not be completed" + inScenario(name));
      stage.detail.push_back(entry);
      continue;
    }
    Json verdict = planner::verifyResultToJson(*result);
    for (auto& [key, value] : verdict.items()) entry[key] = value;
    stage.detail.push_back(entry);
    verdicts.emplace_back(planner::verdictName(result->verdict));
    if (scope.empty()) scope = planner::scopeText(result->scope);
    if (result->verdict != planner::Verdict::Correct) {
      stage.passed = false;
      std::string report = planner::verifyResultToText(*result);
      std::istringstream lines(report);
      bool first = true;
      for (std::string line; std::getline(lines, line);) {
        stage.lines.push_back((first ? "" : "  ") + line + (first ? inScenario(name) : ""));
        first = false;
      }
    }
  }
  stage.summary = stage.passed ? "the constraints mean " + text + " for " + scope + " (verdict: correct)"
                               : "the constraints are not proven to mean " + text;
  return stage;
}

void printText(std::ostream& out, bool passed, const std::vector<Stage>& stages) {
  std::size_t failed = 0, not_run = 0;
  for (const auto& s : stages) {
    failed += (!s.passed && !s.skipped) ? 1 : 0;
    not_run += s.skipped ? 1 : 0;
  }
  out << "gate: " << (passed ? "passed" : "FAILED");
  if (!passed) {
    out << " (" << failed << " of " << stages.size() << " stages failed";
    if (not_run) out << ", " << not_run << " not run";
    out << ")";
  }
  out << "\n";
  for (const auto& s : stages) {
    std::string name = s.name + std::string(s.name.size() < 11 ? 11 - s.name.size() : 1, ' ');
    out << "  " << name << (s.skipped ? "skipped" : s.passed ? "passed " : "FAILED ") << "  " << s.summary << "\n";
    for (const auto& line : s.lines) out << "               " << line << "\n";
  }
}

Json stagesJson(const std::vector<Stage>& stages) {
  Json all = Json::array();
  for (const auto& s : stages) {
    Json j;
    j["name"] = s.name;
    j["passed"] = s.passed;
    if (s.skipped) j["skipped"] = true;
    j["summary"] = s.summary;
    j["detail"] = s.detail;
    all.push_back(std::move(j));
  }
  return all;
}

// The SARIF log of `gate --format sarif`, whatever ended the run: the diagnostics (`log`, from the
// session's SARIF consumer; a bare log when the run stopped before it had one), the exit code and
// whether the gate could run at all in runs[0].invocations (with the usage and I/O errors as
// toolExecutionNotifications), the verdict and the stages in runs[0].properties.
void writeSarif(std::ostream& out, Json log, int exit_code, bool passed, const std::vector<Stage>& stages,
                const std::vector<std::string>& notifications) {
  if (log.is_discarded() || !log.contains("runs") || !log["runs"].is_array() || log["runs"].empty()) {
    std::ostringstream ignored;
    SarifToolInfo tool;
    tool.version = HUMANAV_VERSION;
    log = SarifDiagnosticConsumer(ignored, std::move(tool)).log();
  }
  Json& run = log["runs"][0];
  Json invocation{{"executionSuccessful", exit_code != kExitUsage}, {"exitCode", exit_code}};
  // The errors that stopped the gate (an input that could not be read, was over the size limit or
  // did not load) are notifications too, not only results.
  std::vector<std::string> all = notifications;
  if (exit_code == kExitUsage && run.contains("results"))
    for (const auto& result : run["results"])
      if (result.value("level", "") == "error" && result.contains("message"))
        all.push_back(result["message"].value("text", ""));
  if (!all.empty()) {
    Json list = Json::array();
    for (const auto& text : all) list.push_back(Json{{"level", "error"}, {"message", Json{{"text", text}}}});
    invocation["toolExecutionNotifications"] = std::move(list);
  }
  run["invocations"] = Json::array({std::move(invocation)});
  run["properties"] = Json{{"passed", passed}, {"exitCode", exit_code}, {"stages", stagesJson(stages)}};
  out << log.dump(2) << "\n";
}

int runGate(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("gate",
                 "humanav gate --constraints FILE [--expect SEQ | --instruction TEXT] [--scenario FILE]... [options]",
                 "The deployment gate: passes only when the constraints parse in the target dialect with no\n"
                 "error (warnings too with -Werror), pass every check with the knowledge base, leave a plan\n"
                 "in every scenario given (or with no scenario), and, with --expect, mean the intended sequence\n"
                 "(the verdict of 'verify' is 'correct' in every scenario). Stages: parse, lint, consistent,\n"
                 "meaning. The horizon defaults to the length of --expect or the largest junction the\n"
                 "constraints name. --instruction gives the intended sequence as a driving instruction in\n"
                 "English (the built-in compiler, as for translate). Exit status: 0 passed, 1 failed (also an\n"
                 "instruction it cannot read), 2 usage or I/O error.");
  args.repeated("--constraints", "FILE", "constraints (any dialect, or a raw LLM reply); '-' reads standard input");
  args.option("--expect", "STEPS", "the intended maneuvers, comma-separated (as for verify)");
  args.option("--instruction", "TEXT", "the intended maneuvers as a driving instruction (the built-in compiler)");
  args.option("--to", "DIALECT", "the target dialect the constraints must parse in")
      .choices({"clingo", "dlv", "dlv2", "core2"});
  args.option("--format", "FORMAT", "report format", "text").choices({"text", "json", "sarif"});
  args.option("--report", "FILE.html",
              "also write one self-contained HTML page: the stages, the diagnostics with their source lines, the "
              "counterexample and the missing plan drawn beside the intended one");
  addKbFlags(args, "builtin");
  addInputFlags(args);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  std::string format = args.value("--format");
  // Past the flag parser, --format sarif always writes one SARIF log to standard output (a CI
  // upload step reads it), also for a usage error; the plain message still goes to standard error.
  auto usage = [&](const std::string& message) {
    args.usageError(context.err, message);
    if (format == "sarif") writeSarif(context.out, Json(nullptr), kExitUsage, false, {}, {message});
    return kExitUsage;
  };
  if (!args.has("--constraints")) return usage("--constraints is required");
  if (args.has("--report"))
    if (auto problem = clobberProblem(args, {"--report"}, {"--constraints", "--scenario", "--kb"}, false))
      return usage(*problem);
  if (args.has("--expect") && args.has("--instruction"))
    return usage("give the intended maneuvers with --expect or --instruction, not both");
  std::optional<ir::ManeuverSequence> expected;
  if (args.has("--expect")) {
    std::string error;
    expected = ir::parseManeuverList(args.value("--expect"), &error);
    if (!expected) return usage("--expect: " + error);
  }
  auto given_horizon = kbHorizonFlag(args);
  if (!given_horizon)
    return usage("--horizon needs a number of junctions from 1 to 10000, got '" + args.value("--horizon") + "'");
  std::ostringstream input_errors;
  auto input = readInputFlags(args, input_errors);
  if (!input) {
    context.err << input_errors.str();
    std::string message = input_errors.str().substr(0, input_errors.str().find('\n'));
    if (message.starts_with("humanav gate: ")) message = message.substr(14);
    if (format == "sarif") writeSarif(context.out, Json(nullptr), kExitUsage, false, {}, {message});
    return kExitUsage;
  }
  std::optional<Dialect> target;
  if (args.has("--to")) target = parseDialect(args.value("--to"));

  std::ostringstream diagnostics_text;
  Session session(context, *input);
  if (format == "json")
    session.useJsonOutput(diagnostics_text);
  else if (format == "sarif")
    session.useSarifOutput(diagnostics_text);
  else
    session.useTextOutput(diagnostics_text);
  std::ostringstream report_diagnostics;
  JsonDiagnosticConsumer report_consumer(report_diagnostics);
  if (args.has("--report")) session.diagnostics().addConsumer(&report_consumer);
  // Ends a run that stopped with a usage error (`message`) or an I/O error (no message: the
  // diagnostics say it) after the session started: the SARIF log (with the diagnostics so far) to
  // standard output; for the other formats the I/O error's diagnostics to standard error.
  auto stop = [&](const std::string& message) {
    session.finish();
    if (!message.empty()) args.usageError(context.err, message);
    if (format == "sarif") {
      std::vector<std::string> notes;
      if (!message.empty()) notes.push_back(message);
      writeSarif(context.out, Json::parse(diagnostics_text.str(), nullptr, false), kExitUsage, false, {}, notes);
    } else if (message.empty()) {
      context.err << diagnostics_text.str();
    }
    return kExitUsage;
  };

  if (args.has("--instruction")) {
    auto compiled = compileInstructionArgument(session, args.value("--instruction"));
    std::string error;
    if (compiled) expected = placeInstruction(*compiled, args.values("--scenario"), &error);
    if (!expected) {
      if (compiled) return stop("--instruction: " + error);
      session.finish();
      // The instruction's own diagnostics are the report: the gate did not start.
      if (format == "sarif") {
        writeSarif(context.out, Json::parse(diagnostics_text.str(), nullptr, false), kExitErrors, false, {}, {});
      } else if (format == "json") {
        Json doc = Json::parse(diagnostics_text.str(), nullptr, false);
        Json out;
        out["passed"] = false;
        out["stages"] = Json::array();
        out["diagnostics"] = doc.is_discarded() ? Json::array() : doc["diagnostics"];
        context.out << out.dump(2) << "\n";
      } else {
        context.out << diagnostics_text.str();
      }
      return kExitErrors;
    }
  }

  std::vector<Stage> stages;
  ir::Program program;
  bool io_failed = false;
  std::size_t before = session.diagnostics().errorCount();
  for (const auto& path : args.values("--constraints")) {
    std::error_code ec;
    if (path != "-" && std::filesystem::is_directory(path, ec)) {
      session.diagnostics().report(DiagId::IoError, {}, "cannot read '" + path + "': it is a directory");
      io_failed = true;
      continue;
    }
    auto file = session.read(path);
    if (!file) {
      io_failed = true;
      continue;
    }
    session.parse(*file, target, program);
  }
  if (io_failed) return stop("");
  Stage parse{"parse", session.diagnostics().errorCount() == before, false, "", {}, Json()};
  std::string dialect(dialectName(target ? *target : program.dialect));
  parse.detail = Json{{"statements", program.statements.size()},
                      {"dialect", dialect},
                      {"errors", session.diagnostics().errorCount() - before}};
  parse.summary =
      parse.passed ? std::to_string(program.statements.size()) + " statements read as " + dialect
                   : std::to_string(session.diagnostics().errorCount() - before) + " errors reading them as " + dialect;
  stages.push_back(parse);

  int at_least = expected ? static_cast<int>(expected->steps.size()) : 0;
  std::optional<KbSetup> setup;
  std::optional<passes::Knowledge> knowledge;
  bool unsafe = false;  // clingo cannot ground the constraints: only the static checks run
  if (parse.passed) {
    if (*given_horizon > 0 && *given_horizon < at_least)
      return stop("--horizon " + std::to_string(*given_horizon) + " is shorter than the " + std::to_string(at_least) +
                  " expected steps");
    int horizon = horizonOf(*given_horizon, program, at_least);
    auto request = kbRequestFromFlags(args, session, horizon);
    if (!request) return stop("");
    if (!session.diagnostics().hasErrors()) {
      unsafe = hasUnsafeVariable(program, session, request->kb, target, horizon);
      if (unsafe)
        runStaticChecks(program, session, request->kb, target, horizon);  // the lint stage's errors
      else
        setup = loadKbSetup(session, program, *request);
    }
    if (setup)
      knowledge = args.value("--kb") == "builtin"
                      ? passes::Knowledge::builtin()
                      : passes::Knowledge::fromProgram(setup->problems.front().kbProgram(), args.value("--kb"));
  }
  if (setup) {
    std::size_t errors_before = session.diagnostics().errorCount();
    std::size_t warnings_before = session.diagnostics().warningCount();
    runAllChecks(program, session, &*knowledge, &setup->solverContext(), target, setup->horizon);
    std::size_t errors = session.diagnostics().errorCount() - errors_before;
    std::size_t warnings = session.diagnostics().warningCount() - warnings_before;
    Stage lint{"lint", errors == 0, false, "", {}, Json{{"errors", errors}, {"warnings", warnings}}};
    lint.summary = std::to_string(errors) + " errors, " + std::to_string(warnings) + " warnings (horizon " +
                   std::to_string(setup->horizon) + ")";
    stages.push_back(lint);
    stages.push_back(consistentStage(*setup, session));
    if (expected) {
      planner::VerifyOptions verify_options;
      if (*given_horizon > 0) verify_options.exact_horizon = *given_horizon;
      stages.push_back(meaningStage(*setup, session, *expected, ir::formatManeuverSequence(*expected), verify_options));
    }
  } else if (parse.passed) {
    // The planner refused the constraints (the errors above say where and why) or a knowledge
    // base or scenario did not load: that is the lint stage failing, not a stage skipped.
    std::size_t errors = session.diagnostics().errorCount() - before;
    stages.push_back(Stage{
        "lint",
        false,
        false,
        std::to_string(errors) + (unsafe ? " errors: a variable is unsafe, so the constraints cannot be grounded"
                                         : " errors: the planner refused the constraints, or the knowledge base or a "
                                           "scenario did not load"),
        {},
        Json{{"errors", errors}}});
    for (const char* name : {"consistent", "meaning"}) {
      if (std::string(name) == "meaning" && !expected) continue;
      stages.push_back(Stage{name, false, true, "not run: the lint stage failed", {}, Json(nullptr)});
    }
  } else {
    std::string why = "the parse stage failed";
    for (const char* name : {"lint", "consistent", "meaning"}) {
      if (std::string(name) == "meaning" && !expected) continue;
      stages.push_back(Stage{name, false, true, "not run: " + why, {}, Json(nullptr)});
    }
  }
  bool passed = std::all_of(stages.begin(), stages.end(), [](const Stage& s) { return s.passed; });
  session.finish();
  if (args.has("--report")) {
    planner::ReportInput report;
    report.title = "humanav gate";
    report.command = commandLine("gate", argv);
    report.passed = passed;
    report.stages = stagesJson(stages);
    Json diagnostics = Json::parse(report_diagnostics.str(), nullptr, false);
    if (!diagnostics.is_discarded() && diagnostics.contains("diagnostics"))
      report.diagnostics = diagnostics["diagnostics"];
    report.source_line = sourceLines(session.sources());
    report.expected = expected;
    if (setup && !setup->problems.empty()) report.picture.traffic = setup->problems.front().traffic();
    if (!writeReportPage("gate", args.value("--report"), planner::reportToHtml(report), context.err)) return kExitUsage;
  }

  if (format == "text") {
    context.out << diagnostics_text.str();
    printText(context.out, passed, stages);
  } else if (format == "json") {
    Json doc = Json::parse(diagnostics_text.str(), nullptr, false);
    Json out;
    out["passed"] = passed;
    out["stages"] = stagesJson(stages);
    out["diagnostics"] = doc.is_discarded() ? Json::array() : doc["diagnostics"];
    context.out << out.dump(2) << "\n";
  } else {
    writeSarif(context.out, Json::parse(diagnostics_text.str(), nullptr, false), passed ? kExitOk : kExitErrors, passed,
               stages, {});
  }
  return passed ? kExitOk : kExitErrors;
}

const bool registered =
    registerCommand({"gate", "the deployment gate: parse, lint, consistency and meaning of constraints", runGate});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
