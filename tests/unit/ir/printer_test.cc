// ir::appendTerm, the allocation-free spelling the checks key ground atoms by, must write exactly
// what ir::dumpTerm returns, for every kind of term and every string that needs escapes.
#include "ir/Printer.h"

#include <gtest/gtest.h>

#include <limits>

using namespace humanav;
using namespace humanav::ir;

namespace {

Term tuple(std::vector<Term> args) {
  Term t;
  t.kind = TermKind::Tuple;
  t.args = std::move(args);
  return t;
}

Term kind(TermKind k, std::vector<Term> args = {}) {
  Term t;
  t.kind = k;
  t.args = std::move(args);
  return t;
}

TEST(AppendTerm, SpellsEveryTermAsDumpTermDoes) {
  std::vector<Term> terms = {
      Term::integer(0),
      Term::integer(-42),
      Term::integer(std::numeric_limits<std::int64_t>::min()),
      Term::integer(std::numeric_limits<std::int64_t>::max()),
      Term::constant(Symbol::intern("cross_left")),
      Term::variable(Symbol::intern("X")),
      Term::string(Symbol::intern("n1")),
      Term::string(Symbol::intern("")),
      Term::string(Symbol::intern("a \"quoted\" \\ back\nslash")),
      Term::string(Symbol::intern("Stra\xc3\x9f"
                                  "e")),
      Term::function(Symbol::intern("f"), {}),
      Term::function(Symbol::intern("f"), {Term::integer(1), Term::string(Symbol::intern("x\"y"))}),
      Term::function(Symbol::intern("g"), {Term::function(Symbol::intern("h"), {Term::constant(Symbol::intern("a"))})}),
      Term::function(Symbol::intern("f"), {Term::binary(BinaryOp::Add, Term::integer(1), Term::integer(2))}),
      tuple({Term::integer(1)}),
      tuple({Term::integer(1), Term::constant(Symbol::intern("b"))}),
      tuple({}),
      Term::binary(BinaryOp::Mod, Term::variable(Symbol::intern("X")), Term::integer(3)),
      Term::unary(UnaryOp::Minus, Term::integer(1)),
      Term::unary(UnaryOp::Absolute, Term::variable(Symbol::intern("Y"))),
      Term::interval(Term::integer(1), Term::integer(3)),
      Term::anonymous(),
      kind(TermKind::Pool, {Term::integer(1), Term::integer(2)}),
      kind(TermKind::Supremum),
      kind(TermKind::Infimum),
      kind(TermKind::MaxInt),
  };
  for (const Term& t : terms) {
    std::string out = "prefix:";
    appendTerm(out, t);
    EXPECT_EQ(out, "prefix:" + dumpTerm(t));
  }
}

}  // namespace
