// `humanav drive`: replans after every sensor event, incrementally (a grounding with externals).
#ifdef HUMANAV_HAVE_PLANNER
#include <charconv>
#include <istream>
#include <ostream>
#include <string_view>

#include "cli/InstructionInput.h"
#include "cli/PlannerFlags.h"
#include "cli/Supervisor.h"
#include "frontend/nl/Instruction.h"
#include "ir/InputFile.h"
#include "ir/ProgramText.h"
#include "kb/Scenario.h"
#include "planner/Drive.h"

namespace humanav::cli {
namespace {

// The `passed` event, {"passed": N} or `passed(N).`: the car left junction N. nullopt when `line`
// is some other event; `step` is nullopt when it is a malformed passed event (diagnosed at `range`).
struct PassedEvent {
  std::optional<int> step;
};

std::optional<PassedEvent> readPassed(std::string_view line, SourceRange range, int horizon,
                                      DiagnosticEngine& diagnostics) {
  std::size_t a = line.find_first_not_of(" \t\r");
  std::size_t b = line.find_last_not_of(" \t\r");
  if (a == std::string_view::npos) return std::nullopt;
  std::string_view text = line.substr(a, b - a + 1);
  std::optional<std::int64_t> value;
  bool malformed = false;
  if (text.front() == '{') {
    if (text.find("\"passed\"") == std::string_view::npos) return std::nullopt;
    auto j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("passed")) return std::nullopt;  // the reader says why
    if (j.size() != 1 || !j["passed"].is_number_integer())
      malformed = true;
    else
      value = j["passed"].get<std::int64_t>();
  } else if (text.starts_with("passed(")) {
    std::string_view number = text.substr(7);
    std::size_t digits = number.find_first_not_of("0123456789");
    if (digits == 0 || digits == std::string_view::npos || digits > 9 || number.substr(digits) != ").")
      malformed = true;
    else
      value = std::stoll(std::string(number.substr(0, digits)));
  } else {
    return std::nullopt;
  }
  if (malformed) {
    diagnostics
        .report(DiagId::ScenarioSyntax, range,
                "a passed event is {\"passed\": N} or passed(N). with N the junction the car left, and nothing else")
        .note("e.g. {\"passed\": 1}");
    return PassedEvent{};
  }
  if (*value < 1 || *value > horizon) {
    diagnostics.report(DiagId::ScenarioStepOutOfRange, range,
                       "passed junction " + std::to_string(*value) + " is not a junction of the horizon 1.." +
                           std::to_string(horizon));
    return PassedEvent{};
  }
  return PassedEvent{static_cast<int>(*value)};
}

// --sighting NAME@N: the landmark NAME is expected at junction N (1..horizon). nullopt after
// writing why to `err`.
std::optional<planner::ExpectedSighting> readSightingFlag(const std::string& text, int horizon, std::ostream& err) {
  std::size_t at = text.rfind('@');
  std::string name = at == std::string::npos ? text : text.substr(0, at);
  std::string junction = at == std::string::npos ? "" : text.substr(at + 1);
  auto fail = [&](const std::string& why) {
    err << "humanav drive: error: --sighting '" << ir::programtext::displayValue(text) << "': " << why
        << "; write NAME@N, e.g. --sighting bank@3 (the bank is at junction 3)\n";
    return std::nullopt;
  };
  if (at == std::string::npos) return fail("no junction");
  if (auto why = ir::programtext::landmarkProblem(name)) return fail(*why);
  int value = 0;
  auto [end, error] = std::from_chars(junction.data(), junction.data() + junction.size(), value);
  if (junction.empty() || error != std::errc() || end != junction.data() + junction.size() || value < 1 ||
      value > horizon)
    return fail("the junction must be a number of the horizon 1.." + std::to_string(horizon));
  return planner::ExpectedSighting{name, value, false};
}

// The sightings of the instruction on the junctions from the car (placed by the scenario when a step
// is anchored at a landmark or a counted feature). One that cannot be placed is said in `unplaced`.
std::vector<planner::ExpectedSighting> instructionSightings(const ir::ManeuverSequence& sequence,
                                                            const std::vector<std::string>& scenario_paths,
                                                            std::vector<std::string>& unplaced) {
  std::string error;
  std::optional<ir::ManeuverSequence> placed = placeInstruction(sequence, scenario_paths, &error);
  std::vector<planner::ExpectedSighting> out;
  for (std::size_t i = 0; i < sequence.sightings.size(); ++i) {
    const ir::Sighting& seen = sequence.sightings[i];
    std::optional<int> junction;
    if (placed)
      junction = static_cast<int>(placed->sightings[i].after_step);
    else if (seen.after_step == 0)
      junction = 0;
    else
      junction = frontend::stepJunction(sequence, seen.after_step - 1);
    if (!junction || (*junction == 0 && !seen.between)) {
      unplaced.push_back("the sighting of the " + seen.landmark + " is not checked: " +
                         (error.empty() ? std::string("it is before the first junction") : error));
      continue;
    }
    out.push_back({seen.landmark, *junction, seen.between});
  }
  return out;
}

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
  ArgParser args("drive", "humanav drive (--constraints FILE | --instruction TEXT) --events FILE|- [options]",
                 "Reads sensor events one at a time (JSON lines such as {\"step\": 2, \"junction\": \"roundabout\"},\n"
                 "or ASP facts) and after each prints one JSON line with the current plans, their count and the\n"
                 "next maneuver (--format text: one line for a person, what went wrong indented below it).\n"
                 "The junction kinds and the facts reported are externals of one grounding: events assign\n"
                 "them and the solver solves again (multi-shot); a report of another kind (a blocked road, a\n"
                 "landmark) grounds once more to declare it. A report that makes the instruction impossible is\n"
                 "said plainly, with the conflicting facts and constraints. A landmark reported away from where\n"
                 "the instruction (or --sighting) said it would be is said in \"off_route\": the car may be off\n"
                 "the described route.\n"
                 "--time-limit holds for the first grounding and for each event.\n"
                 "Exit status: 0 the drive ended with a plan, 1 it ended impossible or with errors (also a limit\n"
                 "hit or a solver crash), 2 usage or I/O, 3 interrupted (SIGINT/SIGTERM, between two lines).");
  addPlannerFlags(args, "3", {"text", "json"}, "json");  // JSON lines, as drive has always printed
  args.option("--events", "FILE", "the sensor events; '-' reads standard input line by line");
  args.option("--instruction", "TEXT",
              "drive by this driving instruction (the built-in compiler), checking the landmarks it describes");
  args.repeated("--sighting", "NAME@N",
                "the instruction said landmark NAME is at junction N (translate prints these); a report "
                "of NAME elsewhere is said in \"off_route\"");
  args.option("-n", "N", "plans enumerated after each event (0 = all)", "100").alias("--models");
  args.flag("--from-scratch", "ground and solve anew after every event (for comparison)");
  args.flag("--timing", "add \"ms\", the time each event took, to every line (for benchmarks)");
  // (--stats, from the planner flags: every line gets a "stats" member with the calls it made.)
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (!args.has("--events")) return args.usageError(context.err, "--events is required");
  std::string events_path = args.value("--events");
  // The event stream is read line by line as it arrives: standard input cannot also be a file.
  auto stdin_once = [&]() -> std::optional<int> {
    if (args.has("--instruction") && args.has("--constraints"))
      return args.usageError(context.err, "--constraints and --instruction exclude each other; give one of them");
    if (events_path != "-") return std::nullopt;
    std::vector<std::string> others = args.values("--constraints");
    if (args.has("--instruction")) others.push_back(args.value("--instruction"));
    for (const auto& path : args.values("--scenario")) others.push_back(path);
    if (args.has("--kb")) others.push_back(args.value("--kb"));
    for (const auto& path : others)
      if (path == "-")
        return args.usageError(context.err,
                               "standard input ('-') is the event stream of --events -; it cannot also "
                               "be read as --instruction, --constraints, --scenario or --kb (give those as files)");
    return std::nullopt;
  };
  int exit = kExitOk;
  auto work = startPlannerWork(args, context.err, exit, stdin_once);
  if (!work) return exit;
  const InputOptions& input = work->input;
  const std::uint64_t models = work->models;

