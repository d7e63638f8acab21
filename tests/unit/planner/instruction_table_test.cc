// The built-in instruction compiler's table (tests/data/instructions.tsv): every phrasing compiles to
// its expected sequence, its constraints (emitted for DLV and for clingo, parsed back as such) are
// verified correct for that sequence through the solver, and `describe` reads them back to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "PlannerTestSupport.h"
#include "backend/ManeuverLowering.h"
#include "frontend/nl/Instruction.h"
#include "kb/Scenario.h"
#include "planner/Describe.h"
#include "planner/Plan.h"
#include "planner/Planner.h"
#include "planner/Verify.h"
#include "tests/unit/TestFiles.h"

namespace humanav::planner {
namespace {

struct Row {
  std::size_t line = 0;
  std::string instruction, expected, scenario;
};

std::vector<Row> table() {
  std::vector<Row> rows;
  for (const auto& tsv :
       test_support::tsvRows(std::filesystem::path(HUMANAV_SOURCE_DIR) / "tests" / "data" / "instructions.tsv")) {
    Row row;
    row.line = tsv.line;
    row.instruction = tsv.field(0);
    row.expected = tsv.field(1);
    row.scenario = tsv.field(2);
    rows.push_back(row);
  }
  return rows;
}

// "exit N" as the direction it leads to in right-hand traffic; U-turns need no kind.
std::string normalised(const std::string& maneuvers) {
  auto sequence = ir::parseManeuverList(maneuvers);
  if (!sequence) return "unparsable: " + maneuvers;
  for (auto& step : sequence->steps) {
    if (step.action == ir::Action::Exit) {
      static const ir::Action by_exit[] = {ir::Action::Any, ir::Action::Right, ir::Action::Straight, ir::Action::Left,
                                           ir::Action::UTurn};
      step.action = by_exit[*step.exit];
      step.exit.reset();
    }
    if (step.action == ir::Action::UTurn) step.junction = ir::JunctionKind::Unknown;
  }
  return ir::formatManeuverSequence(*sequence);
}

struct Workspace {
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  CollectingDiagnosticConsumer collected;
  std::vector<SensorFact> scenario;
  std::map<std::string, int> landmarks;
  frontend::FeatureJunctions features;  // "the second roundabout" counts the junctions reported roundabouts
  std::map<int, ir::JunctionKind> kinds;
  Workspace() { diagnostics.addConsumer(&collected); }
  std::string messages() {
    diagnostics.flush();
    std::string out;
    for (const auto& d : collected.diagnostics) out += d.message + "\n";
    return out;
  }
};

void readScenario(Workspace& setup, const std::string& joined, int horizon) {
  std::string lines;
  std::size_t start = 0;
  while (start <= joined.size() && !joined.empty()) {
    std::size_t bar = joined.find(" | ", start);
    lines += joined.substr(start, bar == std::string::npos ? std::string::npos : bar - start) + "\n";
    if (bar == std::string::npos) break;
    start = bar + 3;
  }
  FileId file = setup.sources.addBuffer("scenario.jsonl", lines, Origin::Scenario);
  kb::ScenarioOptions options;
  options.horizon = horizon;
  options.format = kb::ScenarioFormat::JsonLines;
  kb::Scenario scenario = kb::loadScenario(file, setup.sources, setup.diagnostics, options);
  for (const auto& fact : scenario.facts) {
    setup.scenario.push_back({fact.text(), fact.statement.range});
    auto atom = splitAtom(fact.text());
    if (atom && atom->predicate == "landmark") setup.landmarks.emplace(atom->args[1], *fact.step());
    if (atom && atom->predicate == "feature")
      if (auto feature = ir::parseFeature(atom->args[1])) setup.features[*feature].push_back(*fact.step());
    if (atom && atom->predicate == "sensed")
      if (auto kind = ir::parseJunctionKind(atom->args[1])) {
        setup.kinds[*fact.step()] = *kind;
        if (*kind == ir::JunctionKind::Roundabout) setup.features[ir::Feature::Roundabout].push_back(*fact.step());
      }
  }
  for (auto& [feature, at] : setup.features) std::sort(at.begin(), at.end());
}

std::optional<Problem> problemFor(Workspace& setup, const std::string& constraints, Dialect dialect, int horizon) {
  ProblemOptions options;
  options.horizon = horizon;
  options.constraints_dialect = dialect;
  options.constraint_files.push_back(
      setup.sources.addBuffer(dialect == Dialect::Dlv ? "constraints.dl" : "constraints.lp", constraints));
  options.scenario = setup.scenario;
  return Problem::load(options, setup.sources, setup.diagnostics);
}

TEST(InstructionTable, HasEnoughPhrasings) { EXPECT_GE(table().size(), 120u); }

TEST(InstructionTable, EveryPhrasingCompilesVerifiesAndReadsBack) {
  for (const Row& row : table()) {
    SCOPED_TRACE("instructions.tsv:" + std::to_string(row.line) + ": " + row.instruction);
    Workspace setup;
    auto expected = ir::parseManeuverList(row.expected);
    ASSERT_TRUE(expected) << "bad expectation " << row.expected;
    int horizon = static_cast<int>(expected->steps.size());
    if (!row.scenario.empty()) readScenario(setup, row.scenario, horizon);
    FileId file = setup.sources.addBuffer("<instruction>", row.instruction);
    auto compiled = frontend::compileInstruction(file, setup.sources, setup.diagnostics);
    ASSERT_TRUE(compiled) << setup.messages();
    std::string error;
    auto placed = frontend::resolveLandmarks(*compiled, setup.landmarks, &error, setup.features, setup.kinds);
    ASSERT_TRUE(placed) << error;
    EXPECT_EQ(ir::formatManeuverSequence(*placed), row.expected);

    for (Dialect dialect : {Dialect::Dlv, Dialect::Clingo}) {
      SCOPED_TRACE(dialect == Dialect::Dlv ? "dlv" : "clingo");
      backend::EmitResult emitted = backend::emitManeuvers(*compiled, dialect, setup.diagnostics);
      ASSERT_TRUE(emitted.ok) << setup.messages();
      auto problem = problemFor(setup, emitted.text, dialect, horizon);
      ASSERT_TRUE(problem) << setup.messages() << emitted.text;
      auto verdict = verify(*problem, *expected, setup.sources, setup.diagnostics);
      ASSERT_TRUE(verdict) << setup.messages();
      // "The second roundabout" counts the junctions that are roundabouts: a count over junction kinds
      // the scenario leaves open after it, which verify's route bound does not cover. It must still be
      // correct on every route checked and every report (no witness), and is said not proven beyond.
      bool counts_roundabouts =
          std::any_of(compiled->steps.begin(), compiled->steps.end(), [](const ir::ManeuverStep& step) {
            return step.anchor == ir::AnchorKind::Feature && step.feature == ir::Feature::Roundabout;
          });
      if (counts_roundabouts) {
        EXPECT_TRUE(verdict->verdict == Verdict::Correct ||
                    (verdict->verdict == Verdict::NotProven && !verdict->counterexample && !verdict->missing))
            << verifyResultToText(*verdict);
      } else {
        EXPECT_EQ(verdict->verdict, Verdict::Correct) << verifyResultToText(*verdict) << "\n" << emitted.text;
        EXPECT_FALSE(verdict->scope.to) << "the bound covers every longer route: " << verdict->scope.not_proven;
      }
      // The oracle: the symbolic check narrowed to the enumerating check's scope (this horizon, the
      // scenario's reports only) gives the enumerating check's verdict.
      VerifyOptions narrowed;
      narrowed.exact_horizon = horizon;
      narrowed.vary_reports = false;
      auto symbolic = verify(*problem, *expected, setup.sources, setup.diagnostics, narrowed);
      auto enumerated = verifyByEnumeration(*problem, *expected, setup.sources, setup.diagnostics);
      ASSERT_TRUE(symbolic && enumerated) << setup.messages();
      EXPECT_EQ(symbolic->verdict, enumerated->verdict) << verifyResultToText(*enumerated);
      if (dialect == Dialect::Dlv || counts_roundabouts) continue;  // describe reads counted features, not kinds
      auto described = describe(*problem, setup.sources, setup.diagnostics);
      ASSERT_TRUE(described);
      ASSERT_TRUE(described->maneuvers) << described->reading << "\n" << emitted.text;
      EXPECT_FALSE(described->ambiguous);
      // A kind that the scenario reports needs no constraint, so the reading leaves it out.
      std::string want = normalised(row.expected);
      if (row.scenario.find("\"junction\"") != std::string::npos) {
        for (const char* kind : {"intersection:", "roundabout:"})
          for (std::size_t at; (at = want.find(kind)) != std::string::npos;) want.erase(at, std::string(kind).size());
      }
      // A reading by the landmark the constraints name ("turn left at the gas station") is placed by
      // the scenario to the same junctions.
      std::optional<ir::ManeuverSequence> reading = described->maneuvers;
      if (described->anchored) reading = frontend::resolveLandmarks(*reading, setup.landmarks, &error);
      ASSERT_TRUE(reading) << described->reading << ": " << error;
      EXPECT_EQ(normalised(ir::formatManeuverSequence(*reading)), want) << described->reading;
      // The reading in words compiles back to the same sequence (readings without landmarks, and
      // those by a landmark the constraints name).
      if (described->anchored ||
          (frontend::anchorLandmark(*compiled).empty() && row.expected.find('@') == std::string::npos)) {
        FileId words = setup.sources.addBuffer("<reading>", described->reading);
        auto again = frontend::compileInstruction(words, setup.sources, setup.diagnostics);
        ASSERT_TRUE(again) << described->reading << "\n" << setup.messages();
        EXPECT_EQ(ir::formatManeuverSequence(*again), ir::formatManeuverSequence(*described->maneuvers))
            << described->reading;
      }
    }
  }
}

// A longer horizon leaves the junctions after the instruction free, and describe still finds it.
TEST(InstructionTable, DescribeDropsTheFreeJunctionsAfterTheInstruction) {
  Workspace setup;
  FileId file = setup.sources.addBuffer("<instruction>", "turn left at the next junction, then go straight");
  auto compiled = frontend::compileInstruction(file, setup.sources, setup.diagnostics);
  ASSERT_TRUE(compiled);
  auto problem =
      problemFor(setup, backend::emitManeuvers(*compiled, Dialect::Clingo, setup.diagnostics).text, Dialect::Clingo, 4);
  ASSERT_TRUE(problem);
  auto described = describe(*problem, setup.sources, setup.diagnostics);
  ASSERT_TRUE(described && described->maneuvers);
  EXPECT_EQ(ir::formatManeuverSequence(*described->maneuvers), "left,straight");
  EXPECT_EQ(described->reading, "turn left at the first junction, then go straight");
}

// The paper's deliberately wrong constraint sets are not given a reading they do not have.
TEST(Describe, ThePapersWrongConstraintsAreReportedAsTheyAre) {
  {
    auto loaded = testing::load({"ID1.dl"}, 3);
    ASSERT_TRUE(loaded->problem);
    auto d = describe(*loaded->problem, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(d && d->maneuvers);
    EXPECT_EQ(ir::formatManeuverSequence(*d->maneuvers), "left,straight,right");
    EXPECT_EQ(d->answer_sets, 8u);
    // Listing 1 means left,straight,right on three junctions only: describe does not claim it
    // proven where verify finds it wrong on four (issue 15: describe and verify disagreed).
    EXPECT_FALSE(d->proven) << d->reading;
    EXPECT_NE(d->reading.find("not proven"), std::string::npos) << d->reading;
    EXPECT_NE(d->not_proven.find("4 junctions"), std::string::npos) << d->not_proven;
  }
  {
    auto loaded = testing::load({"ID1-no-exactly-once.dl"}, 3);
    ASSERT_TRUE(loaded->problem);
    auto d = describe(*loaded->problem, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->ambiguous);
    EXPECT_FALSE(d->maneuvers);
    EXPECT_GT(d->readings, 1u);
  }
  {
    auto loaded = testing::load({"ID1-only-intersections.dl"}, 3);
    ASSERT_TRUE(loaded->problem);
    auto d = describe(*loaded->problem, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(d && d->maneuvers);
    EXPECT_EQ(ir::formatManeuverSequence(*d->maneuvers), "intersection:left,intersection:straight,intersection:right");
  }
  {
    auto loaded = testing::load({"ID0-contradiction.dl"}, 2);
    ASSERT_TRUE(loaded->problem);
    auto d = describe(*loaded->problem, loaded->sources, loaded->diagnostics);
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->inconsistent);
    EXPECT_FALSE(d->maneuvers);
  }
}

// -n below the number of answer sets: the plans seen all follow one sequence, but the unseen ones
// may not, so no reading is claimed (the CLI exits 1).
TEST(Describe, AnEnumerationCutShortClaimsNoReading) {
  auto loaded = testing::load({"ID1.dl"}, 3);
  ASSERT_TRUE(loaded->problem);
  DescribeOptions options;
  options.model_limit = 1;
  auto d = describe(*loaded->problem, loaded->sources, loaded->diagnostics, options);
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->exhausted);
  EXPECT_FALSE(d->maneuvers) << d->reading;
  EXPECT_NE(d->reading.find("raise -n"), std::string::npos) << d->reading;
  options.model_limit = 100;  // all 8 of them: proven again
  auto all = describe(*loaded->problem, loaded->sources, loaded->diagnostics, options);
  ASSERT_TRUE(all && all->maneuvers);
  EXPECT_EQ(ir::formatManeuverSequence(*all->maneuvers), "left,straight,right");
}

// The compiled constraints count the same answer sets as the paper's own constraints, and the
// clingo binary agrees on the text the embedded solver gets.
TEST(InstructionTable, ThePapersInstructionsMatchThePapersConstraints) {
  struct Case {
    const char* text;
    const char* file;
    int horizon;
    std::size_t answer_sets;
  };
  const Case cases[] = {{"Go straight at the first junction, then turn right.", "ID0.dl", 2, 4},
                        {"Turn left at the next junction, then go straight, then turn right.", "ID1.dl", 3, 8},
                        {"Turn right after the first junction", "ID2.dl", 2, 4}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    Workspace setup;
    FileId file = setup.sources.addBuffer("<instruction>", c.text);
    auto compiled = frontend::compileInstruction(file, setup.sources, setup.diagnostics);
    ASSERT_TRUE(compiled);
    auto problem = problemFor(setup, backend::emitManeuvers(*compiled, Dialect::Dlv, setup.diagnostics).text,
                              Dialect::Dlv, c.horizon);
    ASSERT_TRUE(problem);
    auto ours = plan(*problem, setup.diagnostics);
    auto paper = testing::load({c.file}, c.horizon);
    ASSERT_TRUE(paper->problem);
    auto theirs = plan(*paper->problem, paper->diagnostics);
    ASSERT_TRUE(ours && theirs);
    EXPECT_EQ(ours->answer_sets, c.answer_sets);
    EXPECT_EQ(ours->plans, theirs->plans);
    if (!std::filesystem::exists("/usr/bin/clingo")) continue;
    std::string text = problem->baseText();
    for (const auto& constraint : problem->constraints()) text += constraint.clingo + "\n";
    auto path = std::filesystem::temp_directory_path() / ("humanav_instruction_" + std::string(c.file) + ".lp");
    {
      std::ofstream out(path);
      out << text;
    }
    std::string output = testing::runCommand("/usr/bin/clingo 0 -q " + path.string() + " 2>&1");
    std::filesystem::remove(path);
    EXPECT_NE(output.find("Models       : " + std::to_string(c.answer_sets) + "\n"), std::string::npos) << output;
  }
}

}  // namespace
}  // namespace humanav::planner
