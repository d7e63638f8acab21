// Scenarios: JSON lines and ASP facts become knowledge-base input facts; bad input is diagnosed
// at its line:column; events can be fed one at a time.
#include "kb/Scenario.h"

#include <gtest/gtest.h>

#include <memory>

#include "KbTestSupport.h"
#include "ir/Verifier.h"

namespace humanav::kb {
namespace {

struct Loaded {
  SourceManager sources;
  std::unique_ptr<DiagnosticEngine> diagnostics = std::make_unique<DiagnosticEngine>(sources);
  Scenario scenario;

  std::vector<std::string> facts() const {
    std::vector<std::string> out;
    for (const ScenarioFact& fact : scenario.facts) out.push_back(fact.text());
    return out;
  }
  const Diagnostic& only() const {
    EXPECT_EQ(diagnostics->pending().size(), 1u);
    return diagnostics->pending().front();
  }
  std::string where(const SourceRange& range) const {
    PresumedLocation at = sources.presumedBegin(range);
    return std::string(at.file) + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
  }
  std::string spelled(const SourceRange& range) const { return std::string(sources.text(range)); }
};

std::unique_ptr<Loaded> load(std::string name, std::string text, int horizon = 3) {
  auto loaded = std::make_unique<Loaded>();
  FileId file = loaded->sources.addBuffer(std::move(name), std::move(text), Origin::Scenario);
  ScenarioOptions options;
  options.horizon = horizon;
  loaded->scenario = loadScenario(file, loaded->sources, *loaded->diagnostics, options);
  return loaded;
}

using Facts = std::vector<std::string>;

TEST(ScenarioJson, EveryFieldBecomesItsFact) {
  auto s = load("events.jsonl",
                "{\"step\": 2, \"junction\": \"roundabout\"}\n"
                "{\"step\": 1, \"blocked\": \"straight\"}\n"
                "\n"
                "{\"step\": 3, \"landmark\": \"gas_station\"}\n"
                "{\"step\": 2, \"no_turn\": \"left\"}\n"
                "{\"step\": 1, \"one_way_against\": \"right\", \"comment\": \"sign seen\"}\n"
                "{\"step\": 2, \"closed_exit\": 3}\n"
                "{\"traffic\": \"left\"}\n"
                "{\"step\": 3, \"landmark\": \"Bus stop\"}\n");
  EXPECT_TRUE(s->diagnostics->pending().empty());
  EXPECT_TRUE(s->scenario.ok);
  EXPECT_EQ(s->facts(),
            (Facts{"sensed(2,roundabout)", "blocked(1,straight)", "landmark(3,gas_station)", "no_turn(2,left)",
                   "one_way_against(1,right)", "closed_exit(2,3)", "traffic(left)", "landmark(3,bus_stop)"}));
  // Ranges: the report is its line, the value is the quoted word (for --explain carets).
  EXPECT_EQ(s->where(s->scenario.facts[2].statement.range), "events.jsonl:4:1");
  EXPECT_EQ(s->spelled(s->scenario.facts[2].value_range), "\"gas_station\"");
  EXPECT_EQ(s->scenario.facts[2].event, 3u);  // the blank line is not an event
  EXPECT_EQ(s->scenario.facts[0].step(), 2);
  EXPECT_EQ(s->scenario.facts[6].step(), std::nullopt);
  EXPECT_EQ(s->scenario.text().substr(0, 21), "sensed(2,roundabout).");
  ir::Program program = s->scenario.program();
  EXPECT_EQ(program.statements.size(), 8u);
  std::vector<std::string> problems = ir::verifyProgram(program, s->sources);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(ScenarioJson, SeveralReportsOnOneLine) {
  auto s = load("e.jsonl", "{\"step\": 2, \"junction\": \"roundabout\", \"landmark\": \"bus_stop\"}\n");
  EXPECT_EQ(s->facts(), (Facts{"sensed(2,roundabout)", "landmark(2,bus_stop)"}));
}

TEST(ScenarioJson, UnknownFieldSuggestsTheKnownOne) {
  auto s = load("e.jsonl", "{\"step\": 1, \"junction\": \"intersection\"}\n{\"step\": 2, \"blokced\": \"left\"}\n");
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioUnknownField);
  EXPECT_EQ(s->where(d.range), "e.jsonl:2:13");
  EXPECT_EQ(s->spelled(d.range), "\"blokced\"");
  ASSERT_EQ(d.fixits.size(), 1u);
  EXPECT_EQ(d.fixits[0].replacement, "\"blocked\"");
  EXPECT_FALSE(s->scenario.ok);
  EXPECT_EQ(s->facts(), (Facts{"sensed(1,intersection)"}));
}

TEST(ScenarioJson, BadJsonIsASyntaxErrorAtItsColumn) {
  auto s = load("e.jsonl", "{\"step\": 1, \"junction\": roundabout}\n");
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioSyntax);
  EXPECT_EQ(s->where(d.range), "e.jsonl:1:25");  // at the unquoted word
}

TEST(ScenarioJson, NotAnObjectOrNothingReportedOrNoStep) {
  EXPECT_EQ(load("e.jsonl", "[1, 2]\n")->only().diag, DiagId::ScenarioSyntax);
  EXPECT_EQ(load("e.jsonl", "{\"step\": 1}\n")->only().diag, DiagId::ScenarioSyntax);
  EXPECT_EQ(load("e.jsonl", "{\"junction\": \"roundabout\"}\n")->only().diag, DiagId::ScenarioSyntax);
  EXPECT_EQ(load("e.jsonl", "{\"step\": 1e999, \"junction\": \"roundabout\"}\n")->only().diag, DiagId::ScenarioSyntax);
  EXPECT_EQ(load("e.jsonl", "{\"step\": 1, \"junction\": \"roundabout\"\n")->only().diag, DiagId::ScenarioSyntax);
}

TEST(ScenarioJson, FarOffFieldNamesListTheKnownOnes) {
  auto s = load("e.jsonl", "{\"step\": 1, \"weather\": \"rain\"}\n");
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioUnknownField);
  EXPECT_TRUE(d.fixits.empty());
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].message.find("one_way_against"), std::string::npos);
}

