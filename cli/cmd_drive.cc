// `humanav drive`: replans after every sensor event, incrementally (one grounding, externals).
#ifdef HUMANAV_HAVE_PLANNER
#include <istream>
#include <ostream>

#include "cli/PlannerFlags.h"
#include "ir/InputFile.h"
#include "kb/Scenario.h"
#include "planner/Drive.h"

namespace humanav::cli {
namespace {

enum class LineStatus : std::uint8_t { Line, End, TooLong };

// std::getline without a bound would read an endless line into memory.
LineStatus readBoundedLine(std::istream& in, std::string& line, std::size_t max_bytes) {
  line.clear();
  std::streambuf* buffer = in.rdbuf();
  while (true) {
    int c = buffer->sbumpc();
    if (c == std::char_traits<char>::eof()) return line.empty() ? LineStatus::End : LineStatus::Line;
    if (c == '\n') return LineStatus::Line;
    if (line.size() >= max_bytes) return LineStatus::TooLong;
    line.push_back(static_cast<char>(c));
  }
}

int runDrive(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("drive", "humanav drive --constraints FILE --events FILE|- [options]",
                 "Reads sensor events one at a time (JSON lines such as {\"step\": 2, \"junction\": \"roundabout\"},\n"
                 "or ASP facts) and after each prints one JSON line with the current plans, their count and the\n"
                 "next maneuver. The problem is grounded once, every possible sensor fact an external; events\n"
                 "assign them and the solver solves again (multi-shot), never from scratch. A report that makes\n"
                 "the instruction impossible is said plainly, with the conflicting facts and constraints.\n"
                 "Exit status: 0 the drive ended with a plan, 1 it ended impossible or with errors, 2 usage or I/O.");
  addPlannerFlags(args, "3");
  args.option("--events", "FILE", "the sensor events; '-' reads standard input line by line");
  args.option("-n", "N", "plans enumerated after each event (0 = all)", "100").alias("--models");
  args.flag("--from-scratch", "ground and solve anew after every event (for comparison)");
  args.flag("--timing", "add \"ms\", the time each event took, to every line (for benchmarks)");
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok) return args.exitCode(status, context.out);
  if (!args.has("--events")) return args.usageError(context.err, "--events is required");
  if (!horizonFlag(args)) return args.usageError(context.err, "--horizon needs a number of junctions, got '" + args.value("--horizon") + "'");
  auto models = parseCount(args.value("-n"));
  if (!models) return args.usageError(context.err, "-n needs a number of models, got '" + args.value("-n") + "'");
  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  std::string events_path = args.value("--events");
  if (events_path == "-") {
    // The event stream is read line by line as it arrives: standard input cannot also be a file.
    std::vector<std::string> others = args.values("--constraints");
    for (const auto& path : args.values("--scenario")) others.push_back(path);
    if (args.has("--kb")) others.push_back(args.value("--kb"));
    for (const auto& path : others)
      if (path == "-")
        return args.usageError(context.err, "standard input ('-') is the event stream of --events -; it cannot also "
                                            "be read as --constraints, --scenario or --kb (give those as files)");
  }

  Session session(context, *input);
  int status = kExitOk;
  auto problem = loadPlannerProblem(args, session, status);
  if (!problem) {
    session.finish();
    return status;
  }
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = problem->horizon();
  scenario_options.dialect = input->parse.dialect;

  // An event file is read ahead only to learn the landmark names to declare as externals; the
  // events are still applied one at a time.
  std::optional<FileId> events_file;
  std::vector<planner::SensorFact> known;
  if (events_path != "-") {
    events_file = session.read(events_path, Origin::Scenario);
    if (!events_file) {
      session.finish();
      return kExitUsage;
    }
    DiagnosticEngine scratch(session.sources());
    kb::ScenarioReader ahead(session.sources(), scratch, scenario_options);
    for (const auto& fact : ahead.feedJsonLines(*events_file)) known.push_back({fact.text(), fact.statement.range});
  }

  planner::DriveOptions options;
  options.model_limit = static_cast<std::size_t>(*models);
  options.incremental = !args.has("--from-scratch");
  planner::DriveSession drive(*problem, session.sources(), session.diagnostics(), options, known);
  if (!drive.start()) {
    session.finish();
    return kExitErrors;
  }
  kb::ScenarioReader reader(session.sources(), session.diagnostics(), scenario_options);
  bool impossible = false;
  auto report = [&](const std::vector<kb::ScenarioFact>& facts) {
    std::vector<planner::SensorFact> sensor;
    for (const auto& fact : facts) sensor.push_back({fact.text(), fact.statement.range});
    planner::DriveUpdate update = drive.apply(sensor);
    session.flush();
    impossible = update.impossible;
    context.out << planner::dumpJson(planner::driveUpdateToJson(update, args.has("--timing"))) << "\n";
    context.out.flush();
  };
  if (events_file) {
    std::string_view text = session.sources().text(*events_file);
    std::uint32_t begin = 0;
    while (begin < text.size()) {
      std::size_t newline = text.find('\n', begin);
      std::uint32_t end = static_cast<std::uint32_t>(newline == std::string_view::npos ? text.size() : newline);
      bool blank = text.substr(begin, end - begin).find_first_not_of(" \t\r") == std::string_view::npos;
      if (!blank) report(reader.feedJsonLine(*events_file, begin, end));
      begin = end + 1;
    }
  } else {
    if (!session.claimStdin()) {
      session.finish();
      return kExitUsage;
    }
    std::string line;
    std::uint32_t number = 0;
    // One event per line; a line is never longer than the input-size limit (an endless line,
    // such as /dev/zero, ends the drive instead of filling memory).
    while (true) {
      LineStatus got = readBoundedLine(context.in, line, input->max_input_bytes);
      if (got == LineStatus::End) break;
      ++number;
      if (got == LineStatus::TooLong) {
        session.diagnostics().report(DiagId::LimitExceeded, {},
                                     "event " + std::to_string(number) + " of standard input is longer than the "
                                     "input-size limit of " + formatBytes(input->max_input_bytes) +
                                     " (raise it with --max-input-size); the drive stops here");
        session.finish();
        return kExitUsage;
      }
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      report(reader.feedText("<stdin>", number, line));
    }
  }
  session.finish();
  if (session.diagnostics().hasErrors() || impossible) return kExitErrors;
  return kExitOk;
}

const bool registered = registerCommand({"drive", "replan incrementally as sensor events arrive", runDrive});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
