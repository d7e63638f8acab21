// The knowledge base as a whole: the embedded handbook, its replacement by a user file, the
// horizon and traffic facts, and the answer-set counts the paper's experiments rely on.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>

#include "KbTestSupport.h"
#include "kb/KnowledgeBase.h"
#include "tests/unit/TestFiles.h"

namespace humanav::kb::test {
namespace {

using test_support::readFile;

// The paper's Listing 1 ("DLV constraints generated for Experiment ID1"), cut verbatim out of the
// paper source at run time; empty when the paper is not next to the repository.
std::string paperListing1() {
  std::string tex = readFile(std::string(HUMANAV_SOURCE_DIR) + "/../shared/paper/humanav-paper.tex");
  std::size_t caption = tex.find("caption={DLV constraints generated for Experiment ID1}");
  if (caption == std::string::npos) return {};
  std::size_t begin = tex.find('\n', caption);
  std::size_t end = tex.find("\\end{lstlisting}", begin);
  if (begin == std::string::npos || end == std::string::npos) return {};
  return tex.substr(begin + 1, end - begin - 1);
}

TEST(KnowledgeBase, EmbeddedHandbookIsTheSourceFile) {
  std::string source = readFile(std::string(HUMANAV_SOURCE_DIR) + "/kb/handbook.dl");
  ASSERT_FALSE(source.empty());
  EXPECT_EQ(handbookText(), source);
}

TEST(KnowledgeBase, HorizonFactsScaleWithTheHorizon) {
  EXPECT_EQ(horizonLayout(3).origin, 7);
  EXPECT_EQ(horizonLayout(3).maxint, 14);
  std::string facts = horizonFactsText(3);
  EXPECT_NE(facts.find("step(1..3)."), std::string::npos);
  EXPECT_NE(facts.find("#maxint = 14."), std::string::npos);
  EXPECT_NE(facts.find("start(7,7,n)."), std::string::npos);
  EXPECT_EQ(horizonFactsText(0).find("step("), std::string::npos);
}

TEST(KnowledgeBase, TrafficSide) {
  EXPECT_EQ(parseTrafficSide("left"), TrafficSide::Left);
  EXPECT_EQ(parseTrafficSide("right"), TrafficSide::Right);
  EXPECT_EQ(parseTrafficSide("middle"), std::nullopt);
  EXPECT_EQ(trafficSideName(TrafficSide::Left), "left");
  EXPECT_NE(trafficFactsText(TrafficSide::Left).find("traffic(left)."), std::string::npos);
  EXPECT_TRUE(trafficFactsText(TrafficSide::Right).empty());
}

TEST(KnowledgeBase, LoadsTheEmbeddedHandbookAndTheHorizonThroughTheFrontend) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<ir::Program> handbook = loadHandbook(sources, diagnostics);
  ASSERT_TRUE(handbook.has_value());
  EXPECT_EQ(sources.buffer(handbook->statements.front().range.file).name, kHandbookName);
  std::optional<ir::Program> horizon = horizonFacts(3, sources, diagnostics);
  ASSERT_TRUE(horizon.has_value());
  EXPECT_EQ(horizon->statements.size(), 3u);
  std::optional<ir::Program> traffic = trafficFacts(TrafficSide::Left, sources, diagnostics);
  ASSERT_TRUE(traffic.has_value());
  EXPECT_EQ(traffic->statements.size(), 1u);
  std::size_t before = handbook->statements.size();
  appendProgram(*handbook, std::move(*horizon));
  EXPECT_EQ(handbook->statements.size(), before + 3);
  EXPECT_FALSE(diagnostics.hasErrors());
}

TEST(KnowledgeBase, UserFileReplacesTheHandbook) {
  std::string path = ::testing::TempDir() + "/humanav-user-kb.dl";
  std::ofstream(path) << "% A tiny handbook.\nturn(T) v stay(T) :- step(T).\n";
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<ir::Program> program = loadHandbook(sources, diagnostics, path);
  ASSERT_TRUE(program.has_value());
  ASSERT_EQ(program->statements.size(), 1u);
  EXPECT_EQ(program->statements[0].origin(sources), Origin::KnowledgeBase);
  EXPECT_EQ(sources.buffer(program->statements[0].range.file).name, path);
}

TEST(KnowledgeBase, UnreadableUserFileIsAnIoError) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  EXPECT_FALSE(loadHandbook(sources, diagnostics, "/nonexistent/kb.dl").has_value());
  ASSERT_EQ(diagnostics.pending().size(), 1u);
  EXPECT_EQ(diagnostics.pending()[0].diag, DiagId::IoError);
}

