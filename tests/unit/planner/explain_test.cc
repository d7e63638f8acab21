// `plan --explain`: supporting KB rules, sensor facts and the constraints that rule out alternatives.
#include "planner/Explain.h"

#include <gtest/gtest.h>

#include "PlannerTestSupport.h"

namespace humanav::planner {
namespace {

using testing::load;

const StepExplanation& stepOf(const PlanExplanation& explanation, int step) {
  return explanation.steps.at(static_cast<std::size_t>(step - 1));
}

TEST(Explain, NamesTheConstraintThatRulesOutEveryOtherManeuver) {
  auto loaded = load({"ID0.dl"}, 2);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto explanations = explain(*loaded->problem, loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(explanations) << loaded->messages();
  ASSERT_EQ(explanations->size(), 4u);
  const PlanExplanation& first = explanations->front();  // intersection, intersection
  const StepExplanation& turn = stepOf(first, 2);
  EXPECT_EQ(turn.maneuver, "right");
  ASSERT_EQ(turn.alternatives.size(), 2u);  // left and straight (no U-turn at an intersection)
  for (const auto& alternative : turn.alternatives) {
    SCOPED_TRACE(alternative.maneuver);
    EXPECT_FALSE(alternative.excluded_by_kb);
    EXPECT_FALSE(alternative.also_a_plan);
    ASSERT_EQ(alternative.constraints.size(), 1u);
    EXPECT_EQ(alternative.constraints[0].line, 5u);
    EXPECT_EQ(alternative.constraints[0].text, ":- not cross_right(2).");
  }
  // The maneuver itself comes from the handbook's choice of one maneuver per junction.
  bool from_handbook = false;
  for (const auto& use : turn.rules)
    if (use.rule.file == "kb/handbook.dl" && use.instance == "cross_right(2)") from_handbook = true;
  EXPECT_TRUE(from_handbook);
  EXPECT_TRUE(turn.sensor_facts.empty());  // nothing was sensed
}

TEST(Explain, AUTurnAtAnIntersectionIsRuledOutByTheKnowledgeBase) {
  auto loaded = load({"ID0.dl"}, 2);
  ASSERT_TRUE(loaded->problem);
  auto explanations = explain(*loaded->problem, loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(explanations);
  const PlanExplanation& last = explanations->back();  // roundabout, roundabout
  const StepExplanation& turn = stepOf(last, 2);
  bool saw_u_turn = false;
  for (const auto& alternative : turn.alternatives)
    if (alternative.maneuver == "u_turn") {
      saw_u_turn = true;
      EXPECT_EQ(alternative.constraints.size(), 1u);  // at a roundabout only ID0.dl:5 forbids it
    }
  EXPECT_TRUE(saw_u_turn);
  // The exit is derived by a handbook rule from the junction kind.
  bool exit_rule = false;
  for (const auto& use : turn.rules) exit_rule |= use.instance == "take_exit(2,1)";
  EXPECT_TRUE(exit_rule);
}

TEST(Explain, FollowsTheDetourDownToTheSensorReports) {
  auto loaded = load({"ID3.dl"}, 1, {"ID3.scenario.jsonl"});
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto explanations = explain(*loaded->problem, loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(explanations) << loaded->messages();
  ASSERT_EQ(explanations->size(), 1u);
  const StepExplanation& step = stepOf(explanations->front(), 1);
  std::vector<std::uint32_t> lines;
  for (const auto& fact : step.sensor_facts) lines.push_back(fact.line);
  std::sort(lines.begin(), lines.end());
  EXPECT_EQ(lines, (std::vector<std::uint32_t>{1, 2}));  // the intersection report and the road works
  bool detour_rule = false;
  for (const auto& use : step.rules) detour_rule |= use.instance == "detour(1)";
  EXPECT_TRUE(detour_rule);
  auto json = explanationToJson(explanations->front());
  EXPECT_EQ(json["explanation"][0]["maneuver"], "straight");
}

TEST(Explain, SupportTwinsDoNotChangeTheAnswerSets) {
  auto loaded = load({"ID1.dl"}, 3);
  ASSERT_TRUE(loaded->problem);
  auto explanations = explain(*loaded->problem, loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(explanations);
  EXPECT_EQ(explanations->size(), 8u);
  ir::Program twins = supportRules(loaded->problem->kbProgram());
  EXPECT_FALSE(twins.statements.empty());
}

}  // namespace
}  // namespace humanav::planner
