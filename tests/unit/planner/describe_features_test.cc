// `describe` reads constraints that count junction features or name landmarks back by them ("turn
// left at the second traffic light"), not by junction numbers, when that is what they say: the words
// are read back by the built-in reader and proven with verify.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "PlannerTestSupport.h"
#include "backend/ManeuverLowering.h"
#include "frontend/nl/Instruction.h"
#include "planner/Describe.h"
#include "planner/Verify.h"

namespace humanav::planner {
namespace {

// The constraints `translate` writes for `instruction` (clingo).
std::string constraintsOf(const std::string& instruction) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  FileId file = sources.addBuffer("<instruction>", instruction);
  auto sequence = frontend::compileInstruction(file, sources, diagnostics);
  EXPECT_TRUE(sequence) << instruction;
  if (!sequence) return "";
  return backend::emitManeuvers(*sequence, Dialect::Clingo, diagnostics).text;
}

// A scenario file of JSON lines (removed when the test ends).
class ScenarioFile {
 public:
  explicit ScenarioFile(const std::string& lines)
      : path_(std::filesystem::temp_directory_path() /
              ("humanav-describe-" + std::to_string(getpid()) + "-" + std::to_string(counter_++) + ".jsonl")) {
    std::ofstream(path_) << lines;
  }
  ~ScenarioFile() { std::filesystem::remove(path_); }
  ScenarioFile(const ScenarioFile&) = delete;
  ScenarioFile& operator=(const ScenarioFile&) = delete;
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

DescribeResult described(const std::string& constraints, int horizon, const std::vector<std::string>& scenario = {}) {
  auto loaded = testing::load({}, horizon, scenario, constraints);
  EXPECT_TRUE(loaded->problem) << loaded->messages();
  if (!loaded->problem) return {};
  auto result = describe(*loaded->problem, loaded->sources, loaded->diagnostics);
  EXPECT_TRUE(result) << loaded->messages();
  return result ? *result : DescribeResult{};
}

TEST(DescribeFeatures, TheSecondTrafficLightIsSaidSo) {
  DescribeResult result = described(constraintsOf("Turn left at the second traffic light."), 3);
  EXPECT_EQ(result.reading, "turn left at the second traffic light");
  EXPECT_TRUE(result.anchored);
  ASSERT_TRUE(result.maneuvers);
  EXPECT_EQ(ir::formatManeuverSequence(*result.maneuvers), "left#2traffic_light^0");
  // Checked on every route up to the bound and every report of lights, but a count of lights is
  // beyond what the route bound covers: said, not claimed.
  EXPECT_FALSE(result.proven);
  EXPECT_NE(result.not_proven.find("correct for routes of 1 to"), std::string::npos) << result.not_proven;
  EXPECT_NE(describeResultToText(result).find("not proven beyond"), std::string::npos);
}

TEST(DescribeFeatures, WithTheLightsOfAScenarioTheReadingIsProven) {
  ScenarioFile lights(R"({"step": 2, "feature": "traffic_light"})"
                      "\n"
                      R"({"step": 3, "feature": "traffic_light"})"
                      "\n");
  DescribeResult result = described(constraintsOf("Turn left at the second traffic light."), 4, {lights.path()});
  EXPECT_EQ(result.reading, "turn left at the second traffic light");  // not "at junction 3"
  EXPECT_TRUE(result.proven) << result.not_proven;
}

TEST(DescribeFeatures, CountsFromTheTurnBeforeAndReadsTheJunctionKindsOfFeatures) {
  EXPECT_EQ(described(constraintsOf("Turn right at the first junction, then turn left at the second traffic light."), 4)
                .reading,
            "turn right at the first junction, then turn left at the second traffic light");
  EXPECT_EQ(described(constraintsOf("Turn right, then turn left at the T-junction."), 3).reading,
            "turn right at the first junction, then turn left at the next T-junction");
  EXPECT_EQ(described(constraintsOf("Turn left at the next stop sign, then go straight, then turn right."), 4).reading,
            "turn left at the next stop sign, then go straight, then turn right");
}

TEST(DescribeFeatures, ALandmarkIsSaidByItsName) {
  DescribeResult church = described(constraintsOf("Turn left at the church."), 3);
  EXPECT_EQ(church.reading, "turn left at the church");
  EXPECT_TRUE(church.proven) << church.not_proven;
  EXPECT_EQ(described(constraintsOf("Go straight at the first junction, then turn left at the church."), 3).reading,
            "go straight at the first junction, then turn left at the church");
  EXPECT_EQ(described(constraintsOf("Turn left at the gas station, then turn right."), 3).reading,
            "turn left at the gas station, then turn right");
  ScenarioFile placed(R"({"step": 2, "landmark": "church"})"
                      "\n");
  EXPECT_EQ(described(constraintsOf("Turn left at the church."), 3, {placed.path()}).reading,
            "turn left at the church");  // not "go straight at the first junction, then turn left"
}

TEST(DescribeFeatures, ConstraintsThatNameJunctionsAreStillReadByJunction) {
  // The turn is at junction 1 wherever the church is: "turn left at the church" would move it.
  DescribeResult result = described(":- not cross_left(1).\n:- landmark(1,church), cross_right(1).\n", 2);
  EXPECT_FALSE(result.anchored);
  EXPECT_EQ(result.reading, "turn left at the first junction");
  // A light named, but the turn is at junction 2 whatever the lights.
  DescribeResult positional = described(
      ":- not cross_straight(1).\n:- not cross_left(2).\n:- feature(2,traffic_light), not cross_left(2).\n", 2);
  EXPECT_FALSE(positional.anchored);
  EXPECT_EQ(positional.reading, "go straight at the first junction, then turn left");
}

TEST(DescribeFeatures, HostileNamesInTheConstraintsAreNotReadAsLandmarks) {
  // A string, and ASP text in one, where a landmark constant would be: nothing to say "at the" of.
  DescribeResult result = described(":- landmark(T,\"x\\\"). :- a.\"), not cross_left(T).\n", 2);
  EXPECT_FALSE(result.anchored);
  EXPECT_EQ(result.reading.find("at the x"), std::string::npos) << result.reading;
}

// verify --expect with a counted step (`left#2traffic_light^0`): the sequence means what its lowering
// requires, not "left at junction 1" (the step has no junction of its own).
TEST(VerifyFeatures, ACountedStepMeansWhatItsLoweringRequires) {
  auto loaded = testing::load({}, 3, {}, constraintsOf("Turn left at the second traffic light."));
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto verdictFor = [&](const std::string& notation) {
    auto expected = ir::parseManeuverList(notation);
    EXPECT_TRUE(expected) << notation;
    return verify(*loaded->problem, *expected, loaded->sources, loaded->diagnostics);
  };
  auto same = verdictFor("left#2traffic_light^0");
  ASSERT_TRUE(same);
  // No witness on any route checked; the count is beyond the route bound, so not proven beyond it.
  EXPECT_EQ(same->verdict, Verdict::NotProven) << verifyResultToText(*same);
  EXPECT_FALSE(same->counterexample);
  EXPECT_FALSE(same->missing);
  for (const char* other : {"left#traffic_light", "left#2stop_sign^0", "straight,left", "left"}) {
    auto verdict = verdictFor(other);
    ASSERT_TRUE(verdict) << other;
    EXPECT_EQ(verdict->verdict, Verdict::Wrong) << other << ": " << verifyResultToText(*verdict);
  }
  // The enumerating oracle reads the counted step the same way (on its one horizon, no lights reported).
  ScenarioFile lights(R"({"step": 2, "feature": "traffic_light"})"
                      "\n"
                      R"({"step": 3, "feature": "traffic_light"})"
                      "\n");
  auto lit = testing::load({}, 3, {lights.path()}, constraintsOf("Turn left at the second traffic light."));
  ASSERT_TRUE(lit->problem) << lit->messages();
  for (const auto& [notation, want] :
       std::vector<std::pair<std::string, Verdict>>{{"left#2traffic_light^0", Verdict::Correct},
                                                    {"left#traffic_light", Verdict::Wrong},
                                                    {"left", Verdict::Wrong}}) {
    auto expected = ir::parseManeuverList(notation);
    ASSERT_TRUE(expected);
    auto enumerated = verifyByEnumeration(*lit->problem, *expected, lit->sources, lit->diagnostics);
    ASSERT_TRUE(enumerated) << lit->messages();
    EXPECT_EQ(enumerated->verdict, want) << notation << ": " << verifyResultToText(*enumerated);
  }
}

}  // namespace
}  // namespace humanav::planner
