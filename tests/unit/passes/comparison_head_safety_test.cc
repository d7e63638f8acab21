// Safety of comparison heads as clingo defines it: a comparison disjunct binds nothing, so its
// variables must come from the body; a comparison choice element binds like a literal of its
// own element (clingo 5.4.1 accepts `{Y = 1; a} = 1 :- p.` and rejects `{Y < 1; a} = 1 :- p.`).
#include <gtest/gtest.h>

#include "frontend/Parser.h"
#include "passes/PassManager.h"

using namespace humanav;

namespace {

std::vector<std::string> unsafeNames(const std::string& text) {
  SourceManager sources;
  FileId file = sources.addBuffer("t.lp", text);
  DiagnosticEngine diagnostics(sources);
  CollectingDiagnosticConsumer collect;
  diagnostics.addConsumer(&collect);
  frontend::ParseOptions options;
  options.dialect = Dialect::Clingo;
  ir::Program program = frontend::parseProgram(file, sources, diagnostics, options);
  EXPECT_FALSE(diagnostics.hasErrors()) << "parse failed: " << text;
  passes::PassManagerOptions pass_options;
  pass_options.only = {"unsafe-variable"};
  pass_options.verify_after_each = true;
  auto manager = passes::PassManager::create(pass_options);
  EXPECT_TRUE(manager.has_value());
  passes::AnalysisManager analyses;
  passes::PassContext context(sources, diagnostics, analyses);
  context.dialect = context.requested = program.dialect;
  EXPECT_TRUE(manager->run(program, context).empty());
  diagnostics.finish();
  std::vector<std::string> out;
  for (const Diagnostic& d : collect.diagnostics) {
    if (d.diag != DiagId::UnsafeVariable) continue;
    std::string name = d.message.substr(d.message.find('\'') + 1);
    out.push_back(name.substr(0, name.find('\'')));
  }
  return out;
}

using Names = std::vector<std::string>;

TEST(ComparisonHeadSafety, BodyBoundComparisonHeadsAreSafe) {
  EXPECT_TRUE(unsafeNames("X < 3 :- p(X).").empty());
  EXPECT_TRUE(unsafeNames("D1 = D2 + 25 :- m(D1), m(D2).").empty());
  EXPECT_TRUE(unsafeNames("q(X) ; X = 1 :- p(X).").empty());
  EXPECT_TRUE(unsafeNames("{X = Y; a} = 1 :- p(X), p(Y).").empty());
  EXPECT_TRUE(unsafeNames("{X = 1 : p(X)} = 1.").empty());
}

TEST(ComparisonHeadSafety, AComparisonHeadBindsNothing) {
  // clingo: "unsafe variables in: #false :- p; X != 1." for `X = 1 :- p.`
  EXPECT_EQ(unsafeNames("X = 1 :- p."), Names{"X"});
  EXPECT_EQ(unsafeNames("q(X) ; X = 1 :- p."), Names{"X"});
  // A comparison choice element binds like a body literal of its own, as in clingo 5.4.1.
  EXPECT_TRUE(unsafeNames("{Y = 1; a} = 1 :- p.").empty());
  EXPECT_EQ(unsafeNames("{Y < 1; a} = 1 :- p."), Names{"Y"});
  EXPECT_EQ(unsafeNames("{Y = Z + 1; a} = 1 :- p."), (Names{"Y", "Z"}));
}

}  // namespace
