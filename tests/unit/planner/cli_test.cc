// The plan / verify / drive subcommands as a user runs them (skipped when the humanav binary has not
// been built in this build tree).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "PlannerTestSupport.h"

namespace humanav::planner {
namespace {

std::string humanav() { return (std::filesystem::path(HUMANAV_BINARY_DIR) / "humanav").string(); }

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun run(const std::string& arguments) {
  std::string command = "cd " + testing::paperDir().string() + " && " + humanav() + " " + arguments + " 2>/dev/null";
  CliRun result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) result.out.append(buffer, n);
  int status = pclose(pipe);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::vector<nlohmann::json> jsonLines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    lines.push_back(nlohmann::json::parse(text.substr(begin, end - begin), nullptr, false));
    begin = end + 1;
  }
  return lines;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(humanav())) GTEST_SKIP() << humanav() << " is not built";
  }
};

TEST_F(Cli, VerifyExitsZeroOnlyForCorrect) {
  // Listing 1 is right on exactly three junctions and wrong on four.
  EXPECT_EQ(run("verify --constraints ID1.dl --expect left,straight,right").code, 1);
  EXPECT_EQ(run("verify --constraints ID1.dl --expect left,straight,right --horizon 3").code, 0);
  EXPECT_EQ(run("verify --constraints ID0.dl --expect straight,right").code, 0);
  EXPECT_EQ(run("verify --constraints ID1-reversed.dl --expect left,straight,right").code, 1);
  EXPECT_EQ(run("verify --constraints ID1-no-exactly-once.dl --expect left,straight,right").code, 1);
  EXPECT_EQ(run("verify --constraints ID0-contradiction.dl --expect straight,right").code, 1);
  EXPECT_EQ(run("verify --constraints ID1.dl --expect left,jump").code, 2);
  EXPECT_EQ(run("verify --constraints ID1.dl").code, 2);
  EXPECT_EQ(run("verify --constraints no-such-file.dl --expect left").code, 2);
}

TEST_F(Cli, VerifyJsonHasTheIssueFields) {
  CliRun r = run("verify --constraints ID1-no-exactly-once.dl --expect left,straight,right --horizon 3 --format json");
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "under-constrained");
  EXPECT_EQ(j["scope"]["horizons"]["from"], 3);
  EXPECT_EQ(j["scope"]["horizons"]["to"], 3);
  EXPECT_EQ(j["scope"]["horizons"]["exact"], true);
  EXPECT_EQ(j["scope"]["scenarios"]["every_report"], true);
  EXPECT_TRUE(j["counterexample"].is_object());
  EXPECT_EQ(j["counterexample"]["route_length"], 3);
  EXPECT_TRUE(j["counterexample"]["report"].is_array());
  EXPECT_TRUE(j["conflict"].is_array());
  // The default scope: every route from 3 on; the witness of the missing plan is on 4.
  auto every = nlohmann::json::parse(run("verify --constraints ID1-no-exactly-once.dl --expect left,straight,right "
                                         "--format json")
                                         .out);
  EXPECT_EQ(every["verdict"], "wrong");
  EXPECT_TRUE(every["scope"]["horizons"]["to"].is_null());
  EXPECT_EQ(every["missing"]["route_length"], 4);
}

TEST_F(Cli, PlanJsonHasTheIssueLayout) {
  CliRun r = run("plan --constraints ID1.dl --horizon 3 --format json");
  EXPECT_EQ(r.code, 0);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["answer_sets"], 8);
  ASSERT_EQ(j["plans"].size(), 8u);
  EXPECT_EQ(j["plans"][7]["steps"][1].dump(), R"({"exit":2,"junction":"roundabout","maneuver":"straight","step":2})");
  const std::string prefix =
      R"({"answer_sets": 8, "plans": [{"steps": [{"step": 1, "junction": "intersection", "maneuver": "left"}, )";
  EXPECT_EQ(r.out.substr(0, prefix.size()), prefix);
  EXPECT_EQ(run("plan --constraints ID0-contradiction.dl --horizon 2").code, 1);
}

TEST_F(Cli, DrivePrintsOneLinePerEvent) {
  CliRun r = run("drive --constraints ID0.dl --horizon 2 --events drive-impossible.jsonl");
  EXPECT_EQ(r.code, 1);  // the drive ended impossible
  auto lines = jsonLines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["event"], 1);
  EXPECT_EQ(lines[0]["answer_sets"], 2);
  EXPECT_EQ(lines[0]["next"]["maneuver"], "straight");
  EXPECT_EQ(lines[1]["impossible"], true);
  EXPECT_EQ(lines[1]["conflict"][0]["line"], 2);
  // Standard input, one event per line.
  CliRun piped = run("drive --constraints ID0.dl --horizon 2 --events - < drive-roundabout.jsonl");
  EXPECT_EQ(piped.code, 0);
  EXPECT_NE(piped.out.find(R"("junction": "roundabout", "maneuver": "right", "exit": 1)"), std::string::npos)
      << piped.out;
}