TEST(ScenarioJson, StepOutsideTheHorizon) {
  auto s = load("e.jsonl", "{\"step\": 5, \"junction\": \"roundabout\"}\n", 3);
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioStepOutOfRange);
  EXPECT_EQ(s->spelled(d.range), "5");
  EXPECT_NE(d.message.find("1..3"), std::string::npos);
  EXPECT_EQ(load("e.jsonl", "{\"step\": 0, \"blocked\": \"left\"}\n", 0)->only().diag, DiagId::ScenarioStepOutOfRange);
  EXPECT_TRUE(load("e.jsonl", "{\"step\": 50, \"blocked\": \"left\"}\n", 0)->diagnostics->pending().empty());
  EXPECT_EQ(load("e.jsonl", "{\"step\": \"two\", \"blocked\": \"left\"}\n")->only().diag, DiagId::ScenarioBadValue);
}

TEST(ScenarioJson, ExitAFourExitRoundaboutDoesNotHave) {
  auto s = load("e.jsonl", "{\"step\": 2, \"closed_exit\": 5}\n");
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioBadExit);
  EXPECT_EQ(s->spelled(d.range), "5");
  EXPECT_EQ(load("e.jsonl", "{\"step\": 2, \"closed_exit\": 0}\n")->only().diag, DiagId::ScenarioBadExit);
}

TEST(ScenarioJson, BadValuesNameTheSortAndSuggest) {
  auto s = load("e.jsonl", "{\"step\": 1, \"junction\": \"Roundabout\"}\n");
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioBadValue);
  EXPECT_NE(d.message.find("junction_kind"), std::string::npos);
  ASSERT_EQ(d.fixits.size(), 1u);
  EXPECT_EQ(d.fixits[0].replacement, "\"roundabout\"");
  EXPECT_EQ(load("e.jsonl", "{\"step\": 1, \"blocked\": \"north\"}\n")->only().diag, DiagId::ScenarioBadValue);
  EXPECT_EQ(load("e.jsonl", "{\"step\": 1, \"junction\": \"unknown\"}\n")->only().diag, DiagId::ScenarioBadValue);
  EXPECT_EQ(load("e.jsonl", "{\"step\": 1, \"landmark\": 7}\n")->only().diag, DiagId::ScenarioBadValue);
  EXPECT_EQ(load("e.jsonl", "{\"traffic\": \"middle\"}\n")->only().diag, DiagId::ScenarioBadValue);
}

TEST(ScenarioJson, ContradictoryReportsAboutOneJunction) {
  auto s =
      load("e.jsonl", "{\"step\": 2, \"junction\": \"intersection\"}\n{\"step\": 2, \"junction\": \"roundabout\"}\n");
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioContradiction);
  EXPECT_EQ(s->where(d.range), "e.jsonl:2:1");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(s->where(d.notes[0].range), "e.jsonl:1:1");
  EXPECT_EQ(s->facts(), (Facts{"sensed(2,intersection)"}));  // the contradicting report is left out
  // A closed exit says "roundabout" too.
  EXPECT_EQ(load("e.jsonl", "{\"step\": 1, \"closed_exit\": 2}\n{\"step\": 1, \"junction\": \"intersection\"}\n")
                ->only()
                .diag,
            DiagId::ScenarioContradiction);
  EXPECT_EQ(load("e.jsonl", "{\"traffic\": \"left\"}\n{\"traffic\": \"right\"}\n")->only().diag,
            DiagId::ScenarioContradiction);
  // Different junctions, or the same report twice, are no contradiction.
  auto fine = load("e.jsonl",
                   "{\"step\": 1, \"junction\": \"intersection\"}\n{\"step\": 2, \"junction\": \"roundabout\"}\n"
                   "{\"step\": 1, \"junction\": \"intersection\"}\n");
  EXPECT_TRUE(fine->diagnostics->pending().empty());
  EXPECT_EQ(fine->facts(), (Facts{"sensed(1,intersection)", "sensed(2,roundabout)"}));
}