  PlannerRun run(args, context, work->input);
  Session& session = run.session;
  int status = kExitOk;
  solver::Stats& stats = run.stats;
  solver::Stats* timing = run.timing;
  std::optional<InstructionConstraints> instruction;
  if (args.has("--instruction")) {
    instruction = instructionConstraints(args, session, context.err, "drive", status);
    if (!instruction) return status;
  }
  auto problem = run.load(status, instruction ? instruction->horizon : std::nullopt, false,
                          instruction ? &instruction->program : nullptr);
  if (!problem) return status;
  std::vector<planner::ExpectedSighting> sightings;
  if (instruction) {
    std::vector<std::string> unplaced;
    sightings = instructionSightings(instruction->sequence, args.values("--scenario"), unplaced);
    for (const auto& why : unplaced) context.err << "humanav drive: note: " << why << "\n";
  }
  for (const auto& flag : args.values("--sighting")) {
    auto sighting = readSightingFlag(flag, problem->horizon(), context.err);
    if (!sighting) {
      session.finish();
      return kExitUsage;
    }
    sightings.push_back(*sighting);
  }
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = problem->horizon();
  scenario_options.dialect = input.parse.dialect;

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

  // The scenario is known before the first event: a landmark it places elsewhere is said at once.
  for (const auto& sighting : planner::offRouteSightings(sightings, problem->scenarioFacts()))
    context.err << "humanav drive: note: the scenario disagrees with the instruction: "
                << planner::offRouteText(sighting) << "\n";
  planner::DriveOptions options;
  options.model_limit = static_cast<std::size_t>(models);
  options.incremental = !args.has("--from-scratch");
  options.sightings = std::move(sightings);
  reportPhase("grounding the drive problem of", constraintFiles(args));
  planner::DriveSession drive(*problem, session.sources(), session.diagnostics(), options, known);
  if (!drive.start()) {
    session.finish();
    return kExitErrors;
  }
  kb::ScenarioReader reader(session.sources(), session.diagnostics(), scenario_options);
  bool impossible = false;
  std::size_t stats_from = 0;
  const bool text = args.value("--format") == "text";
  auto print = [&](const planner::DriveUpdate& update) {
    OutputSection output;  // an interrupt ends the drive between two lines, never inside one
    session.flush();
    impossible = update.impossible;
    std::optional<nlohmann::ordered_json> calls;
    if (timing) {
      if (text)
        printStats(stats, context.err, stats_from);  // as plan and verify do for text
      else
        calls = statsToJson(stats, stats_from);
      stats_from = stats.calls().size();
    }
    if (text)
      context.out << planner::driveUpdateText(update);
    else
      context.out << planner::driveUpdateLine(update, args.has("--timing"), calls ? &*calls : nullptr) << "\n";
    context.out.flush();
  };
  auto report = [&](const std::vector<kb::ScenarioFact>& facts) {
    std::vector<planner::SensorFact> sensor;
    sensor.reserve(facts.size());
    for (const auto& fact : facts) sensor.push_back({fact.text(), fact.statement.range});
    print(drive.apply(sensor));
  };
  // A passed event moves the drive on; false when the line is another event.
  auto passed = [&](std::string_view line, SourceRange range) {
    auto event = readPassed(line, range, problem->horizon(), session.diagnostics());
    if (!event) return false;
    if (event->step)
      print(drive.pass(*event->step));
    else
      session.flush();
    return true;
  };
  if (events_file) {
    std::string_view text = session.sources().text(*events_file);
    std::uint32_t begin = 0;
    std::uint32_t number = 0;
    while (begin < text.size()) {
      std::size_t newline = text.find('\n', begin);
      std::uint32_t end = static_cast<std::uint32_t>(newline == std::string_view::npos ? text.size() : newline);
      ++number;
      std::string_view line = text.substr(begin, end - begin);
      bool blank = line.find_first_not_of(" \t\r") == std::string_view::npos;
      if (!blank) {
        reportEvent(events_path, number, line);  // the time limit holds for each event
        if (!passed(line, SourceRange{*events_file, begin, end})) report(reader.feedJsonLine(*events_file, begin, end));
      }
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
      reportIdle();  // waiting for the sensors is not limited
      LineStatus got = readBoundedLine(context.in, line, input.max_input_bytes);
      if (got == LineStatus::End) break;
      ++number;
      if (got == LineStatus::TooLong) {
        session.diagnostics().report(DiagId::LimitExceeded, {},
                                     "event " + std::to_string(number) +
                                         " of standard input is longer than the "
                                         "input-size limit of " +
                                         formatBytes(input.max_input_bytes) +
                                         " (raise it with --max-input-size); the drive stops here");
        session.finish();
        return kExitUsage;
      }
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      reportEvent(kStdinName, number, line);
      if (line.find("passed") != std::string::npos) {
        // The line in a buffer of its own, on its own line number, for the diagnostics' file:line.
        FileId file = session.sources().addBuffer("<stdin>", std::string(number - 1, '\n') + line, Origin::Scenario);
        auto begin = static_cast<std::uint32_t>(number - 1);
        if (passed(line, SourceRange{file, begin, static_cast<std::uint32_t>(begin + line.size())})) continue;
      }
      report(reader.feedText("<stdin>", number, line));
    }
  }
  session.finish();
  if (session.diagnostics().hasErrors() || impossible) return kExitErrors;
  return kExitOk;
}

const bool registered =
    registerCommand({"drive", "replan incrementally as sensor events arrive", runDrive, /*supervised=*/true});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
