// Multi-shot solving (as the planner replans): every incremental result must equal solving the
// equivalent program from scratch.
#include <gtest/gtest.h>

#include "SolverTestSupport.h"

namespace humanav::solver {
namespace {

using testing::modelLines;
using testing::SolverTest;

// A small stand-in for the planner's knowledge base: three junctions of unknown kind, a maneuver at
// each, sensor reports as externals.
const std::string kBase =
    "step(1..3). kind(intersection;roundabout). dir(left;straight;right).\n"
    "#external sensed(T,K) : step(T), kind(K).\n"
    "junction(T,K) :- sensed(T,K).\n"
    "1 { junction(T,K) : kind(K) } 1 :- step(T).\n"
    "1 { go(T,D) : dir(D) } 1 :- step(T).\n"
    "exit(T,1) :- go(T,right), junction(T,roundabout).\n"
    "exit(T,2) :- go(T,straight), junction(T,roundabout).\n"
    "exit(T,3) :- go(T,left), junction(T,roundabout).\n"
    ":- go(1,D), D != left.\n"
    "#show junction/2. #show go/2. #show exit/2.\n";

std::multiset<std::string> fromScratch(DiagnosticEngine& diagnostics, const std::string& extra) {
  SolveResult result = solveText(kBase + extra, nullptr, diagnostics);
  EXPECT_EQ(result.status, SolveStatus::Satisfiable);
  return modelLines(result);
}

using SolverMultiShotTest = SolverTest;

TEST_F(SolverMultiShotTest, ExternalsAndNewPartsEqualSolvingFromScratch) {
  Solver solver(diagnostics);
  ASSERT_TRUE(solver.add(kBase));
  ASSERT_TRUE(solver.ground());
  SolveResult initial = solver.solve();
  EXPECT_EQ(initial.model_count, 8u * 3u * 3u);
  EXPECT_EQ(modelLines(initial), fromScratch(diagnostics, ""));

  // Event 1: junction 2 is a roundabout.
  ASSERT_TRUE(solver.assignExternal("sensed(2,roundabout)", true));
  SolveResult after_sensor = solver.solve();
  EXPECT_EQ(modelLines(after_sensor), fromScratch(diagnostics, "sensed(2,roundabout).\n"));
  EXPECT_EQ(after_sensor.model_count, 4u * 3u * 3u);

  // Event 2: a new constraint arrives in its own part, with a parameter.
  ASSERT_TRUE(solver.add(":- go(k, right).\n", nullptr, "event", {"k"}));
  ASSERT_TRUE(solver.ground({{"event", {"3"}}}));
  SolveResult after_rule = solver.solve();
  EXPECT_EQ(modelLines(after_rule), fromScratch(diagnostics, "sensed(2,roundabout).\n:- go(3, right).\n"));

  // Event 3: the report is withdrawn (free again), another one made false.
  ASSERT_TRUE(solver.assignExternal("sensed(2,roundabout)", std::nullopt));
  ASSERT_TRUE(solver.assignExternal("sensed(3,intersection)", false));
  SolveResult freed = solver.solve();
  // A free external may be true or false: the union of both worlds, with sensed(3,...) false.
  EXPECT_EQ(modelLines(freed), fromScratch(diagnostics, "{ sensed(2,roundabout) }.\n:- go(3, right).\n"));

  // Releasing makes it false for good.
  ASSERT_TRUE(solver.releaseExternal("sensed(2,roundabout)"));
  EXPECT_EQ(modelLines(solver.solve()), fromScratch(diagnostics, ":- go(3, right).\n"));
  EXPECT_EQ(count(DiagId::SolverError), 0u) << allMessages();
}

TEST_F(SolverMultiShotTest, AssigningAnAtomThatIsNotExternalIsRefused) {
  Solver solver(diagnostics);
  ASSERT_TRUE(solver.add(kBase));
  ASSERT_TRUE(solver.ground());
  EXPECT_FALSE(solver.assignExternal("sensed(9,roundabout)", true));
  EXPECT_FALSE(solver.assignExternal("step(1)", false));
  EXPECT_FALSE(solver.releaseExternal("go(1,left)"));
  EXPECT_EQ(count(DiagId::SolverWarning), 3u) << allMessages();
  EXPECT_FALSE(solver.assignExternal("sensed(", true));
  EXPECT_EQ(count(DiagId::SolverError), 1u) << allMessages();
}

TEST_F(SolverMultiShotTest, ManyIncrementalStepsStayConsistent) {
  // Grow a chain one step per shot, the way the planner extends its horizon; every third step a
  // report forces a pick there.
  Solver solver(diagnostics);
  ASSERT_TRUE(
      solver.add("#program step(t).\n{ pick(t) }.\n:- pick(t), pick(t-1).\n#external forced(t).\n"
                 ":- not pick(t), forced(t).\n#show pick/1.\n"));
  const std::string scratch =
      "{ pick(T) } :- T = 1..n.\n:- pick(T), pick(T-1), T = 2..n.\n:- not pick(T), T = 1..n, T \\ 3 = 0.\n";
  for (int t = 1; t <= 6; ++t) {
    ASSERT_TRUE(solver.ground({{"step", {std::to_string(t)}}}));
    ASSERT_TRUE(solver.assignExternal("forced(" + std::to_string(t) + ")", t % 3 == 0));
    SolveResult incremental = solver.solve();
    const std::string program = "#const n = " + std::to_string(t) + ".\n" + scratch + "#show pick/1.\n";
    SolveResult reference = solveText(program, nullptr, diagnostics);
    EXPECT_EQ(modelLines(incremental), modelLines(reference)) << "after step " << t;
  }
  // Independent sets of a path of 6 nodes that contain nodes 3 and 6: node 1 is the only choice.
  EXPECT_EQ(solver.solve().model_count, 2u);
  EXPECT_TRUE(diagnostics.pending().empty()) << allMessages();
}

TEST_F(SolverMultiShotTest, AFailedAddLeavesTheProgramUsable) {
  Solver solver(diagnostics);
  ASSERT_TRUE(solver.add("a."));
  EXPECT_FALSE(solver.add("b :- c d."));
  EXPECT_EQ(count(DiagId::SolverError), 1u) << allMessages();
  ASSERT_TRUE(solver.add("e."));
  ASSERT_TRUE(solver.ground());
  SolveResult result = solver.solve();
  ASSERT_EQ(result.models.size(), 1u);
  EXPECT_EQ(result.models[0].atoms, (std::vector<std::string>{"a", "e"}));
}

// addEmitted parses once: text that clingo rejects (a bug of the emitter) is reported like add()'s
// and ends the solver's use, since part of it may already be in the program.
TEST_F(SolverMultiShotTest, AnEmittedTextIsAddedOnceAndARejectionEndsTheSolver) {
  Solver solver(diagnostics);
  ASSERT_TRUE(solver.addEmitted("a. b :- a."));
  EXPECT_FALSE(solver.addEmitted("c :- d e."));
  EXPECT_EQ(count(DiagId::SolverError), 1u) << allMessages();
  EXPECT_FALSE(solver.add("e."));
  EXPECT_FALSE(solver.ground());
}

TEST_F(SolverMultiShotTest, AnEmittedTextSolvesAsAddedText) {
  Solver checked(diagnostics), emitted(diagnostics);
  const std::string text = "{ p(1..3) }. :- p(1), p(2). #show p/1.";
  ASSERT_TRUE(checked.add(text));
  ASSERT_TRUE(emitted.addEmitted(text));
  ASSERT_TRUE(checked.ground());
  ASSERT_TRUE(emitted.ground());
  SolveResult a = checked.solve(), b = emitted.solve();
  ASSERT_EQ(a.models.size(), 6u);
  ASSERT_EQ(a.models.size(), b.models.size());
  for (std::size_t i = 0; i < a.models.size(); ++i) EXPECT_EQ(a.models[i].atoms, b.models[i].atoms);
}

TEST_F(SolverMultiShotTest, AnEmittedTextStillCannotRunScripts) {
  Solver solver(diagnostics);
  EXPECT_FALSE(solver.addEmitted("#script (python) import os #end."));
  EXPECT_EQ(count(DiagId::ScriptRefused), 1u) << allMessages();
}

TEST_F(SolverMultiShotTest, AGroundingErrorMakesLaterCallsFail) {
  Solver solver(diagnostics);
  ASSERT_TRUE(solver.add("p(X) :- not q(X)."));
  EXPECT_FALSE(solver.ground());
  EXPECT_EQ(solver.solve().status, SolveStatus::Error);
  EXPECT_FALSE(solver.add("a."));
}

}  // namespace
}  // namespace humanav::solver
