#include <gtest/gtest.h>

#include "frontend/Parser.h"
#include "passes/PassManager.h"

using namespace humanav;

namespace {

// Parses `text` as `dialect`, runs the unsafe-variable pass, returns the unsafe variables' names
// in report order ("X@line:col").
std::vector<std::string> unsafe(const std::string& text, Dialect dialect = Dialect::Clingo) {
  SourceManager sources;
  FileId file = sources.addBuffer("t.lp", text);
  DiagnosticEngine diagnostics(sources);
  CollectingDiagnosticConsumer collect;
  diagnostics.addConsumer(&collect);
  frontend::ParseOptions options;
  options.dialect = dialect;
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
    PresumedLocation at = sources.presumedBegin(d.range);
    std::string message = d.message;
    std::string name = message.substr(message.find('\'') + 1);
    name = name.substr(0, name.find('\''));
    out.push_back(name + "@" + std::to_string(at.line) + ":" + std::to_string(at.column));
  }
  return out;
}

}  // namespace

TEST(UnsafeVariable, SafeRulesGiveNothing) {
  EXPECT_TRUE(unsafe("p(X) :- q(X).").empty());
  EXPECT_TRUE(unsafe("p(X) :- q(Y), X = Y + 1.").empty());
  EXPECT_TRUE(unsafe("p(X) :- X = 1..3.").empty());
  EXPECT_TRUE(unsafe("p(N) :- N = #count{ X : q(X) }.").empty());
  EXPECT_TRUE(unsafe("p(X) :- q(X), not r(X, _).").empty());
  EXPECT_TRUE(unsafe("{ p(X) : q(X) }.").empty());
  EXPECT_TRUE(unsafe("p(X) : q(X) :- r.").empty());
  EXPECT_TRUE(unsafe(":- #count{ T : cross_left(T) } > 1.").empty());
  EXPECT_TRUE(unsafe(":~ p(X, C). [C@1, X]").empty());
  EXPECT_TRUE(unsafe("#show X : p(X).").empty());
  EXPECT_TRUE(unsafe("q(Y) :- p(X), #succ(X, Y).", Dialect::Dlv).empty());
  EXPECT_TRUE(unsafe("q(Z) :- p(X), p(Y), +(X, Y, Z).", Dialect::Dlv).empty());
}

TEST(UnsafeVariable, ReportsEachUnsafeVariableAtItsFirstOccurrence) {
  EXPECT_EQ(unsafe("cross_left(T) :- not blocked(T, left)."), std::vector<std::string>{"T@1:12"});
  EXPECT_EQ(unsafe("p(X, Y) :- q(X)."), std::vector<std::string>{"Y@1:6"});
  EXPECT_EQ(unsafe("fluent(POI)."), std::vector<std::string>{"POI@1:8"});
  EXPECT_EQ(unsafe(":- p(X), Y > X."), std::vector<std::string>{"Y@1:10"});
  EXPECT_EQ(unsafe("p(X) :- X = Y + 1, q(Z)."), (std::vector<std::string>{"X@1:3", "Y@1:13"}));
}

TEST(UnsafeVariable, LocalVariablesMustBeBoundInsideTheirElement) {
  EXPECT_EQ(unsafe(":- #count{ X : not q(X) } > 1."), std::vector<std::string>{"X@1:12"});
  EXPECT_EQ(unsafe("{ p(X) : not q(X) }."), std::vector<std::string>{"X@1:5"});
  EXPECT_EQ(unsafe("a :- p(X) : not q(Y), r(X)."), std::vector<std::string>{"Y@1:19"});
}

TEST(UnsafeVariable, WeakConstraintTermsMustBeBound) {
  EXPECT_EQ(unsafe(":~ p(X). [W@1, X]"), std::vector<std::string>{"W@1:11"});
}
