// ir::unpool: gringo's reading of pools, selected per pool; the backend's and the frontend's use
// are proven against clingo in tests/conformance (roundtrip_fuzz.py, tests/dlv).
#include "ir/Unpool.h"

#include <gtest/gtest.h>

#include "ir/Printer.h"

using namespace humanav;
using namespace humanav::ir;

namespace {

Term pool(std::vector<Term> alternatives) {
  Term t;
  t.kind = TermKind::Pool;
  t.args = std::move(alternatives);
  return t;
}

Term tuple(std::vector<Term> args) {
  Term t;
  t.kind = TermKind::Tuple;
  t.args = std::move(args);
  return t;
}

Literal atom(const char* predicate, std::vector<Term> args) {
  Atom a;
  a.predicate = Symbol::intern(predicate);
  a.args = std::move(args);
  return Literal::ofAtom(std::move(a));
}

Statement rule(std::vector<Literal> head, std::vector<Literal> body) {
  Rule r;
  r.head.kind = head.empty() ? HeadKind::None : HeadKind::Disjunction;
  r.head.disjuncts = std::move(head);
  r.body = std::move(body);
  Statement s;
  s.data = std::move(r);
  return s;
}

std::vector<std::string> texts(const UnpoolResult& result) {
  std::vector<std::string> out;
  for (const Statement& s : result.statements) out.push_back(dumpStatement(s));
  return out;
}

const PoolSelector kEvery = [](const Term&, bool) { return PoolExpansion::Term; };
const PoolSelector kArguments = [](const Term&, bool whole) {
  return whole ? PoolExpansion::Arguments : PoolExpansion::Keep;
};

}  // namespace

TEST(Unpool, HeadAndBodyPoolsGiveOneRulePerCombination) {
  Statement s = rule({atom("p", {pool({Term::integer(1), Term::integer(2)})})},
                     {atom("q", {pool({Term::constant(Symbol::intern("a")), Term::constant(Symbol::intern("b"))})})});
  UnpoolResult r = unpool(s, kEvery);
  ASSERT_EQ(r.status, UnpoolResult::Status::Ok);
  EXPECT_EQ(texts(r).size(), 4u);
  for (const Statement& expanded : r.statements) {
    std::string text = dumpStatement(expanded);
    EXPECT_EQ(text.find(';'), std::string::npos) << text;
  }
}

TEST(Unpool, NestedPoolInAFunctionTerm) {
  Term f = Term::function(Symbol::intern("f"), {pool({Term::integer(1), Term::integer(2)})});
  UnpoolResult r = unpool(rule({atom("p", {f})}, {}), kEvery);
  ASSERT_EQ(r.status, UnpoolResult::Status::Ok);
  ASSERT_EQ(r.statements.size(), 2u);
  EXPECT_NE(dumpStatement(r.statements[0]).find("f(1)"), std::string::npos);
  EXPECT_NE(dumpStatement(r.statements[1]).find("f(2)"), std::string::npos);
}

TEST(Unpool, ArgumentListPoolsAreSplicedAndOtherPoolsKept) {
  // p(1,2;3,4) :- q(5;6).  with only the argument-list pool selected
  Term arguments = pool({tuple({Term::integer(1), Term::integer(2)}), tuple({Term::integer(3), Term::integer(4)})});
  Statement s =
      rule({atom("p", {arguments})}, {atom("q", {Term::integer(0), pool({Term::integer(5), Term::integer(6)})})});
  UnpoolResult r = unpool(s, kArguments);
  ASSERT_EQ(r.status, UnpoolResult::Status::Ok);
  ASSERT_EQ(r.statements.size(), 2u);
  EXPECT_EQ(r.statements[0].as<Rule>().head.disjuncts[0].atom.args.size(), 2u);
  EXPECT_EQ(r.statements[1].as<Rule>().head.disjuncts[0].atom.args[0].value, 3);
  EXPECT_EQ(r.statements[0].as<Rule>().body[0].atom.args[1].kind, TermKind::Pool);  // not whole arguments: kept
}

TEST(Unpool, ChoiceElementsExpandInPlaceAndBoundsGiveRules) {
  Rule choice;
  choice.head.kind = HeadKind::Choice;
  ChoiceElement element;
  element.atom.predicate = Symbol::intern("p");
  element.atom.args = {pool({Term::integer(1), Term::integer(2), Term::integer(3)})};
  choice.head.choices = {element};
  choice.head.left = Guard{CompareOp::Le, pool({Term::integer(0), Term::integer(1)})};
  Statement s;
  s.data = choice;
  UnpoolResult r = unpool(s, kEvery);
  ASSERT_EQ(r.status, UnpoolResult::Status::Ok);
  ASSERT_EQ(r.statements.size(), 2u);  // one rule per lower bound
  for (const Statement& expanded : r.statements) EXPECT_EQ(expanded.as<Rule>().head.choices.size(), 3u);
}

TEST(Unpool, ConditionalLiteralAlternativesStayAConjunction) {
  Literal conditional = atom("p", {pool({Term::integer(1), Term::integer(2)})});
  conditional.conditional = true;
  conditional.condition = {atom("q", {})};
  UnpoolResult r = unpool(rule({}, {conditional}), kEvery);
  ASSERT_EQ(r.status, UnpoolResult::Status::Ok);
  ASSERT_EQ(r.statements.size(), 1u);
  EXPECT_EQ(r.statements[0].as<Rule>().body.size(), 2u);
}

TEST(Unpool, TooManyAlternativesAreRefusedNotExpanded) {
  std::vector<Literal> body;
  body.reserve(13);
  for (int i = 0; i < 13; ++i) body.push_back(atom("q", {pool({Term::integer(0), Term::integer(1)})}));  // 2^13
  UnpoolResult r = unpool(rule({}, body), kEvery);
  EXPECT_EQ(r.status, UnpoolResult::Status::TooLarge);
  EXPECT_TRUE(r.statements.empty());
}

TEST(Unpool, APoolOutsideRulesIsUnsupportedAndNoPoolIsTheStatementItself) {
  Statement show;
  show.kind = StatementKind::Show;
  Show data;
  show.data = data;
  UnpoolResult plain = unpool(show, kEvery);
  ASSERT_EQ(plain.status, UnpoolResult::Status::Ok);
  EXPECT_EQ(plain.statements.size(), 1u);
  Show pooled;
  pooled.kind = ShowKind::Term;
  pooled.term = pool({Term::integer(1), Term::integer(2)});
  show.data = pooled;
  EXPECT_EQ(unpool(show, kEvery).status, UnpoolResult::Status::Unsupported);

  Statement weak;
  weak.kind = StatementKind::WeakConstraint;
  WeakConstraint w;
  w.body = {atom("q", {pool({Term::integer(1), Term::integer(2)})})};
  w.weight = Term::integer(1);
  weak.data = w;
  EXPECT_EQ(unpool(weak, kEvery).statements.size(), 2u);
}
