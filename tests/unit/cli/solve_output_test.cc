// The clingo-style output of `humanav solve`, from hand-made results (the CLI tests compare the real
// thing with the clingo binary).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/SolveOutput.h"

namespace humanav::cli {
namespace {

SolveReport twoModels() {
  SolveReport report;
  report.inputs = {"a.lp"};
  report.result.status = solver::SolveStatus::Satisfiable;
  report.result.models = {{{"a", "c"}, {}, false}, {{"b"}, {}, false}};
  report.result.model_count = 2;
  report.result.exhausted = true;
  return report;
}

std::string text(const SolveReport& report) {
  std::ostringstream out;
  writeClingoText(report, out);
  return out.str();
}

TEST(SolveOutput, TextReadsLikeClingo) {
  std::string out = text(twoModels());
  EXPECT_NE(out.find("Reading from a.lp\nSolving...\nAnswer: 1\na c\nAnswer: 2\nb\nSATISFIABLE\n\nModels       : 2\n"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("Optimization"), std::string::npos);
}

TEST(SolveOutput, UnexhaustedSearchSaysThereMayBeMore) {
  SolveReport report = twoModels();
  report.result.exhausted = false;
  EXPECT_NE(text(report).find("Models       : 2+\n"), std::string::npos);
  std::ostringstream json;
  writeClingoJson(report, json);
  EXPECT_EQ(nlohmann::json::parse(json.str())["Models"]["More"], "yes");
}

TEST(SolveOutput, Unsatisfiable) {
  SolveReport report;
  report.inputs = {"-"};
  report.result.status = solver::SolveStatus::Unsatisfiable;
  report.result.exhausted = true;
  std::string out = text(report);
  EXPECT_NE(out.find("Solving...\nUNSATISFIABLE\n\nModels       : 0\n"), std::string::npos) << out;
  std::ostringstream json;
  writeClingoJson(report, json);
  nlohmann::json doc = nlohmann::json::parse(json.str());
  EXPECT_EQ(doc["Result"], "UNSATISFIABLE");
  EXPECT_EQ(doc["Input"], nlohmann::json::array({"-"}));
  EXPECT_FALSE(doc["Call"][0].contains("Witnesses"));
}

TEST(SolveOutput, OptimisationPrintsCostsAndTheOptimum) {
  SolveReport report;
  report.inputs = {"opt.lp"};
  report.optimising = true;
  report.reasoning = solver::Reasoning::Optimal;
  report.result.status = solver::SolveStatus::Satisfiable;
  report.result.models = {{{"b"}, {0, 0}, true}};
  report.result.model_count = 1;
  report.result.exhausted = true;
  report.result.optimum = std::vector<std::int64_t>{0, 0};
  std::string out = text(report);
  EXPECT_NE(out.find("Answer: 1\nb\nOptimization: 0 0\nOPTIMUM FOUND\n"), std::string::npos) << out;
  EXPECT_NE(out.find("  Optimum    : yes\nOptimization : 0 0\n"), std::string::npos) << out;
  std::ostringstream json;
  writeClingoJson(report, json);
  nlohmann::json doc = nlohmann::json::parse(json.str());
  EXPECT_EQ(doc["Result"], "OPTIMUM FOUND");
  EXPECT_EQ(doc["Call"][0]["Witnesses"][0]["Costs"], nlohmann::json::array({0, 0}));
  EXPECT_EQ(doc["Models"]["Optimum"], "yes");
}

TEST(SolveOutput, TimeoutIsUnknown) {
  SolveReport report;
  report.inputs = {"hard.lp"};
  report.result.status = solver::SolveStatus::Unknown;
  EXPECT_NE(text(report).find("UNKNOWN\n\nModels       : 0+\n"), std::string::npos);
}

TEST(SolveOutput, BraveConsequences) {
  SolveReport report;
  report.inputs = {"q.dl"};
  report.reasoning = solver::Reasoning::Brave;
  report.result.status = solver::SolveStatus::Satisfiable;
  report.result.models = {{{"a", "b", "c"}, {}, false}};
  report.result.model_count = 2;
  report.result.exhausted = true;
  std::string out = text(report);
  EXPECT_NE(out.find("Answer: 1\na b c\nSATISFIABLE\n"), std::string::npos) << out;
  EXPECT_NE(out.find("  Brave      : yes\nConsequences : 3\n"), std::string::npos) << out;
}

}  // namespace
}  // namespace humanav::cli
