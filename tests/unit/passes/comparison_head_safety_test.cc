// Safety of comparison heads as clingo defines it: a comparison disjunct binds nothing, so its
// variables must come from the body; a comparison choice element binds like a literal of its
// own element (clingo 5.4.1 accepts `{Y = 1; a} = 1 :- p.` and rejects `{Y < 1; a} = 1 :- p.`).
#include <gtest/gtest.h>

#include "tests/unit/passes/UnsafeVariables.h"

using namespace humanav;

namespace {

std::vector<std::string> unsafeNames(const std::string& text) { return test_support::unsafeVariableNames(text); }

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
