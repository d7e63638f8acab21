// DLV's bounded integers in constraints planned beside the handbook: `#int(X)` and DLV arithmetic
// take the handbook's #maxint (merged with the constraints' own), which is declared once, by the
// handbook. Before, each constraint was emitted alone and `#int` was refused as lacking a bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "PlannerTestSupport.h"
#include "planner/Planner.h"

namespace humanav::planner {
namespace {

using testing::Loaded;

std::unique_ptr<Loaded> loadDlv(const std::string& constraints, int horizon) {
  auto loaded = std::make_unique<Loaded>();
  loaded->diagnostics.addConsumer(&loaded->collected);
  ProblemOptions options;
  options.horizon = horizon;
  options.constraints_dialect = Dialect::Dlv;
  options.constraint_files.push_back(loaded->sources.addBuffer("bounds.dl", constraints));
  loaded->problem = Problem::load(options, loaded->sources, loaded->diagnostics);
  return loaded;
}

std::size_t answerSets(const std::string& constraints, int horizon) {
  auto loaded = loadDlv(constraints, horizon);
  EXPECT_TRUE(loaded->problem) << loaded->messages();
  if (!loaded->problem) return 0;
  auto result = plan(*loaded->problem, loaded->diagnostics);
  EXPECT_TRUE(result) << loaded->messages();
  return result ? result->answer_sets : 0;
}

// The knowledge base alone has 7^3 plans at horizon 3; two of the seven maneuvers at a junction
// turn left (at an intersection, or by a roundabout's left exit), so none at junction 3 leaves 245.
constexpr std::size_t kNoLeftAtThree = 343 - 2 * 49;

TEST(DlvBounds, IntWithTheConstraintsOwnMaxint) {
  EXPECT_EQ(answerSets("#maxint = 3.\n:- cross_left(T), #int(T), T > 2.\n", 3), kNoLeftAtThree);
}

TEST(DlvBounds, IntWithTheHandbooksMaxint) {
  // No #maxint in the constraints: DLV would take the handbook's (14 at horizon 3).
  EXPECT_EQ(answerSets(":- cross_left(T), #int(T), T > 2.\n", 3), kNoLeftAtThree);
}

TEST(DlvBounds, ArithmeticBeyondTheBoundIsFalse) {
  // 3 + 20 lies beyond #maxint = 14, so DLV's `U = T + 20` is false and the constraint never fires.
  EXPECT_EQ(answerSets(":- cross_left(T), U = T + 20, U > 0.\n", 3), 343u);
  EXPECT_EQ(answerSets(":- cross_left(T), U = T + 1, U > 3.\n", 3), kNoLeftAtThree);
}

TEST(DlvBounds, TheClingoBinaryAgreesAndSeesOneDeclaration) {
  if (!std::filesystem::exists("/usr/bin/clingo")) GTEST_SKIP() << "/usr/bin/clingo is not installed";
  auto loaded = loadDlv("#maxint = 3.\n:- cross_left(T), #int(T), T > 2.\n", 3);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  std::string text = loaded->problem->baseText();
  for (const auto& constraint : loaded->problem->constraints()) {
    EXPECT_EQ(constraint.clingo.find("#const"), std::string::npos) << constraint.clingo;
    text += constraint.clingo + "\n";
  }
  auto file = std::filesystem::temp_directory_path() / "humanav_dlv_bounds.lp";
  {
    std::ofstream out(file);
    out << text;
  }
  std::string output = testing::runCommand("/usr/bin/clingo 0 -q " + file.string() + " 2>&1");
  std::filesystem::remove(file);
  EXPECT_NE(output.find("Models       : " + std::to_string(kNoLeftAtThree) + "\n"), std::string::npos) << output;
}

}  // namespace
}  // namespace humanav::planner
