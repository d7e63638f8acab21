// `drive` against re-planning from scratch: after every event, the drive's answer (the number of
// answer sets, the plans, whether enumeration was complete, the next maneuver and whether it is
// certain) is that of a fresh `plan` on the facts known so far, and the clingo binary counts the
// same answer sets on that plan's program. The drive grounds only some reports as externals and
// declares the others when they arrive; this proves that nothing the car was told is lost or added.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>

#include "PlannerTestSupport.h"
#include "planner/Drive.h"
#include "planner/Planner.h"

namespace humanav::planner::testing {
namespace {

struct Stream {
  std::string constraints;  // under examples/paper
  int horizon;
  std::vector<std::string> events;  // JSON lines, one event each, or an atom given to the session as is
  std::size_t model_limit = 0;      // the drive's -n (0: all)
};

std::vector<Stream> streams() {
  std::vector<Stream> out;
  // Every kind of report, a correction of a junction's kind, a landmark named by the constraints
  // and one that nobody named, two facts in one event.
  std::vector<std::string> mixed = {
      R"({"step": 1, "junction": "intersection"})",
      R"({"step": 3, "landmark": "gas_station"})",
      R"({"step": 2, "junction": "roundabout"})",
      R"({"step": 2, "closed_exit": 3})",
      R"({"step": 4, "junction": "roundabout"})",
      "sensed(4,intersection)",  // the reader refuses a correction; the session takes it
      R"({"step": 1, "no_turn": "left"})",
      R"({"step": 5, "landmark": "bakery"})",
      R"({"step": 3, "one_way_against": "left"})",
      R"({"step": 1, "blocked": "straight"})",
      R"({"step": 5, "junction": "roundabout"})",
      R"({"step": 6, "junction": "intersection", "blocked": "right"})",
  };
  for (const char* constraints : {"landmark.dl", "ID1.dl", "ID0.dl"}) out.push_back({constraints, 6, mixed});
  // The benchmark's kind of stream: one junction after the other, the gas station half way; with
  // -n 100 the first events stop at the model limit.
  std::vector<std::string> ahead;
  for (int step = 1; step <= 9; ++step)
    ahead.push_back(step == 4 ? R"({"step": 4, "landmark": "gas_station"})"
                              : R"({"step": )" + std::to_string(step) + R"(, "junction": ")" +
                                    (step % 3 == 0 ? "roundabout" : "intersection") + "\"}");
  out.push_back({"landmark.dl", 10, ahead, 100});
  out.push_back({"landmark.dl", 10, ahead, 0});
  // Reports that make the instruction impossible, and the drive going on after them.
  out.push_back({"ID0.dl",
                 3,
                 {R"({"step": 1, "junction": "intersection"})", R"({"step": 2, "blocked": "right"})",
                  R"({"step": 3, "junction": "roundabout"})"}});
  return out;
}

// The facts known after each event, as the drive keeps them: a new kind of a junction replaces
// the old one.
void remember(std::map<std::string, SensorFact>& known, const std::vector<SensorFact>& facts) {
  for (const auto& fact : facts) {
    auto atom = splitAtom(fact.atom);
    if (atom && atom->predicate == "sensed" && atom->args.size() == 2)
      for (auto it = known.begin(); it != known.end();) {
        auto old = splitAtom(it->first);
        if (old && old->predicate == "sensed" && old->args[0] == atom->args[0] && it->first != fact.atom)
          it = known.erase(it);
        else
          ++it;
      }
    known[fact.atom] = fact;
  }
}

// A fresh problem with the facts known so far as its scenario.
std::unique_ptr<Loaded> fresh(const Stream& stream, const std::map<std::string, SensorFact>& known) {
  auto loaded = std::make_unique<Loaded>();
  loaded->diagnostics.addConsumer(&loaded->collected);
  ProblemOptions options;
  options.horizon = stream.horizon;
  auto path = paperDir() / stream.constraints;
  options.constraint_files.push_back(loaded->sources.addBuffer(path.string(), readText(path)));
  for (const auto& [atom, fact] : known) options.scenario.push_back({atom, {}});
  loaded->problem = Problem::load(options, loaded->sources, loaded->diagnostics);
  return loaded;
}

// The number of answer sets that the clingo binary finds on the program `plan --emit-program`
// prints for this problem (nullopt when it cannot be run).
std::optional<std::size_t> clingoCount(const Problem& problem) {
  auto file = std::filesystem::temp_directory_path() / ("humanav-drive-oracle-" + std::to_string(::getpid()) + ".lp");
  std::string text = problem.baseText() + inputDefinitions();
  for (const auto& constraint : problem.constraints()) text += constraint.clingo + "\n";
  std::ofstream(file) << text;
  std::string output = runCommand("/usr/bin/clingo 0 -q " + file.string() + " 2>&1");
  std::filesystem::remove(file);
  auto at = output.find("Models       : ");
  if (at == std::string::npos) return std::nullopt;
  return std::stoul(output.substr(at + 15));
}

// What `next` must say, from every answer set of the fresh problem (no junction passed: step 1).
struct ExpectedNext {
  std::set<std::string> maneuvers;  // at junction 1, over every plan
  std::set<std::optional<int>> exits;
};
ExpectedNext expectedNext(const PlanResult& all) {
  ExpectedNext out;
  for (const auto& plan : all.plans) {
    out.maneuvers.insert(maneuverWord(plan.steps[0]));
    out.exits.insert(plan.steps[0].exit);
  }
  return out;
}

TEST(DriveOracle, EveryEventAnswersAsAFreshPlanOnTheFactsKnownSoFar) {
  const bool have_clingo = std::filesystem::exists("/usr/bin/clingo");
  std::size_t compared = 0, cut = 0, counted = 0;
  for (const Stream& stream : streams()) {
    SCOPED_TRACE(stream.constraints + " horizon " + std::to_string(stream.horizon) + " -n " +
                 std::to_string(stream.model_limit));
    Loaded loaded;
    loaded.diagnostics.addConsumer(&loaded.collected);
    {
      auto path = paperDir() / stream.constraints;
      ProblemOptions options;
      options.horizon = stream.horizon;
      options.compiled_kb = true;  // as the CLI loads it
      options.constraint_files.push_back(loaded.sources.addBuffer(path.string(), readText(path)));
      loaded.problem = Problem::load(options, loaded.sources, loaded.diagnostics);
    }
    ASSERT_TRUE(loaded.problem) << loaded.messages();
    std::string events;
    for (const auto& line : stream.events) events += line + "\n";
    FileId file = loaded.sources.addBuffer("events.jsonl", events, Origin::Scenario);
    DriveOptions options;
    options.model_limit = stream.model_limit;
    DriveSession session(*loaded.problem, loaded.sources, loaded.diagnostics, options);
    ASSERT_TRUE(session.start());
    kb::ScenarioOptions scenario_options;
    scenario_options.horizon = stream.horizon;
    kb::ScenarioReader reader(loaded.sources, loaded.diagnostics, scenario_options);
    std::map<std::string, SensorFact> known;
    std::string_view text = loaded.sources.text(file);
    std::uint32_t begin = 0;
    for (std::size_t event = 0; begin < text.size(); ++event) {
      auto end = static_cast<std::uint32_t>(text.find('\n', begin));
      std::vector<SensorFact> facts;
      if (text[begin] == '{') {
        for (const auto& fact : reader.feedJsonLine(file, begin, end))
          facts.push_back({fact.text(), fact.statement.range});
      } else {
        facts.push_back({std::string(text.substr(begin, end - begin)), {}});
      }
      begin = end + 1;
      ASSERT_FALSE(facts.empty()) << stream.events[event];
      SCOPED_TRACE("event " + std::to_string(event + 1) + ": " + stream.events[event]);
      DriveUpdate update = session.apply(facts);
      remember(known, facts);
      // The line drive prints is written directly; it is the JSON value's text.
      EXPECT_EQ(driveUpdateLine(update), dumpJson(driveUpdateToJson(update)));
      nlohmann::ordered_json stats = {{"calls", nlohmann::ordered_json::array()}};
      nlohmann::ordered_json with_stats = driveUpdateToJson(update, true);
      with_stats["stats"] = stats;
      EXPECT_EQ(driveUpdateLine(update, true, &stats), dumpJson(with_stats));

      auto oracle = fresh(stream, known);
      ASSERT_TRUE(oracle->problem) << oracle->messages();
      auto all = plan(*oracle->problem, oracle->diagnostics, 0);
      ASSERT_TRUE(all);
      auto limited = plan(*oracle->problem, oracle->diagnostics, stream.model_limit);
      ASSERT_TRUE(limited);
      ++compared;

      EXPECT_EQ(update.plans.answer_sets, limited->answer_sets);
      EXPECT_EQ(update.plans.exhausted, limited->exhausted);
      EXPECT_EQ(update.impossible, all->answer_sets == 0);
      if (update.plans.exhausted) {
        EXPECT_EQ(update.plans.plans, all->plans);
      } else {
        // Stopped at the model limit: which answer sets come first is the solver's order, but
        // every plan shown is one of the fresh problem's.
        ++cut;
        for (const auto& p : update.plans.plans)
          EXPECT_NE(std::find(all->plans.begin(), all->plans.end(), p), all->plans.end()) << planToText(p);
      }
      if (have_clingo) {
        auto count = clingoCount(*oracle->problem);
        ASSERT_TRUE(count);
        EXPECT_EQ(*count, all->answer_sets);
        ++counted;
      }

      if (all->answer_sets == 0) {
        EXPECT_FALSE(update.next);
        continue;
      }
      ASSERT_TRUE(update.next);
      EXPECT_EQ(update.next->step, 1);
      ExpectedNext expected = expectedNext(*all);
      if (update.plans.exhausted) {
        if (expected.maneuvers.size() == 1) {
          ASSERT_TRUE(update.next->maneuver);
          EXPECT_EQ(std::string(ir::actionName(*update.next->maneuver)), *expected.maneuvers.begin());
          EXPECT_EQ(update.next->exit, expected.exits.size() == 1 ? *expected.exits.begin() : std::nullopt);
          EXPECT_TRUE(update.next->certain);
        } else {
          EXPECT_FALSE(update.next->maneuver);
          EXPECT_EQ(std::set<std::string>(update.next->options.begin(), update.next->options.end()),
                    expected.maneuvers);
        }
      } else if (update.next->maneuver) {
        // The plans shown agree; certain says whether every answer set does.
        EXPECT_EQ(update.next->certain, expected.maneuvers.size() == 1);
        EXPECT_TRUE(expected.maneuvers.count(std::string(ir::actionName(*update.next->maneuver))));
      } else {
        for (const auto& option : update.next->options) EXPECT_TRUE(expected.maneuvers.count(option)) << option;
      }
    }
  }
  EXPECT_GE(compared, 40u);
  EXPECT_GE(cut, 3u);  // the model limit was met, so that branch was tested
  if (!have_clingo) GTEST_SKIP() << "/usr/bin/clingo is not installed: compared with the embedded solver only";
  EXPECT_EQ(counted, compared);
}

}  // namespace
}  // namespace humanav::planner::testing
