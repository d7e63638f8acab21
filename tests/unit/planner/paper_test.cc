// The paper's experiments (examples/paper/expected.json): plan counts, verdicts and counterexamples,
// with the clingo binary as an independent oracle for the counts.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "PlannerTestSupport.h"
#include "planner/Planner.h"
#include "planner/Verify.h"

namespace humanav::planner {
namespace {

using testing::load;

nlohmann::json manifest() { return nlohmann::json::parse(testing::readText(testing::paperDir() / "expected.json")); }

std::vector<std::string> scenarioOf(const nlohmann::json& experiment) {
  if (experiment.contains("scenario")) return {experiment["scenario"].get<std::string>()};
  return {};
}

TEST(PaperExperiments, PlansAndVerdictsMatchTheExpectedResults) {
  const nlohmann::json experiments = manifest()["experiments"];
  ASSERT_EQ(experiments.size(), 8u);
  for (const auto& experiment : experiments) {
    std::string id = experiment["id"];
    SCOPED_TRACE(id);
    int horizon = experiment["horizon"];
    auto loaded = load({experiment["constraints"]}, horizon, scenarioOf(experiment));
    ASSERT_TRUE(loaded->problem) << loaded->messages();
    auto result = plan(*loaded->problem, loaded->diagnostics);
    ASSERT_TRUE(result) << loaded->messages();
    EXPECT_EQ(result->answer_sets, experiment["answer_sets"].get<std::size_t>());
    if (experiment.contains("detour")) {
      for (const auto& p : result->plans) EXPECT_EQ(p.detour, experiment["detour"].get<bool>());
    }

    auto expected = ir::parseManeuverList(experiment["expect"].get<std::string>());
    ASSERT_TRUE(expected);
    // The enumerating check of the one horizon, and the symbolic one narrowed to the same scope.
    auto verdict = verifyByEnumeration(*loaded->problem, *expected, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(verdict) << loaded->messages();
    EXPECT_EQ(verdictName(verdict->verdict), experiment["verdict_at_horizon"].get<std::string>()) << verdict->summary;
    EXPECT_EQ(verdict->answer_sets, experiment["answer_sets"].get<std::size_t>());
    VerifyOptions narrowed;
    narrowed.exact_horizon = horizon;
    narrowed.vary_reports = false;
    auto symbolic = verify(*loaded->problem, *expected, loaded->sources, loaded->diagnostics, narrowed);
    ASSERT_TRUE(symbolic) << loaded->messages();
    EXPECT_EQ(verdictName(symbolic->verdict), experiment["verdict_at_horizon"].get<std::string>()) << symbolic->summary;
    // verify's default: every route from the sequence's length on, every sensor report.
    auto every = verify(*loaded->problem, *expected, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(every) << loaded->messages();
    EXPECT_EQ(verdictName(every->verdict), experiment["verdict"].get<std::string>()) << verifyResultToText(*every);
    if (experiment.contains("witness_route")) {
      const Witness* witness = every->counterexample_witness ? &*every->counterexample_witness
                               : every->missing_witness      ? &*every->missing_witness
                                                             : nullptr;
      ASSERT_NE(witness, nullptr);
      EXPECT_EQ(witness->plan.steps.size(), experiment["witness_route"].get<std::size_t>());
    }
    if (experiment.contains("conflict_lines")) {
      std::vector<std::uint32_t> lines;
      for (const auto& entry : verdict->conflict) {
        EXPECT_NE(entry.file.find(experiment["constraints"].get<std::string>()), std::string::npos) << entry.file;
        lines.push_back(entry.line);
      }
      EXPECT_EQ(lines, experiment["conflict_lines"].get<std::vector<std::uint32_t>>());
    }
  }
}

TEST(PaperExperiments, Listing1GivesTheEightCasesOfThePaper) {
  auto loaded = load({"ID1.dl"}, 3);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto result = plan(*loaded->problem, loaded->diagnostics);
  ASSERT_TRUE(result);
  ASSERT_EQ(result->answer_sets, 8u);
  ASSERT_EQ(result->plans.size(), 8u);
  std::set<std::vector<ir::JunctionKind>> kinds;
  const std::vector<ir::Action> sequence = {ir::Action::Left, ir::Action::Straight, ir::Action::Right};
  const std::vector<int> exits = {3, 2, 1};  // right-hand traffic: left = exit 3, straight = 2, right = 1
  for (const auto& p : result->plans) {
    std::vector<ir::JunctionKind> combination;
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(p.steps[i].maneuver, sequence[i]);
      if (p.steps[i].junction == ir::JunctionKind::Roundabout) {
        EXPECT_EQ(p.steps[i].exit, exits[i]);
      } else {
        EXPECT_FALSE(p.steps[i].exit);
      }
      combination.push_back(p.steps[i].junction);
    }
    kinds.insert(combination);
  }
  EXPECT_EQ(kinds.size(), 8u);  // every intersection/roundabout combination once
  // Sorted: intersections before roundabouts, step by step.
  EXPECT_EQ(planToText(result->plans.front()), "1 intersection: left, 2 intersection: straight, 3 intersection: right");
  EXPECT_EQ(planToText(result->plans.back()),
            "1 roundabout: left (exit 3), 2 roundabout: straight (exit 2), 3 roundabout: right (exit 1)");
}

TEST(PaperExperiments, TheKnowledgeBaseAloneHasSevenToTheHorizonAnswerSets) {
  auto loaded = load({}, 3);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto result = plan(*loaded->problem, loaded->diagnostics);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->answer_sets, 343u);  // 3 maneuvers at an intersection + 4 at a roundabout, per junction
}

TEST(PaperExperiments, LeftHandTrafficMirrorsTheExits) {
  auto loaded = std::make_unique<testing::Loaded>();
  ProblemOptions options;
  options.horizon = 3;
  options.traffic = Traffic::Left;
  auto path = testing::paperDir() / "ID1.dl";
  options.constraint_files.push_back(loaded->sources.addBuffer(path.string(), testing::readText(path)));
  loaded->problem = Problem::load(options, loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(loaded->problem);
  auto result = plan(*loaded->problem, loaded->diagnostics);
  ASSERT_TRUE(result);
  ASSERT_EQ(result->plans.size(), 8u);
  EXPECT_EQ(planToText(result->plans.back()),
            "1 roundabout: left (exit 1), 2 roundabout: straight (exit 2), 3 roundabout: right (exit 3)");
}

// The clingo binary, on the very text the planner hands the embedded solver, counts the same.
TEST(PaperExperiments, TheClingoBinaryAgreesOnTheCounts) {
  if (!std::filesystem::exists("/usr/bin/clingo")) GTEST_SKIP() << "/usr/bin/clingo is not installed";
  const nlohmann::json experiments = manifest()["experiments"];
  ASSERT_EQ(experiments.size(), 8u);
  for (const auto& experiment : experiments) {
    std::string id = experiment["id"];
    SCOPED_TRACE(id);
    auto loaded = load({experiment["constraints"]}, experiment["horizon"], scenarioOf(experiment));
    ASSERT_TRUE(loaded->problem) << loaded->messages();
    std::string text = loaded->problem->baseText();
    for (const auto& constraint : loaded->problem->constraints()) text += constraint.clingo + "\n";
    auto file = std::filesystem::temp_directory_path() / ("humanav_paper_" + id + ".lp");
    {
      std::ofstream out(file);
      out << text;
    }
    std::string output = testing::runCommand("/usr/bin/clingo 0 -q " + file.string() + " 2>&1");
    std::filesystem::remove(file);
    std::string models = "Models       : " + std::to_string(experiment["answer_sets"].get<std::size_t>());
    EXPECT_NE(output.find(models + "\n"), std::string::npos) << output;
  }
}

TEST(Verify, CounterexamplesShowWhatIsWrong) {
  auto expected = ir::parseManeuverList("left,straight,right");
  {
    auto loaded = load({"ID1-reversed.dl"}, 3);
    ASSERT_TRUE(loaded->problem);
    auto result = verify(*loaded->problem, *expected, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->verdict, Verdict::Wrong);
    ASSERT_TRUE(result->counterexample);
    EXPECT_TRUE(planFollows(*result->counterexample, *ir::parseManeuverList("right,straight,left")));
    ASSERT_TRUE(result->missing);
    EXPECT_TRUE(planFollows(*result->missing, *expected));
  }
  {
    auto loaded = load({"ID1-no-exactly-once.dl"}, 3);
    ASSERT_TRUE(loaded->problem);
    VerifyOptions three;
    three.exact_horizon = 3;
    auto result = verify(*loaded->problem, *expected, loaded->sources, loaded->diagnostics, three);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->verdict, Verdict::UnderConstrained);
    ASSERT_TRUE(result->counterexample);
    EXPECT_FALSE(planFollows(*result->counterexample, *expected));
    EXPECT_FALSE(result->missing);
    // On four junctions a straight after the right is excluded too: the default scope finds it.
    auto every = verify(*loaded->problem, *expected, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(every);
    EXPECT_EQ(every->verdict, Verdict::Wrong);
    ASSERT_TRUE(every->missing_witness);
    EXPECT_EQ(every->missing_witness->plan.steps.size(), 4u);
    EXPECT_TRUE(planFollows(every->missing_witness->plan, *expected));
    EXPECT_FALSE(every->missing_witness->violated.empty());
  }
  {
    auto loaded = load({"ID1-only-intersections.dl"}, 3);
    ASSERT_TRUE(loaded->problem);
    auto result = verify(*loaded->problem, *expected, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->verdict, Verdict::OverConstrained);
    ASSERT_TRUE(result->missing);
    bool has_roundabout = false;
    for (const auto& step : result->missing->steps) has_roundabout |= step.junction == ir::JunctionKind::Roundabout;
    EXPECT_TRUE(has_roundabout);
  }
  {
    auto loaded = load({"ID0-contradiction.dl"}, 2);
    ASSERT_TRUE(loaded->problem);
    auto result =
        verify(*loaded->problem, *ir::parseManeuverList("straight,right"), loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->verdict, Verdict::Inconsistent);
    ASSERT_EQ(result->conflict.size(), 2u);
    EXPECT_EQ(result->conflict[0].text, ":- not cross_straight(1).");
    EXPECT_EQ(result->conflict[1].text, ":- not cross_right(1).");
    auto json = verifyResultToJson(*result);
    EXPECT_EQ(json["verdict"], "inconsistent");
    EXPECT_TRUE(json["counterexample"].is_null());
    EXPECT_EQ(json["conflict"][0]["line"], 3);
  }
}

TEST(Verify, ReportsConflictingSensorFactsWhenTheScenarioItselfIsImpossible) {
  // A U-turn is demanded at junction 1, which a sensor reports as an intersection.
  auto loaded = std::make_unique<testing::Loaded>();
  ProblemOptions options;
  options.horizon = 1;
  options.constraint_files.push_back(loaded->sources.addBuffer("uturn.lp", ":- not u_turn(1).\n"));
  FileId scenario =
      loaded->sources.addBuffer("s.jsonl", "{\"step\": 1, \"junction\": \"intersection\"}\n", Origin::Scenario);
  for (const auto& fact : kb::loadScenario(scenario, loaded->sources, loaded->diagnostics).facts)
    options.scenario.push_back({fact.text(), fact.statement.range});
  loaded->problem = Problem::load(options, loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(loaded->problem);
  auto result = verify(*loaded->problem, *ir::parseManeuverList("u_turn"), loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->verdict, Verdict::Inconsistent);
  ASSERT_EQ(result->conflict.size(), 1u);
  EXPECT_EQ(result->conflict[0].file, "uturn.lp");
  EXPECT_FALSE(result->expected_possible);
}

TEST(Verify, AnLlmReplyIsVerifiedThroughItsCode) {
  std::string reply =
      "Here are the constraints for the instruction:\n\n```prolog\n"
      ":- not cross_straight(1).\n:- not cross_right(2).\n```\n\nThey make the car go straight, then right.\n";
  auto loaded = load({}, 2, {}, reply);
  ASSERT_TRUE(loaded->problem) << loaded->messages();
  auto result =
      verify(*loaded->problem, *ir::parseManeuverList("straight,right"), loaded->sources, loaded->diagnostics);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->verdict, Verdict::Correct) << result->summary;
  EXPECT_FALSE(result->scope.to) << "every longer route is covered";
}

}  // namespace
}  // namespace humanav::planner
