// `drive`: event streams that change the plan, solved on one grounding.
#include "planner/Drive.h"

#include <gtest/gtest.h>

#include "PlannerTestSupport.h"

namespace humanav::planner {
namespace {

using testing::load;

// Feeds every line of an events file under examples/paper, one event at a time.
std::vector<DriveUpdate> driveThrough(testing::Loaded& loaded, const std::string& events, bool incremental = true,
                                      std::vector<ExpectedSighting> sightings = {}) {
  auto path = testing::paperDir() / events;
  FileId file = loaded.sources.addBuffer(path.string(), testing::readText(path), Origin::Scenario);
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = loaded.problem->horizon();
  DriveOptions options;
  options.incremental = incremental;
  options.sightings = std::move(sightings);
  DriveSession session(*loaded.problem, loaded.sources, loaded.diagnostics, options);
  EXPECT_TRUE(session.start());
  std::vector<DriveUpdate> updates;
  updates.push_back(session.initial());
  kb::ScenarioReader reader(loaded.sources, loaded.diagnostics, scenario_options);
  for (const auto& facts : testing::eventFacts(reader, loaded.sources, file)) updates.push_back(session.apply(facts));
  return updates;
}

TEST(Drive, ARoundaboutTurnsTurnRightIntoTakeExitOne) {
  auto loaded = load({"ID0.dl"}, 2);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto updates = driveThrough(*loaded, "drive-roundabout.jsonl");
  ASSERT_EQ(updates.size(), 3u);
  EXPECT_EQ(updates[0].plans.answer_sets, 4u);  // both junction kinds open at both junctions
  EXPECT_EQ(updates[1].plans.answer_sets, 2u);  // junction 1 is an intersection
  ASSERT_EQ(updates[2].plans.answer_sets, 1u);  // junction 2 is a roundabout
  const PlanStep& second = updates[2].plans.plans[0].steps[1];
  EXPECT_EQ(second.junction, ir::JunctionKind::Roundabout);
  EXPECT_EQ(second.maneuver, ir::Action::Right);
  EXPECT_EQ(second.exit, 1);
  ASSERT_TRUE(updates[2].next);
  EXPECT_EQ(updates[2].next->step, 1);
  EXPECT_EQ(updates[2].next->maneuver, ir::Action::Straight);
  EXPECT_TRUE(updates[2].next->certain);
  for (const auto& update : updates) EXPECT_FALSE(update.regrounded);
  auto json = driveUpdateToJson(updates[2]);
  EXPECT_EQ(json["event"], 2);
  EXPECT_EQ(json["plans"][0]["steps"][1]["exit"], 1);
}

TEST(Drive, ABlockedRoadBringsADetour) {
  auto loaded = load({"ID0.dl"}, 2);
  ASSERT_TRUE(loaded->problem);
  auto updates = driveThrough(*loaded, "drive-detour.jsonl");
  ASSERT_EQ(updates.size(), 3u);
  for (const auto& p : updates[1].plans.plans) EXPECT_FALSE(p.detour);
  ASSERT_FALSE(updates[2].plans.plans.empty());
  for (const auto& p : updates[2].plans.plans) {
    EXPECT_TRUE(p.detour);
    EXPECT_TRUE(p.steps[0].detour);
    EXPECT_EQ(p.steps[0].maneuver, ir::Action::Straight);
  }
}

TEST(Drive, ALandmarkFoundMovesTheTurn) {
  auto loaded = load({"landmark.dl"}, 3);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto updates = driveThrough(*loaded, "drive-landmark.jsonl");
  ASSERT_EQ(updates.size(), 3u);
  // Before the gas station is seen the car goes straight everywhere.
  for (const auto& p : updates[1].plans.plans)
    for (const auto& s : p.steps) EXPECT_EQ(s.maneuver, ir::Action::Straight);
  ASSERT_FALSE(updates[2].plans.plans.empty());
  for (const auto& p : updates[2].plans.plans) {
    EXPECT_EQ(p.steps[1].maneuver, ir::Action::Right);
    EXPECT_EQ(p.steps[1].landmarks, std::vector<std::string>{"gas_station"});
  }
  EXPECT_FALSE(updates[2].regrounded);  // gas_station was declared up front (the constraints name it)
}

TEST(Drive, ALandmarkReportedAwayFromItsSightingIsSaidAsOffRoute) {
  auto loaded = load({"landmark.dl"}, 3);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  // The instruction said the gas station would be at junction 3; the sensors report it at 2.
  auto updates = driveThrough(*loaded, "drive-landmark.jsonl", true, {{"gas_station", 3, false}});
  ASSERT_EQ(updates.size(), 3u);
  EXPECT_TRUE(updates[1].off_route.empty());  // a junction kind is no landmark
  ASSERT_EQ(updates[2].off_route.size(), 1u);
  EXPECT_EQ(updates[2].off_route[0].landmark, "gas_station");
  EXPECT_EQ(updates[2].off_route[0].reported, 2);
  EXPECT_EQ(updates[2].off_route[0].expected.junction, 3);
  EXPECT_EQ(offRouteText(updates[2].off_route[0]),
            "the gas_station was expected at junction 3 but is reported at junction 2");
  // Its own field: the message is not the place for it; the text output has a line of its own.
  EXPECT_EQ(updates[2].message.find("expected"), std::string::npos) << updates[2].message;
  std::string text = driveUpdateText(updates[2]);
  EXPECT_NE(text.find("\n  off route: the gas_station was expected at junction 3 but is reported at junction 2: the "
                      "car may be off the described route\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(driveUpdateText(updates[1]).find("off route"), std::string::npos);
  auto json = driveUpdateToJson(updates[2]);
  EXPECT_EQ(json["off_route"][0]["reported_at"], 2);
  EXPECT_EQ(json["off_route"][0]["expected_at"], 3);
  // A sighting is a check, not a constraint: the plans are those of the drive without it.
  auto plain = driveThrough(*loaded, "drive-landmark.jsonl");
  EXPECT_EQ(updates[2].plans.answer_sets, plain[2].plans.answer_sets);
  EXPECT_TRUE(plain[2].off_route.empty());
  EXPECT_EQ(driveUpdateToJson(plain[2]).count("off_route"), 0u);
  // Where it was expected, nothing is said.
  auto right = driveThrough(*loaded, "drive-landmark.jsonl", true, {{"gas_station", 2, false}});
  EXPECT_TRUE(right[2].off_route.empty());
}

TEST(OffRouteSightings, ComparesEveryReportedLandmarkWithWhereTheInstructionPutIt) {
  std::vector<ExpectedSighting> sightings = {{"bank", 2, false}, {"park", 3, true}, {"bank", 5, false}};
  auto off = [&](const std::string& atom) { return offRouteSightings(sightings, {{atom, {}}}); };
  EXPECT_TRUE(off("landmark(2,bank)").empty());
  EXPECT_TRUE(off("landmark(5,bank)").empty());   // the second bank the instruction describes
  EXPECT_EQ(off("landmark(4,bank)").size(), 2u);  // neither bank: both sightings are named
  // On the road after junction 3: reported at either end of it.
  EXPECT_TRUE(off("landmark(3,park)").empty());
  EXPECT_TRUE(off("landmark(4,park)").empty());
  ASSERT_EQ(off("landmark(1,park)").size(), 1u);
  EXPECT_EQ(offRouteText(off("landmark(1,park)")[0]),
            "the park was expected between junctions 3 and 4 but is reported at junction 1");
  EXPECT_TRUE(off("landmark(1,church)").empty());  // not described: nothing expected of it
  EXPECT_TRUE(off("sensed(4,roundabout)").empty());
  EXPECT_TRUE(off("landmark(99999999999999,bank)").empty());  // not a junction number
  EXPECT_TRUE(off("landmark(x,bank)").empty());
}

TEST(Drive, AnImpossibleReportIsSaidPlainlyWithTheConflictingFacts) {
  auto loaded = load({"ID0.dl"}, 2);
  ASSERT_TRUE(loaded->problem);
  auto updates = driveThrough(*loaded, "drive-impossible.jsonl");
  ASSERT_EQ(updates.size(), 3u);
  EXPECT_FALSE(updates[1].impossible);
  ASSERT_TRUE(updates[2].impossible);
  EXPECT_EQ(updates[2].plans.answer_sets, 0u);
  std::vector<std::string> texts;
  for (const auto& entry : updates[2].conflict) texts.push_back(entry.text);
  ASSERT_EQ(texts.size(), 2u) << updates[2].message;
  EXPECT_EQ(texts[0], "{\"step\": 2, \"blocked\": \"right\"}");
  EXPECT_EQ(texts[1], ":- not cross_right(2).");
  EXPECT_NE(updates[2].message.find("cannot be followed"), std::string::npos);
  EXPECT_EQ(driveUpdateToJson(updates[2])["impossible"], true);
}

TEST(Drive, IncrementalAndFromScratchAgree) {
  for (const char* events : {"drive-roundabout.jsonl", "drive-detour.jsonl", "drive-impossible.jsonl"}) {
    SCOPED_TRACE(events);
    auto a = load({"ID0.dl"}, 2);
    auto b = load({"ID0.dl"}, 2);
    ASSERT_TRUE(a->problem && b->problem);
    auto incremental = driveThrough(*a, events, true);
    auto scratch = driveThrough(*b, events, false);
    ASSERT_EQ(incremental.size(), scratch.size());
    for (std::size_t i = 0; i < incremental.size(); ++i) {
      EXPECT_EQ(incremental[i].plans.answer_sets, scratch[i].plans.answer_sets);
      EXPECT_EQ(incremental[i].plans.plans, scratch[i].plans.plans);
      EXPECT_EQ(incremental[i].impossible, scratch[i].impossible);
    }
  }
}

TEST(Drive, AnUnknownLandmarkRegroundsAndSaysSo) {
  auto loaded = load({"ID0.dl"}, 2);
  ASSERT_TRUE(loaded->problem);
  DriveSession session(*loaded->problem, loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(session.start());
  auto update = session.apply({{"landmark(1,bakery)", {}}});
  EXPECT_TRUE(update.regrounded);
  ASSERT_FALSE(update.plans.plans.empty());
  EXPECT_EQ(update.plans.plans[0].steps[0].landmarks, std::vector<std::string>{"bakery"});
}

TEST(SensorExternals, DeclaresEverySensorInputOverTheHorizon) {
  SensorExternals externals = sensorExternals(2, {"bus_stop"});
  EXPECT_NE(externals.text.find("#external hv_in(sensed(2,roundabout))."), std::string::npos);
  EXPECT_NE(externals.text.find("#external hv_in(blocked(1,straight))."), std::string::npos);
  EXPECT_NE(externals.text.find("#external hv_in(landmark(2,bus_stop))."), std::string::npos);
  EXPECT_NE(externals.text.find("blocked(V0,V1) :- hv_in(blocked(V0,V1))."), std::string::npos);
  EXPECT_TRUE(externals.facts.count("no_turn(1,back)"));
  EXPECT_FALSE(externals.facts.count("step(1)"));
  EXPECT_FALSE(externals.facts.count("sensed(3,roundabout)"));
}

}  // namespace
}  // namespace humanav::planner
