// The singleton-variable check on large statements: every singleton is reported once, and "the
// variable probably meant" stays the nearest one by edit distance while its search is bounded.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frontend/Parser.h"
#include "passes/PassManager.h"

using namespace humanav;

namespace {

// The singleton-variable diagnostics of `text` (clingo), each as "name -> fix-it".
std::vector<std::string> singletons(const std::string& text) {
  SourceManager sources;
  FileId file = sources.addBuffer("t.lp", text);
  DiagnosticEngine diagnostics(sources);
  CollectingDiagnosticConsumer collect;
  diagnostics.addConsumer(&collect);
  frontend::ParseOptions options;
  options.dialect = Dialect::Clingo;
  ir::Program program = frontend::parseProgram(file, sources, diagnostics, options);
  EXPECT_FALSE(diagnostics.hasErrors());
  passes::PassManagerOptions pass_options;
  pass_options.only = {"singleton-variable"};
  auto manager = passes::PassManager::create(pass_options);
  EXPECT_TRUE(manager.has_value());
  passes::AnalysisManager analyses;
  passes::PassContext context(sources, diagnostics, analyses);
  context.dialect = context.requested = program.dialect;
  EXPECT_TRUE(manager->run(program, context).empty());
  diagnostics.finish();
  std::vector<std::string> out;
  for (const Diagnostic& d : collect.diagnostics) {
    if (d.diag != DiagId::SingletonVariable) continue;
    std::string fix = d.fixits.empty() ? "" : d.fixits.front().replacement;
    out.push_back(std::string(sources.text(d.range)) + " -> " + fix);
  }
  return out;
}

std::string joined(const std::string& prefix, int from, int to) {
  std::string out;
  for (int i = from; i < to; ++i) out += (out.empty() ? "" : ",") + prefix + std::to_string(i);
  return out;
}

TEST(SingletonVariable, TheNearestRepeatedVariableIsSuggested) {
  EXPECT_EQ(singletons("q :- p(Step, Stpe), r(Step)."), std::vector<std::string>{"Stpe -> Step"});
  EXPECT_EQ(singletons("q :- p(T1, T2), r(T1)."), std::vector<std::string>{"T2 -> T1"});
  // The first of two equally near ones; a one-letter name is no typo; too far is no suggestion.
  EXPECT_EQ(singletons("q :- p(Ab, Ac, Ad), r(Ac, Ad, Ac, Ad)."), std::vector<std::string>{"Ab -> Ac"});
  EXPECT_EQ(singletons("q :- p(K, T), r(T)."), std::vector<std::string>{"K -> _"});
  EXPECT_EQ(singletons("q :- p(Junction, Step), r(Step)."), std::vector<std::string>{"Junction -> _"});
  // Case is ignored, and long names compare within the band.
  std::string long_name(5000, 'L');
  EXPECT_EQ(singletons("q :- p(" + long_name + "x, " + long_name + "), r(" + long_name + ")."),
            std::vector<std::string>{long_name + "x -> " + long_name});
}

TEST(SingletonVariable, TwentyThousandSingletonsAreEachReportedOnce) {
  std::vector<std::string> found = singletons("q :- p(" + joined("X", 0, 20000) + ").");
  ASSERT_EQ(found.size(), 20000u);
  EXPECT_EQ(found.front(), "X0 -> _");
  EXPECT_EQ(found.back(), "X19999 -> _");
}

TEST(SingletonVariable, TheSuggestionSearchIsBoundedPerStatement) {
  // 5 000 singletons A<i> next to 5 000 repeated B<i>, each one edit from its A: the first
  // singletons get their B, and once the comparisons of the statement are spent the rest get '_'.
  std::vector<std::string> found =
      singletons("q :- p(" + joined("A", 0, 5000) + "," + joined("B", 0, 5000) + "), r(" + joined("B", 0, 5000) + ").");
  ASSERT_EQ(found.size(), 5000u);
  EXPECT_EQ(found.front(), "A0 -> B0");
  EXPECT_EQ(found.back(), "A4999 -> _");
}

}  // namespace
