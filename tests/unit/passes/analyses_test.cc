// The pass infrastructure: the IR visitor, the shared analyses, the registry and the manager.
#include <gtest/gtest.h>

#include <set>

#include "frontend/Parser.h"
#include "ir/Visitor.h"
#include "passes/PassManager.h"
#include "passes/Registry.h"
#include "passes/analyses/DependencyGraph.h"
#include "passes/analyses/Predicates.h"

using namespace humanav;

namespace {

struct Parsed {
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  CollectingDiagnosticConsumer collect;
  ir::Program program;
  explicit Parsed(const std::string& text) {
    diagnostics.addConsumer(&collect);
    FileId file = sources.addBuffer("t.lp", text);
    frontend::ParseOptions options;
    options.dialect = Dialect::Clingo;
    program = frontend::parseProgram(file, sources, diagnostics, options);
  }
};

template <class A>
A analyse(const ir::Program& program) {
  A analysis;
  for (const auto& s : program.statements) analysis.observe(s);
  analysis.finish();
  return analysis;
}

passes::PredicateKey key(const char* name, std::uint32_t arity) { return {Symbol::intern(name), arity, false}; }

}  // namespace

TEST(Visitor, OccurrencesSayWhereEachAtomIs) {
  Parsed p("a(X) :- b(X), not c(X), #count{ Y : d(Y) } > 1, e(Z) : f(Z).\n#show g/1.\n{ h(X) : i(X) }.");
  std::vector<std::string> seen;
  ir::visit(p.program, [&](const ir::Atom& a, const ir::Occurrence& o) {
    seen.push_back(std::string(a.predicate.str()) + (o.head ? "H" : "") + (o.positive ? "" : "N") +
                   (o.local ? "L" : ""));
  });
  EXPECT_EQ(seen, (std::vector<std::string>{"aH", "b", "cN", "dL", "eL", "fL", "hHL", "iL"}));
}

TEST(Visitor, TermsAreVisitedTopDown) {
  Parsed p("p(f(X, g(Y)), 1 + Z) :- q(X, Y, Z).");
  std::string order;
  ir::visit(p.program.statements[0], [&](const ir::Term& t) {
    if (t.kind == ir::TermKind::Variable) order += std::string(t.name.str());
    if (t.kind == ir::TermKind::Function) order += std::string(t.name.str());
  });
  EXPECT_EQ(order, "fXgYZXYZ");
}

TEST(DefUseIndex, DefinitionsAndUses) {
  Parsed p("p(1).\nq(X) :- p(X), not r(X).\n:- q(2).\n#show q/1.\n#external r(1).");
  auto index = analyse<passes::DefUseIndex>(p.program);
  const auto* pe = index.find(key("p", 1));
  ASSERT_NE(pe, nullptr);
  EXPECT_TRUE(pe->defined_by & static_cast<std::uint8_t>(passes::DefKind::Fact));
  EXPECT_TRUE(pe->used_by & static_cast<std::uint16_t>(passes::UseKind::RuleBody));
  const auto* qe = index.find(key("q", 1));
  ASSERT_NE(qe, nullptr);
  EXPECT_TRUE(qe->used_by & static_cast<std::uint16_t>(passes::UseKind::Constraint));
  EXPECT_TRUE(qe->used_by & static_cast<std::uint16_t>(passes::UseKind::Show));
  const auto* re = index.find(key("r", 1));
  ASSERT_NE(re, nullptr);
  EXPECT_TRUE(re->used_negatively);
  EXPECT_TRUE(re->defined_by & static_cast<std::uint8_t>(passes::DefKind::External));
  EXPECT_TRUE(index.restrictsOutput());
}

TEST(DependencyGraph, SccsAndNegativeCycles) {
  Parsed p("a :- b.\nb :- a.\nc :- not d.\nd :- not c.\ne :- a, c.\n:- e.");
  auto graph = analyse<passes::DependencyGraph>(p.program);
  auto scc = [&](const char* n) { return graph.components()[graph.node(graph.find(key(n, 0))).scc]; };
  EXPECT_TRUE(scc("a").recursive);
  EXPECT_FALSE(scc("a").negative_cycle);
  EXPECT_EQ(graph.node(graph.find(key("a", 0))).scc, graph.node(graph.find(key("b", 0))).scc);
  EXPECT_TRUE(scc("c").negative_cycle);
  EXPECT_FALSE(scc("e").recursive);
  auto needed = graph.reachableFrom(graph.roots());
  EXPECT_TRUE(needed[graph.find(key("a", 0))]);
  EXPECT_TRUE(needed[graph.find(key("d", 0))]);
  // Reverse topological order: a component only reads components before it.
  EXPECT_LT(graph.node(graph.find(key("a", 0))).scc, graph.node(graph.find(key("e", 0))).scc);
}

TEST(Registry, EveryCheckIsNamedByItsDiagnosticId) {
  std::set<std::string> names;
  for (const auto& entry : passes::checkRegistry().entries()) {
    EXPECT_TRUE(names.insert(std::string(entry.name())).second) << entry.name();
    EXPECT_EQ(entry.reports.front(), entry.id);
    EXPECT_EQ(entry.create()->name(), entry.name());
  }
  EXPECT_TRUE(names.count("unsafe-variable"));
}

TEST(PassManager, NoneOnlyParsesAndUnknownNamesAreReported) {
  passes::PassManagerOptions none;
  none.only = {"none"};
  auto manager = passes::PassManager::create(none);
  ASSERT_TRUE(manager);
  EXPECT_TRUE(manager->empty());
  passes::PassManagerOptions bad;
  bad.only = {"no-such-check"};
  std::vector<std::string> unknown;
  EXPECT_FALSE(passes::PassManager::create(bad, &unknown));
  EXPECT_EQ(unknown, std::vector<std::string>{"no-such-check"});
}

TEST(PassManager, AnAnalysisMustBeRequiredBeforeItIsRead) {
  passes::AnalysisManager analyses;
  analyses.require<passes::DefUseIndex>();
  analyses.finish();
  EXPECT_NO_THROW(analyses.get<passes::DefUseIndex>());
  EXPECT_THROW(analyses.get<passes::DependencyGraph>(), std::logic_error);
}
