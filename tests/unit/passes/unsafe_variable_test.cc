#include <gtest/gtest.h>

#include "tests/unit/passes/UnsafeVariables.h"

using namespace humanav;

namespace {

// The unsafe variables' names in report order ("X@line:col").
std::vector<std::string> unsafe(const std::string& text, Dialect dialect = Dialect::Clingo) {
  return test_support::unsafeVariables(text, dialect);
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