// A landmark is a name of the landmark sort, never a string pasted into the program.
TEST(ScenarioAsp, AStringIsNoLandmark) {
  auto s = load("scene.lp", "landmark(3,\"gas station\").\nlandmark(1,\"a\\\").sensed(1,roundabout).x(\\\"\").\n");
  EXPECT_TRUE(s->facts().empty());
  ASSERT_EQ(s->diagnostics->pending().size(), 2u);
  const Diagnostic& first = s->diagnostics->pending()[0];
  EXPECT_EQ(first.diag, DiagId::ScenarioBadValue);
  ASSERT_EQ(first.fixits.size(), 1u);
  EXPECT_EQ(first.fixits[0].replacement, "gas_station");
  EXPECT_TRUE(s->diagnostics->pending()[1].fixits.empty());
}

TEST(ScenarioJson, InjectionIsRefusedWhereItIsWritten) {
  auto s = load("e.jsonl", "{\"step\": 1, \"landmark\": \"a\\\").sensed(1,roundabout).x(\\\"\"}\n");
  EXPECT_TRUE(s->facts().empty());
  EXPECT_EQ(s->only().diag, DiagId::ScenarioBadValue);
  EXPECT_EQ(s->where(s->only().range), "e.jsonl:1:25");
}

TEST(ScenarioJson, DuplicateKeysAndDeepNestingAreErrors) {
  auto d = load("e.jsonl", "{\"step\": 1, \"junction\": \"roundabout\", \"junction\": \"intersection\"}\n");
  EXPECT_TRUE(d->facts().empty());
  EXPECT_EQ(d->only().diag, DiagId::ScenarioSyntax);
  EXPECT_NE(d->only().message.find("'junction' appears twice"), std::string::npos);
  auto deep = load("e.jsonl", std::string(100000, '[') + "\n");
  EXPECT_EQ(deep->only().diag, DiagId::LimitExceeded);
}

TEST(ScenarioAsp, FactsInDlvOrClingoSyntax) {
  auto s = load("scene.dl",
                "% what the camera saw\nsensed(2,roundabout).\nblocked(1, straight).\nlandmark(3,gas_station).\n");
  // Only the note that the file name chose DLV for text that every dialect reads (issue 7).
  for (const Diagnostic& d : s->diagnostics->pending()) EXPECT_EQ(d.diag, DiagId::DialectInferred) << d.message;
  EXPECT_EQ(s->facts(), (Facts{"sensed(2,roundabout)", "blocked(1,straight)", "landmark(3,gas_station)"}));
  EXPECT_EQ(s->where(s->scenario.facts[1].statement.range), "scene.dl:3:1");
  auto c = load("scene.lp", "sensed(1,intersection). closed_exit(2,4).\n");
  EXPECT_EQ(c->facts(), (Facts{"sensed(1,intersection)", "closed_exit(2,4)"}));
}

TEST(ScenarioAsp, UnknownPredicateSuggestsAnInput) {
  auto s = load("scene.lp", "sensd(1,roundabout).\n");
  const Diagnostic& d = s->only();
  EXPECT_EQ(d.diag, DiagId::ScenarioUnknownPredicate);
  EXPECT_EQ(s->where(d.range), "scene.lp:1:1");
  ASSERT_FALSE(d.notes.empty());
  EXPECT_NE(d.notes[0].message.find("sensed/2"), std::string::npos);
  // Derived predicates and horizon facts are not scenario input either.
  EXPECT_NE(load("scene.lp", "junction(1,roundabout).\n")->only().message.find("derived"), std::string::npos);
  EXPECT_NE(load("scene.lp", "step(4).\n")->only().message.find("horizon"), std::string::npos);
  EXPECT_EQ(load("scene.lp", "sensed(1).\n")->only().diag, DiagId::ScenarioUnknownPredicate);
}