TEST_F(Cli, DriveSaysWhenALandmarkIsReportedAwayFromTheInstruction) {
  auto events = std::filesystem::temp_directory_path() / ("humanav-drive-sighting-" + std::to_string(getpid()));
  {
    std::ofstream out(events);
    out << R"({"step": 1, "landmark": "bank"})"
        << "\n"
        << R"({"step": 2, "landmark": "bank"})"
        << "\n";
  }
  std::string instruction = R"(--instruction "Turn left at the second junction, where the bank is on the corner, )"
                            R"(then turn right." --events )" +
                            events.string();
  CliRun r = run("drive " + instruction);
  EXPECT_EQ(r.code, 0);
  auto lines = jsonLines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  ASSERT_TRUE(lines[0].contains("off_route")) << r.out;
  EXPECT_EQ(lines[0]["off_route"][0]["landmark"], "bank");
  EXPECT_EQ(lines[0]["off_route"][0]["reported_at"], 1);
  EXPECT_EQ(lines[0]["off_route"][0]["expected_at"], 2);
  // The text output says it on a line of its own.
  CliRun text = run("drive --format text " + instruction);
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("event 1: next junction 1: straight; 8 plans\n  off route: the bank was expected at junction "
                          "2 but is reported at junction 1: the car may be off the described route\nevent 2:"),
            std::string::npos)
      << text.out;
  EXPECT_FALSE(lines[1].contains("off_route"));  // at junction 2, where the instruction put it
  EXPECT_EQ(lines[1]["plans"][0]["steps"][1]["maneuver"], "left");
  // The same check for a constraint file, from the flag that translate prints.
  CliRun flag = run("drive --constraints ID0.dl --sighting bank@2 --events " + events.string());
  auto flagged = jsonLines(flag.out);
  ASSERT_EQ(flagged.size(), 2u) << flag.out;
  EXPECT_EQ(flagged[0]["off_route"][0]["expected_at"], 2);
  // Hostile values: ASP text as a landmark name, a junction past the horizon, no junction. Refused
  // before anything is solved (usage, exit 2).
  for (const char* bad : {R"('bank). :- a. %@2')", R"('x\"y@1')", "bank@99999999999", "bank@0", "bank", "@2"}) {
    CliRun refused = run(std::string("drive --constraints ID0.dl --sighting ") + bad + " --events " + events.string());
    EXPECT_EQ(refused.code, 2) << bad;
    EXPECT_TRUE(refused.out.empty()) << bad << ": " << refused.out;
  }
  // A step anchored at a landmark: the scenario places it, and the sighting after it with it.
  auto scenario = events.string() + ".scenario.jsonl";
  {
    std::ofstream out(scenario);
    out << R"({"step": 1, "landmark": "church"})"
        << "\n";
  }
  CliRun placed = run(
      "drive --scenario " + scenario +
      R"( --instruction "Turn right at the church, then left at the next junction, where the bank is on the corner." )"
      "--events " +
      events.string());
  auto placed_lines = jsonLines(placed.out);
  ASSERT_EQ(placed_lines.size(), 2u) << placed.out;
  EXPECT_EQ(placed_lines[0]["off_route"][0]["expected_at"], 2);  // the junction after the church's
  EXPECT_FALSE(placed_lines[1].contains("off_route"));
  // A scenario that places the landmark elsewhere is said before the first event (standard error).
  {
    std::ofstream out(scenario, std::ios::app);
    out << R"({"step": 3, "landmark": "bank"})"
        << "\n";
  }
  CliRun noted = run("drive --scenario " + scenario + " --sighting bank@2 --constraints ID0.dl --horizon 3 --events " +
                     events.string() + " 2>&1 >/dev/null | cat");
  EXPECT_NE(noted.out.find("note: the scenario disagrees with the instruction: the bank was expected at junction 2 "
                           "but is reported at junction 3"),
            std::string::npos)
      << noted.out;
  std::filesystem::remove(scenario);
  // ASP text as a landmark of the instruction is refused by the reader ([instruction-syntax], exit 1):
  // nothing is solved and nothing printed.
  CliRun hostile =
      run(R"(drive --instruction 'Turn left where the "bank). :- a." is on the corner' --events )" + events.string());
  EXPECT_EQ(hostile.code, 1);
  EXPECT_TRUE(hostile.out.empty()) << hostile.out;
  // --instruction and --constraints exclude each other.
  EXPECT_EQ(run("drive --constraints ID0.dl " + instruction).code, 2);
  std::filesystem::remove(events);
}

}  // namespace
}  // namespace humanav::planner