TEST(KnowledgeBase, PaperListing1GivesExactlyTheEightCases) {
  if (!clingoAvailable()) GTEST_SKIP() << kClingo << " is not installed";
  std::string listing = paperListing1();
  if (listing.empty()) GTEST_SKIP() << "../shared/paper/humanav-paper.tex is not next to the repository";
  ASSERT_NE(listing.find(":-#count{T : cross_left(T)}=0."), std::string::npos);
  Solution solution = solveKb(3, listing);
  ASSERT_TRUE(solution.error.empty()) << solution.error;
  ASSERT_EQ(solution.answer_sets.size(), 8u);
  std::set<std::string> kinds;
  for (const AnswerSet& answer : solution.answer_sets) {
    EXPECT_TRUE(answer.count("cross_left(1)"));
    EXPECT_TRUE(answer.count("cross_straight(2)"));
    EXPECT_TRUE(answer.count("cross_right(3)"));
    // left, straight, right from (7,7) heading north ends at (5,8) heading north.
    EXPECT_TRUE(answer.count("x_after(3,5)") && answer.count("y_after(3,8)") && answer.count("heading(3,n)"));
    std::string combination;
    for (int step = 1; step <= 3; ++step)
      combination += answer.count("junction(" + std::to_string(step) + ",roundabout)") ? 'R' : 'I';
    kinds.insert(combination);
  }
  EXPECT_EQ(kinds.size(), 8u) << "the 8 answer sets must be the 2x2x2 junction kinds";
}

TEST(KnowledgeBase, WithoutConstraintsEveryJunctionHasSevenCases) {
  if (!clingoAvailable()) GTEST_SKIP() << kClingo << " is not installed";
  // 3 maneuvers at an intersection + 4 at a roundabout (the paper's handbook had 463 for its ID1).
  EXPECT_EQ(solveKb(1, "").answer_sets.size(), 7u);
  EXPECT_EQ(solveKb(2, "").answer_sets.size(), 49u);
  Solution three = solveKb(3, "");
  ASSERT_EQ(three.answer_sets.size(), 343u);
  for (const AnswerSet& answer : three.answer_sets)
    for (int step = 1; step <= 3; ++step) {
      int maneuvers = 0;
      for (const char* p : {"cross_left", "cross_straight", "cross_right", "u_turn"})
        maneuvers += answer.count(std::string(p) + "(" + std::to_string(step) + ")");
      EXPECT_EQ(maneuvers, 1) << "step " << step << " must have exactly one maneuver";
    }
}

TEST(KnowledgeBase, RoundaboutExitsFollowTheTrafficSide) {
  if (!clingoAvailable()) GTEST_SKIP() << kClingo << " is not installed";
  struct Mapping {
    const char* traffic;
    const char* maneuver;
    int exit;
  };
  const Mapping mappings[] = {
      {"right", "cross_right", 1}, {"right", "cross_straight", 2}, {"right", "cross_left", 3}, {"right", "u_turn", 4},
      {"left", "cross_left", 1},   {"left", "cross_straight", 2},  {"left", "cross_right", 3}, {"left", "u_turn", 4},
  };
  for (const Mapping& m : mappings) {
    std::string extra = std::string("sensed(1,roundabout). :- not ") + m.maneuver + "(1).\n";
    if (std::string(m.traffic) == "left") extra += "traffic(left).\n";
    Solution solution = solveKb(1, extra);
    ASSERT_EQ(solution.answer_sets.size(), 1u) << m.traffic << " " << m.maneuver;
    for (int exit = 1; exit <= 4; ++exit)
      EXPECT_EQ(solution.answer_sets[0].count("take_exit(1," + std::to_string(exit) + ")"), exit == m.exit ? 1u : 0u)
          << m.traffic << "-hand traffic, " << m.maneuver << ", exit " << exit;
  }
}

TEST(KnowledgeBase, GoingStraightPastABlockIsADetourThatRejoinsTheRoad) {
  if (!clingoAvailable()) GTEST_SKIP() << kClingo << " is not installed";
  // The paper's ID3: "go straight at the next intersection", with the road ahead blocked.
  Solution solution = solveKb(2, "sensed(1,intersection). blocked(1,straight). :- not cross_straight(1).");
  ASSERT_FALSE(solution.answer_sets.empty());
  for (const AnswerSet& answer : solution.answer_sets) {
    EXPECT_TRUE(answer.count("detour(1)"));
    EXPECT_TRUE(answer.count("enters(1,right)"));
    EXPECT_FALSE(answer.count("enters(1,straight)"));
    // One block past the blocked road (junction 1 is at (5,6)), then on along the intended road.
    EXPECT_TRUE(answer.count("rejoin_x(1,5)") && answer.count("rejoin_y(1,7)"));
    EXPECT_TRUE(answer.count("arrival_x(2,5)") && answer.count("arrival_y(2,8)") && answer.count("heading(1,n)"));
  }
  // Blocked on every side: going straight is impossible.
  EXPECT_FALSE(
      solveKb(1, "blocked(1,straight). blocked(1,left). blocked(1,right). :- not cross_straight(1).").satisfiable);
}

}  // namespace
}  // namespace humanav::kb::test