TEST(ScenarioAsp, OnlyGroundFacts) {
  EXPECT_EQ(load("scene.lp", "sensed(1,roundabout) :- step(1).\n")->only().diag, DiagId::ScenarioNotAFact);
  EXPECT_EQ(load("scene.lp", ":- blocked(1,left).\n")->only().diag, DiagId::ScenarioNotAFact);
  EXPECT_EQ(load("scene.lp", "blocked(T,left).\n")->only().diag, DiagId::ScenarioNotAFact);
}

TEST(ScenarioAsp, SameChecksAsJson) {
  EXPECT_EQ(load("scene.lp", "sensed(4,roundabout).\n", 3)->only().diag, DiagId::ScenarioStepOutOfRange);
  EXPECT_EQ(load("scene.lp", "closed_exit(1,6).\n")->only().diag, DiagId::ScenarioBadExit);
  EXPECT_EQ(load("scene.lp", "blocked(1,up).\n")->only().diag, DiagId::ScenarioBadValue);
  EXPECT_EQ(load("scene.lp", "sensed(1,roundabout). sensed(1,intersection).\n")->only().diag,
            DiagId::ScenarioContradiction);
}

TEST(ScenarioFormatDetection, ByNameThenByContent) {
  EXPECT_EQ(detectScenarioFormat("a.jsonl", "sensed(1,roundabout)."), ScenarioFormat::JsonLines);
  EXPECT_EQ(detectScenarioFormat("a.dl", "{"), ScenarioFormat::Asp);
  EXPECT_EQ(detectScenarioFormat("-", "  {\"step\": 1}"), ScenarioFormat::JsonLines);
  EXPECT_EQ(detectScenarioFormat("-", "sensed(1,roundabout)."), ScenarioFormat::Asp);
}

TEST(ScenarioReader, EventsOneAtATimeKeepTheirStreamLines) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  ScenarioOptions options;
  options.horizon = 3;
  ScenarioReader reader(sources, diagnostics, options);
  auto first = reader.feedText("<events>", 1, "{\"step\": 1, \"junction\": \"intersection\"}");
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].text(), "sensed(1,intersection)");
  auto second = reader.feedText("<events>", 2, "blocked(2,straight).");
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].text(), "blocked(2,straight)");
  EXPECT_TRUE(reader.ok());
  // A later report contradicting an earlier event is caught and points at both stream lines.
  auto third = reader.feedText("<events>", 3, "{\"step\": 1, \"junction\": \"roundabout\"}");
  EXPECT_TRUE(third.empty());
  ASSERT_EQ(diagnostics.pending().size(), 1u);
  const Diagnostic& d = diagnostics.pending()[0];
  EXPECT_EQ(d.diag, DiagId::ScenarioContradiction);
  EXPECT_EQ(sources.presumedBegin(d.range).line, 3u);
  EXPECT_EQ(sources.presumedBegin(d.notes[0].range).line, 1u);
  EXPECT_EQ(reader.facts().size(), 2u);
  EXPECT_EQ(reader.events(), 3u);
  EXPECT_FALSE(reader.ok());
}

TEST(ScenarioFile, MissingFileIsAnIoError) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  EXPECT_FALSE(loadScenarioFile("/nonexistent/scene.jsonl", sources, diagnostics).has_value());
  ASSERT_EQ(diagnostics.pending().size(), 1u);
  EXPECT_EQ(diagnostics.pending()[0].diag, DiagId::IoError);
}

TEST(ScenarioFile, ExampleScenariosLoadCleanly) {
  for (const char* name : {"roundabout-ahead.jsonl", "detour.jsonl", "landmark.jsonl", "left-traffic.jsonl"}) {
    SourceManager sources;
    DiagnosticEngine diagnostics(sources);
    ScenarioOptions options;
    options.horizon = 3;
    auto scenario = loadScenarioFile(std::string(HUMANAV_SOURCE_DIR) + "/examples/scenarios/" + name, sources,
                                     diagnostics, options);
    ASSERT_TRUE(scenario.has_value()) << name;
    EXPECT_TRUE(scenario->ok) << name;
    EXPECT_FALSE(scenario->facts.empty()) << name;
  }
}

TEST(ScenarioWithKb, SensedFactsNarrowThePlans) {
  if (!test::clingoAvailable()) GTEST_SKIP() << test::kClingo << " is not installed";
  auto s = load("e.jsonl", "{\"step\": 1, \"junction\": \"roundabout\"}\n{\"step\": 1, \"blocked\": \"left\"}\n", 1);
  ASSERT_TRUE(s->scenario.ok);
  // A roundabout has 4 maneuvers; the blocked left leaves 3.
  test::Solution solution = test::solveKb(1, s->scenario.text());
  EXPECT_EQ(solution.answer_sets.size(), 3u);
  for (const test::AnswerSet& answer : solution.answer_sets) EXPECT_FALSE(answer.count("cross_left(1)"));
}

}  // namespace
}  // namespace humanav::kb
