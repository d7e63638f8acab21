// DLV's integers are 0..#maxint: an arithmetic built-in whose result falls outside that range is
// false (DLV manual, "Arithmetic built-in predicates"; `Z = X + Y` is `+(X,Y,Z)` written infix).
// clingo's arithmetic is unbounded, so a program read as DLV, emitted for clingo under a known
// #maxint (the program's `#maxint = N.` or --maxint N), gets `0 <= E, E <= maxint` for every
// arithmetic result E in a positive literal or a head atom: `C = C1 + C2` under #maxint = 20 stops
// at 20 instead of grounding forever. The prefix built-ins (+(X,Y,Z), #succ, ...) are bounded where
// they are lowered (Lowering.cc, lowerBuiltin).
#include <algorithm>

#include "backend/EmitContext.h"

namespace humanav::backend::detail {

using namespace ir;

namespace {

bool isArithmetic(const Term& t) {
  if (t.kind == TermKind::Unary) return t.unary_op == UnaryOp::Minus && t.args[0].kind != TermKind::Integer;
  if (t.kind != TermKind::Binary) return false;
  switch (t.binary_op) {
    case BinaryOp::Add:
    case BinaryOp::Sub:
    case BinaryOp::Mul:
    case BinaryOp::Div:
    case BinaryOp::Mod: return true;
    default: return false;
  }
}

// Every arithmetic subterm with a variable, innermost first (each step of DLV's evaluation).
void collect(const Term& t, std::vector<Term>& out) {
  for (const Term& a : t.args) collect(a, out);
  if (isArithmetic(t) && !t.isGround() && std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
}

void bounds(const std::vector<Term>& results, const Term& maxint, std::vector<Literal>& out, SourceRange range) {
  for (const Term& e : results) {
    Literal low = Literal::ofComparison(Comparison{CompareOp::Ge, e, Term::integer(0)});
    Literal high = Literal::ofComparison(Comparison{CompareOp::Le, e, maxint});
    low.range = high.range = range;
    out.push_back(std::move(low));
    out.push_back(std::move(high));
  }
}

std::vector<Literal> boundLiterals(const std::vector<Literal>& in, const Term& maxint) {
  std::vector<Literal> out;
  for (const Literal& l : in) {
    Literal copy = l;
    if (copy.kind == LiteralKind::Aggregate)
      for (AggregateElement& e : copy.aggregate.elements) e.condition = boundLiterals(e.condition, maxint);
    if (copy.conditional) copy.condition = boundLiterals(copy.condition, maxint);
    std::vector<Term> results;
    if (l.sign == NafSign::None && !l.conditional) {
      if (l.kind == LiteralKind::Comparison) {
        collect(l.comparison.lhs, results);
        collect(l.comparison.rhs, results);
      } else if (l.kind == LiteralKind::Atom) {
        for (const Term& t : l.atom.args) collect(t, results);
      }
    }
    out.push_back(std::move(copy));
    bounds(results, maxint, out, l.range);
  }
  return out;
}

}  // namespace

void boundDlvArithmetic(Statement& s, const Term& maxint) {
  if (s.kind == StatementKind::WeakConstraint) {
    WeakConstraint& w = s.as<WeakConstraint>();
    w.body = boundLiterals(w.body, maxint);
    return;
  }
  if (s.kind != StatementKind::Rule) return;
  Rule& r = s.as<Rule>();
  r.body = boundLiterals(r.body, maxint);
  std::vector<Term> results;
  for (const Literal& d : r.head.disjuncts)
    if (d.kind == LiteralKind::Atom && !d.conditional)
      for (const Term& t : d.atom.args) collect(t, results);
  bounds(results, maxint, r.body, r.head.range);
}

}  // namespace humanav::backend::detail
