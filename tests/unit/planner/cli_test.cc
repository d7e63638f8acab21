// The plan / verify / drive subcommands as a user runs them (skipped when the humanav binary has not
// been built in this build tree).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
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
  std::vector<nlohmann::json> lines;
  std::size_t begin = 0;
  while (begin < r.out.size()) {
    std::size_t end = r.out.find('\n', begin);
    lines.push_back(nlohmann::json::parse(r.out.substr(begin, end - begin)));
    begin = end + 1;
  }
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

}  // namespace
}  // namespace humanav::planner
