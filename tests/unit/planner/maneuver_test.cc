// The Maneuver IR's --expect notation and reading plans out of answer-set atoms.
#include "ir/Maneuver.h"

#include <gtest/gtest.h>

#include "planner/Plan.h"

namespace humanav {
namespace {

TEST(ManeuverList, ParsesEveryStepForm) {
  std::string error;
  auto sequence =
      ir::parseManeuverList("left, straight,RIGHT,u-turn,exit 2,roundabout:right,any,left@bus_stop", &error);
  ASSERT_TRUE(sequence) << error;
  ASSERT_EQ(sequence->steps.size(), 8u);
  EXPECT_EQ(sequence->steps[0].action, ir::Action::Left);
  EXPECT_EQ(sequence->steps[2].action, ir::Action::Right);
  EXPECT_EQ(sequence->steps[3].action, ir::Action::UTurn);
  EXPECT_EQ(sequence->steps[4].action, ir::Action::Exit);
  EXPECT_EQ(sequence->steps[4].exit, 2);
  EXPECT_EQ(sequence->steps[4].junction, ir::JunctionKind::Roundabout);
  EXPECT_EQ(sequence->steps[5].junction, ir::JunctionKind::Roundabout);
  EXPECT_EQ(sequence->steps[6].action, ir::Action::Any);
  EXPECT_EQ(sequence->steps[7].landmark, "bus_stop");
  EXPECT_EQ(ir::formatManeuverSequence(*sequence),
            "left,straight,right,u_turn,exit 2,roundabout:right,any,left@bus_stop");
}

TEST(ManeuverList, RejectsWhatIsNotAManeuver) {
  std::string error;
  EXPECT_FALSE(ir::parseManeuverList("left,jump", &error));
  EXPECT_NE(error.find("'jump' is not a maneuver"), std::string::npos) << error;
  EXPECT_FALSE(ir::parseManeuverList("exit 5", &error));
  EXPECT_NE(error.find("exits 1 to 4"), std::string::npos) << error;
  EXPECT_FALSE(ir::parseManeuverList("left,,right", &error));
  EXPECT_FALSE(ir::parseManeuverList("", &error));
  EXPECT_FALSE(ir::parseManeuverList("intersection:u_turn", &error));
  EXPECT_FALSE(ir::parseManeuverList("intersection:exit 1", &error));
}

TEST(SplitAtom, SplitsTopLevelArgumentsOnly) {
  auto atom = planner::splitAtom("hv_support(3,cross_left(2),hv_body(step(2),f(\"a,b\")))");
  ASSERT_TRUE(atom);
  EXPECT_EQ(atom->predicate, "hv_support");
  ASSERT_EQ(atom->args.size(), 3u);
  EXPECT_EQ(atom->args[1], "cross_left(2)");
  EXPECT_EQ(atom->args[2], "hv_body(step(2),f(\"a,b\"))");
  auto constant = planner::splitAtom("hv_expect");
  ASSERT_TRUE(constant);
  EXPECT_TRUE(constant->args.empty());
}

TEST(ReadPlan, ReadsKindsManeuversExitsDetoursAndLandmarks) {
  planner::Plan plan =
      planner::readPlan({"junction(1,intersection)", "cross_left(1)", "junction(2,roundabout)", "cross_straight(2)",
                         "take_exit(2,2)", "detour(2)", "landmark(2,gas_station)", "cross_right(7)", "pose(1,3,3,w)"},
                        2);
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[0].junction, ir::JunctionKind::Intersection);
  EXPECT_EQ(plan.steps[0].maneuver, ir::Action::Left);
  EXPECT_FALSE(plan.steps[0].exit);
  EXPECT_EQ(plan.steps[1].exit, 2);
  EXPECT_TRUE(plan.steps[1].detour);
  EXPECT_TRUE(plan.detour);
  EXPECT_EQ(plan.steps[1].landmarks, std::vector<std::string>{"gas_station"});
  EXPECT_EQ(
      planner::planToJson(plan).dump(),
      R"({"steps":[{"step":1,"junction":"intersection","maneuver":"left"},)"
      R"({"step":2,"junction":"roundabout","maneuver":"straight","exit":2,"detour":true,"landmarks":["gas_station"]}],)"
      R"("detour":true})");
  EXPECT_EQ(planner::planToText(plan), "1 intersection: left, 2 roundabout: straight (exit 2) [detour] @gas_station");
}

TEST(PlanFollows, ChecksActionsExitsAndKinds) {
  planner::Plan plan = planner::readPlan(
      {"junction(1,roundabout)", "cross_left(1)", "take_exit(1,3)", "junction(2,intersection)", "cross_right(2)"}, 2);
  EXPECT_TRUE(planner::planFollows(plan, *ir::parseManeuverList("left,right")));
  EXPECT_TRUE(planner::planFollows(plan, *ir::parseManeuverList("exit 3,any")));
  EXPECT_TRUE(planner::planFollows(plan, *ir::parseManeuverList("left")));
  EXPECT_FALSE(planner::planFollows(plan, *ir::parseManeuverList("exit 1,right")));
  EXPECT_FALSE(planner::planFollows(plan, *ir::parseManeuverList("left,roundabout:right")));
  EXPECT_FALSE(planner::planFollows(plan, *ir::parseManeuverList("right,left")));
  EXPECT_FALSE(planner::planFollows(plan, *ir::parseManeuverList("left,right,left")));
}

TEST(SortPlans, OrdersDeterministicallyAndDropsDuplicates) {
  auto a = planner::readPlan({"junction(1,roundabout)", "cross_left(1)"}, 1);
  auto b = planner::readPlan({"junction(1,intersection)", "cross_right(1)"}, 1);
  auto c = planner::readPlan({"junction(1,intersection)", "cross_left(1)"}, 1);
  std::vector<planner::Plan> plans = {a, b, c, a};
  planner::sortPlans(plans);
  ASSERT_EQ(plans.size(), 3u);
  EXPECT_EQ(plans[0], c);
  EXPECT_EQ(plans[1], b);
  EXPECT_EQ(plans[2], a);
}

}  // namespace
}  // namespace humanav
