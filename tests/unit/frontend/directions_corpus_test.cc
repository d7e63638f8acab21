// The development corpus tests/data/directions.tsv: directions written the way people give them.
// Every line is read, placed with its scenario (where the lights and landmarks are) and scored: read
// right, read wrong (a different route or stop, or a reading where a careful passenger would ask
// back) or refused (with its reason). docs/instructions.md reports the shares this test prints.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "frontend/nl/Instruction.h"
#include "tests/unit/TestFiles.h"

namespace humanav::frontend {
namespace {

struct Row {
  std::size_t line = 0;
  std::string text, expected, stop, scenario, note;
};

std::vector<Row> corpus() {
  std::vector<Row> rows;
  for (const auto& tsv :
       test_support::tsvRows(std::filesystem::path(HUMANAV_SOURCE_DIR) / "tests" / "data" / "directions.tsv")) {
    Row row;
    row.line = tsv.line;
    row.text = tsv.field(0);
    row.expected = tsv.field(1);
    row.stop = tsv.field(2);
    row.scenario = tsv.field(3);
    row.note = tsv.field(4);
    rows.push_back(row);
  }
  return rows;
}

std::string trim(std::string s) {
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// "traffic_light:1,3 | bank:4": features and landmarks by junction.
// Roundabouts listed: every other junction of the route is an intersection.
void readScenario(const std::string& text, std::map<std::string, int>& landmarks, FeatureJunctions& features,
                  std::map<int, ir::JunctionKind>& kinds) {
  bool roundabouts = text.find("roundabout:") != std::string::npos;
  if (roundabouts)
    for (int j = 1; j <= 12; ++j) kinds[j] = ir::JunctionKind::Intersection;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, '|')) {
    part = trim(part);
    if (part.empty()) continue;
    std::string name = part.substr(0, part.find(':'));
    std::stringstream junctions(part.substr(part.find(':') + 1));
    std::string j;
    while (std::getline(junctions, j, ',')) {
      int junction = std::stoi(j);
      if (name == "roundabout") {
        kinds[junction] = ir::JunctionKind::Roundabout;
        features[ir::Feature::Roundabout].push_back(junction);
      } else if (auto feature = ir::parseFeature(name)) {
        features[*feature].push_back(junction);
      } else if (!landmarks.count(name))
        landmarks[name] = junction;
    }
  }
}

// The turns: exit N as the direction it leads to (right-hand traffic), kinds left out; a trailing
// "any" (the junction where the car stops) is not a turn.
std::string turns(const ir::ManeuverSequence& sequence) {
  std::string out;
  std::vector<std::string> steps;
  for (const auto& step : sequence.steps) {
    ir::Action action = step.action;
    if (action == ir::Action::Exit) {
      static const ir::Action by_exit[] = {ir::Action::Any, ir::Action::Right, ir::Action::Straight, ir::Action::Left,
                                           ir::Action::UTurn};
      action = by_exit[std::min(4, step.exit.value_or(0))];
    }
    steps.emplace_back(ir::actionName(action));
  }
  while (!steps.empty() && steps.back() == "any") steps.pop_back();
  for (std::size_t i = 0; i < steps.size(); ++i) out += (i ? "," : "") + steps[i];
  return out;
}

std::string expectedTurns(const std::string& expected) {
  auto sequence = ir::parseManeuverList(expected);
  return sequence ? turns(*sequence) : "unparsable: " + expected;
}

enum class Score { Right, Wrong, Refused };

struct Scored {
  Score score = Score::Right;
  std::string reading;  // the turns and stop read, or the reason of the refusal
};

Scored score(const Row& row) {
  SourceManager sources;
  DiagnosticEngine engine(sources);
  CollectingDiagnosticConsumer collected;
  engine.addConsumer(&collected);
  FileId file = sources.addBuffer("<instruction>", row.text);
  ReadingReport report;
  auto read = readInstruction(file, sources, engine, report);
  engine.flush();
  bool expect_refusal = row.expected == "refuse";
  if (!read) {
    std::string reason = collected.diagnostics.empty() ? "" : collected.diagnostics.front().message;
    return {expect_refusal ? Score::Right : Score::Refused, reason};
  }
  std::map<std::string, int> landmarks;
  FeatureJunctions features;
  std::map<int, ir::JunctionKind> kinds;
  readScenario(row.scenario, landmarks, features, kinds);
  std::string error;
  auto placed = resolveLandmarks(*read, landmarks, &error, features, kinds);
  if (!placed) return {expect_refusal ? Score::Right : Score::Refused, "not placed: " + error};
  std::string stop = read->stop.said ? (read->stop.landmark.empty() ? "stop" : "stop@" + read->stop.landmark) : "-";
  std::string reading = turns(*placed) + " " + stop;
  if (expect_refusal) return {Score::Wrong, reading};
  bool stop_right = row.stop == stop || (row.stop.rfind("stop", 0) == 0 && stop == "stop" && row.stop == "stop");
  return {turns(*placed) == expectedTurns(row.expected) && stop_right ? Score::Right : Score::Wrong, reading};
}

TEST(DirectionsCorpus, HoldsAtLeast250Directions) { EXPECT_GE(corpus().size(), 250u); }

TEST(DirectionsCorpus, EveryExpectationIsWellFormed) {
  for (const Row& row : corpus()) {
    SCOPED_TRACE("directions.tsv:" + std::to_string(row.line));
    if (row.expected == "refuse") {
      EXPECT_FALSE(row.note.empty()) << "a refusal without its reason";
      continue;
    }
    EXPECT_TRUE(ir::parseManeuverList(row.expected)) << row.expected;
    EXPECT_TRUE(row.stop == "-" || row.stop == "stop" || row.stop.rfind("stop@", 0) == 0) << row.stop;
  }
}

// Wrong readings under 2 %; every refusal says why. The shares go to docs/instructions.md.
TEST(DirectionsCorpus, ReadsRightOrRefusesWithAReason) {
  std::size_t right = 0, wrong = 0, refused = 0;
  auto rows = corpus();
  for (const Row& row : rows) {
    Scored s = score(row);
    switch (s.score) {
      case Score::Right: ++right; break;
      case Score::Wrong:
        ++wrong;
        std::cout << "directions.tsv:" << row.line << ": read wrong: " << row.text << "\n    expected " << row.expected
                  << " " << row.stop << ", read " << s.reading << "\n";
        break;
      case Score::Refused:
        ++refused;
        EXPECT_FALSE(s.reading.empty()) << "directions.tsv:" << row.line << ": refused without a reason";
        std::cout << "directions.tsv:" << row.line << ": refused: " << row.text << "\n    " << s.reading << "\n";
        break;
    }
  }
  double total = static_cast<double>(rows.size());
  std::cout << "directions corpus: " << rows.size() << " directions, read right " << right << " ("
            << 100.0 * right / total << " %), read wrong " << wrong << " (" << 100.0 * wrong / total << " %), refused "
            << refused << " (" << 100.0 * refused / total << " %)\n";
  // The share is what the issue bounds (the wrong readings are listed above).
  EXPECT_LT(static_cast<double>(wrong), 0.02 * total);
}

}  // namespace
}  // namespace humanav::frontend

