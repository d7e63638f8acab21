// planner/RouteBound.h: every schema predicate is classified (a new input or output must be
// judged local or not before the bound relies on it), and the bound of typical constraints.
#include <gtest/gtest.h>

#include "frontend/Parser.h"
#include "kb/Schema.h"
#include "planner/RouteBound.h"

namespace humanav::planner {
namespace {

TEST(RouteBound, EveryPredicateOfTheSchemaIsClassified) {
  for (const auto& signature : kb::Schema::builtin().signatures())
    EXPECT_NE(predicateLocality(signature.name.str(), signature.arity()), Locality::Unknown)
        << signature.display() << " has no locality: add it to planner/RouteBound.cc (and think about whether a "
        << "junction's truth of it depends on other junctions)";
}

struct Bound {
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  ir::Program program;
  RouteBound bound;
};

std::unique_ptr<Bound> boundOf(const std::string& text, int reach, int landmarks = 0) {
  auto b = std::make_unique<Bound>();
  FileId file = b->sources.addBuffer("c.lp", text);
  frontend::ParseOptions options;
  options.dialect = Dialect::Clingo;
  b->program = frontend::parseProgram(file, b->sources, b->diagnostics, options);
  std::vector<const ir::Statement*> statements;
  for (const auto& s : b->program.statements) statements.push_back(&s);
  RouteBoundOptions o;
  o.reach = reach;
  o.landmark_names = landmarks;
  b->bound = deriveRouteBound(statements, o, b->sources);
  return b;
}

TEST(RouteBound, PositionalConstraintsNeedOneJunctionPastTheirNumbers) {
  auto b = boundOf(":- not cross_left(1).\n:- not cross_straight(2).\n:- not cross_right(3).\n", 3);
  EXPECT_TRUE(b->bound.proven) << b->bound.reason;
  EXPECT_EQ(b->bound.from, 3);
  EXPECT_EQ(b->bound.to, 3);  // no variable: nothing past the numbers can differ
}

TEST(RouteBound, AConstantComparedWithAJunctionRaisesTheBound) {
  auto b = boundOf(":- step(T), T > 3, not cross_straight(T).\n", 3);
  EXPECT_TRUE(b->bound.proven) << b->bound.reason;
  EXPECT_EQ(b->bound.to, 4);  // m = 3, one junction in a violation
}

TEST(RouteBound, CountsKeepTheirContributors) {
  auto b = boundOf(":- #count{T : cross_left(T)} != 1.\n", 3);
  EXPECT_TRUE(b->bound.proven) << b->bound.reason;
  EXPECT_EQ(b->bound.to, 3 + 1 + 2);  // m = 3, W = 1, K+1 = 2 contributors kept
}

TEST(RouteBound, ArithmeticOnJunctionNumbersIsNotCovered) {
  auto b = boundOf(":- cross_left(T), not cross_right(T+1).\n", 2);
  EXPECT_FALSE(b->bound.proven);
  EXPECT_NE(b->bound.reason.find("T+1"), std::string::npos) << b->bound.reason;
  EXPECT_GE(b->bound.to, 2 + 4);  // still checked a few junctions past the reach
}

TEST(RouteBound, AnOffsetFromALandmarkIsCovered) {
  auto b = boundOf(":- landmark(T,bank), step(T1), T1 = T+1, not cross_left(T1).\n", 2, 1);
  EXPECT_TRUE(b->bound.proven) << b->bound.reason;
}

TEST(RouteBound, ThePoseIsRouteWideButTheHeadingAtANamedJunctionIsNot) {
  EXPECT_FALSE(boundOf(":- arrival_x(T,X), X > 9.\n", 1)->bound.proven);
  EXPECT_FALSE(boundOf(":- heading(T,s).\n", 1)->bound.proven);
  EXPECT_TRUE(boundOf(":- heading(3,s).\n", 3)->bound.proven);
}

TEST(RouteBound, RecursionAndHugeNumbersAreNotCovered) {
  EXPECT_FALSE(boundOf("r(T) :- cross_left(T).\nr(T) :- r(T), step(T).\n:- not r(1).\n", 1)->bound.proven);
  auto b = boundOf(":- not cross_left(1000000).\n", 1);
  EXPECT_FALSE(b->bound.proven);
  EXPECT_LE(b->bound.to, 64);  // never beyond the cap
}

}  // namespace
}  // namespace humanav::planner
