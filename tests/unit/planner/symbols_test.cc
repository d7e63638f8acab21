// Plans read from clingo's symbols (no text) equal plans read from the atoms' text, on the paper's
// examples and on a knowledge base that gives a step clashing kinds, maneuvers and exits.
#include <gtest/gtest.h>

#include <set>

#include "PlannerTestSupport.h"
#include "planner/Plan.h"
#include "planner/Planner.h"
#include "solver/Solver.h"

namespace humanav::planner::testing {
namespace {

// Every model read both ways, in one solve.
void expectSameReading(const std::string& program, int horizon) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  solver::SolveOptions options;
  options.text_atoms = true;
  options.symbol_atoms = true;
  solver::SolveResult result = solver::solveText(program, nullptr, diagnostics, options);
  ASSERT_EQ(result.status, solver::SolveStatus::Satisfiable);
  ASSERT_FALSE(result.models.empty());
  for (const auto& model : result.models) {
    ASSERT_EQ(model.atoms.size(), model.symbols.size());
    EXPECT_EQ(readPlanSymbols(model.symbols, horizon), readPlan(model.atoms, horizon));
    EXPECT_EQ(planToJson(readPlanSymbols(model.symbols, horizon)), planToJson(readPlan(model.atoms, horizon)));
  }
  // Read by the literals of the plan signatures (what collectPlans does): the same plans.
  solver::SolveOptions by_literal;
  by_literal.text_atoms = false;
  by_literal.symbol_atoms = true;
  for (const std::string& signature : planSignatures()) {
    std::size_t slash = signature.rfind('/');
    by_literal.watched_signatures.emplace_back(signature.substr(0, slash), std::stoi(signature.substr(slash + 1)));
  }
  solver::SolveResult watched = solver::solveText(program, nullptr, diagnostics, by_literal);
  ASSERT_EQ(watched.models.size(), result.models.size());
  std::multiset<std::string> expected, got;
  for (const auto& model : result.models) expected.insert(planToJson(readPlan(model.atoms, horizon)).dump());
  for (const auto& model : watched.models) {
    EXPECT_TRUE(model.symbols.empty());
    got.insert(planToJson(readPlanSymbols(watched.watched_atoms, model.watched, horizon)).dump());
  }
  EXPECT_EQ(got, expected);
}

TEST(SymbolPlans, EqualTextPlansOnThePaperExamples) {
  for (auto [file, horizon] : std::vector<std::pair<std::string, int>>{
           {"ID0.dl", 2}, {"ID1.dl", 3}, {"ID1-no-exactly-once.dl", 3}, {"ID3.dl", 1}, {"landmark.dl", 4}}) {
    SCOPED_TRACE(file);
    auto loaded = load({file}, horizon,
                       file == "ID3.dl" ? std::vector<std::string>{"ID3.scenario.jsonl"} : std::vector<std::string>{});
    ASSERT_TRUE(loaded->problem) << loaded->messages();
    std::string shows;
    for (const auto& signature : planSignatures()) shows += "#show " + signature + ".\n";
    std::string text = loaded->problem->baseText() + inputDefinitions() + shows;
    for (const auto& constraint : loaded->problem->constraints()) text += constraint.clingo;
    expectSameReading(text, horizon);
  }
}

TEST(SymbolPlans, ClashesResolveAsTheTextPathDoes) {
  // Two kinds, two maneuvers and two exits at step 1, a landmark as a string and as a number,
  // atoms past the horizon, a negative atom and a step that is not a number.
  expectSameReading(
      "junction(1,intersection). junction(1,roundabout). junction(2,bridge).\n"
      "cross_left(1). cross_straight(1). u_turn(2). cross_right(2).\n"
      "take_exit(1,2). take_exit(1,10). take_exit(2,\"x\"). take_exit(2,-3).\n"
      "landmark(1,\"gas station\"). landmark(1,7). landmark(1,f(a)). landmark(1,gas).\n"
      "detour(2). detour(9). cross_left(0). -cross_left(2). cross_left(a). junction(\"1\",roundabout).\n"
      "{ cross_right(1) }.\n"
      "#show junction/2. #show cross_left/1. #show cross_straight/1. #show cross_right/1. #show u_turn/1.\n"
      "#show take_exit/2. #show detour/1. #show landmark/2. #show -cross_left/1.\n",
      3);
}

}  // namespace
}  // namespace humanav::planner::testing