namespace humanav::frontend {
namespace {

// As an attacker: the corpus's words shuffled, cut and repeated (a fixed seed) never crash or hang
// the reader, and every instruction it does not read has a diagnostic saying why.
TEST(DirectionsCorpus, ShuffledWordsAreReadOrRefusedWithADiagnostic) {
  std::vector<std::string> words;
  for (const Row& row : corpus()) {
    std::stringstream in(row.text);
    std::string w;
    while (in >> w) words.push_back(w);
  }
  ASSERT_FALSE(words.empty());
  std::uint64_t state = 17;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::size_t>(state >> 33);
  };
  for (int i = 0; i < 3000; ++i) {
    std::string text;
    std::size_t length = 1 + next() % 24;
    for (std::size_t k = 0; k < length; ++k) text += (k ? " " : "") + words[next() % words.size()];
    SourceManager sources;
    DiagnosticEngine engine(sources);
    CollectingDiagnosticConsumer collected;
    engine.addConsumer(&collected);
    FileId file = sources.addBuffer("<instruction>", text);
    ReadingReport report;
    auto read = readInstruction(file, sources, engine, report);
    engine.flush();
    if (!read) {
      EXPECT_FALSE(collected.diagnostics.empty()) << text;
    } else {
      EXPECT_FALSE(read->steps.empty()) << text;
    }
  }
}

}  // namespace
}  // namespace humanav::frontend
