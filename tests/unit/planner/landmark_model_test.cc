// The landmark model of the handbook (x and y of the landmark's first junction found apart) against
// the rule it replaced, `landmark_at(L,X,Y) :- landmark(T,L), arrival_x(T,X), arrival_y(T,Y).`
// (which grounds H^3 rules per landmark in drive): the same plans, counts, landmark places and drive
// updates on every paper example and drive event file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "PlannerTestSupport.h"
#include "planner/Drive.h"
#include "planner/Planner.h"
#include "solver/Solver.h"

namespace humanav::planner::testing {
namespace {

const char* const kOldRule = "landmark_at(L,X,Y) :- landmark(T,L), arrival_x(T,X), arrival_y(T,Y).\n";

// The built-in handbook with its landmark place rules replaced by the old rule, as a --kb file.
std::string oldHandbookFile() {
  std::string text(kb::handbookText());
  std::size_t first = text.find("landmark_first(T,L) :-");
  std::size_t last = text.find("landmark_at(L,X,Y) :- landmark_x(L,X), landmark_y(L,Y).\n");
  EXPECT_NE(first, std::string::npos);
  EXPECT_NE(last, std::string::npos);
  std::size_t end = text.find('\n', last) + 1;
  text = text.substr(0, first) + kOldRule + text.substr(end);
  auto path = std::filesystem::temp_directory_path() / ("humanav-old-landmark-" + std::to_string(::getpid()) + ".dl");
  std::ofstream(path) << text;
  return path.string();
}

struct Case {
  std::string constraints;
  int horizon;
  std::vector<std::string> scenario;  // extra facts
};

std::unique_ptr<Loaded> loadWith(const Case& c, const std::string& kb_file) {
  auto loaded = std::make_unique<Loaded>();
  loaded->diagnostics.addConsumer(&loaded->collected);
  ProblemOptions options;
  options.horizon = c.horizon;
  options.kb_file = kb_file;
  auto path = paperDir() / c.constraints;
  options.constraint_files.push_back(loaded->sources.addBuffer(path.string(), readText(path)));
  for (const auto& fact : c.scenario) options.scenario.push_back({fact, {}});
  loaded->problem = Problem::load(options, loaded->sources, loaded->diagnostics);
  return loaded;
}

// Every answer set's plan atoms and landmark places.
std::set<std::vector<std::string>> answerSets(const Problem& problem) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::string text = problem.baseText() + inputDefinitions() + "#show landmark_at/3.\n";
  for (const auto& signature : planSignatures()) text += "#show " + signature + ".\n";
  for (const auto& constraint : problem.constraints()) text += constraint.clingo;
  solver::SolveResult result = solver::solveText(text, nullptr, diagnostics);
  std::set<std::vector<std::string>> out;
  for (const auto& model : result.models) out.insert(model.atoms);
  return out;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& file : {"ID0.dl", "ID1.dl", "ID2.dl", "ID1-no-exactly-once.dl", "landmark.dl"})
    for (int horizon : {2, 3}) out.push_back({file, horizon, {}});
  out.push_back({"landmark.dl", 3, {"landmark(2,gas_station)"}});
  out.push_back({"landmark.dl", 4, {"landmark(3,gas_station)", "sensed(1,roundabout)", "landmark(1,bus_stop)"}});
  out.push_back({"ID1.dl", 3, {"landmark(3,bakery)", "sensed(2,intersection)"}});
  return out;
}

TEST(LandmarkModel, SameAnswerSetsAsTheOldRule) {
  std::string old_kb = oldHandbookFile();
  std::size_t satisfiable = 0;  // ID1 at horizon 2 has no answer set: equal too, but not counted
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.constraints + " horizon " + std::to_string(c.horizon));
    auto now = loadWith(c, "");
    auto before = loadWith(c, old_kb);
    ASSERT_TRUE(now->problem) << now->messages();
    ASSERT_TRUE(before->problem) << before->messages();
    auto a = answerSets(*now->problem);
    satisfiable += a.empty() ? 0 : 1;
    EXPECT_EQ(a, answerSets(*before->problem));
    auto p = plan(*now->problem, now->diagnostics);
    auto q = plan(*before->problem, before->diagnostics);
    ASSERT_TRUE(p && q);
    EXPECT_EQ(planResultToJson(*p), planResultToJson(*q));
  }
  EXPECT_GE(satisfiable, 10u);
  std::filesystem::remove(old_kb);
}

std::vector<nlohmann::ordered_json> drive(Loaded& loaded, const std::string& events) {
  auto path = paperDir() / events;
  FileId file = loaded.sources.addBuffer(path.string(), readText(path), Origin::Scenario);
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = loaded.problem->horizon();
  DriveSession session(*loaded.problem, loaded.sources, loaded.diagnostics);
  EXPECT_TRUE(session.start());
  std::vector<nlohmann::ordered_json> updates{driveUpdateToJson(session.initial())};
  kb::ScenarioReader reader(loaded.sources, loaded.diagnostics, scenario_options);
  for (const auto& facts : testing::eventFacts(reader, loaded.sources, file))
    updates.push_back(driveUpdateToJson(session.apply(facts)));
  return updates;
}

TEST(LandmarkModel, SameDriveUpdatesAsTheOldRule) {
  std::string old_kb = oldHandbookFile();
  for (const char* events :
       {"drive-roundabout.jsonl", "drive-detour.jsonl", "drive-impossible.jsonl", "drive-landmark.jsonl"})
    for (const Case& c : {Case{"ID0.dl", 2, {}}, Case{"landmark.dl", 3, {}}}) {
      SCOPED_TRACE(std::string(events) + " " + c.constraints);
      auto now = loadWith(c, "");
      auto before = loadWith(c, old_kb);
      ASSERT_TRUE(now->problem && before->problem);
      EXPECT_EQ(drive(*now, events), drive(*before, events));
    }
  std::filesystem::remove(old_kb);
}

}  // namespace
}  // namespace humanav::planner::testing
