#include "ir/Ir.h"

#include "ir/Visitor.h"

namespace humanav::ir {

Term Term::integer(std::int64_t v, SourceRange r) {
  Term t;
  t.kind = TermKind::Integer;
  t.value = v;
  t.range = r;
  return t;
}
Term Term::constant(Symbol s, SourceRange r) {
  Term t;
  t.kind = TermKind::Constant;
  t.name = s;
  t.range = r;
  return t;
}
Term Term::variable(Symbol s, SourceRange r) {
  Term t;
  t.kind = TermKind::Variable;
  t.name = s;
  t.range = r;
  return t;
}
Term Term::string(Symbol s, SourceRange r) {
  Term t;
  t.kind = TermKind::String;
  t.name = s;
  t.range = r;
  return t;
}
Term Term::function(Symbol s, std::vector<Term> args, SourceRange r) {
  Term t;
  t.kind = TermKind::Function;
  t.name = s;
  t.args = std::move(args);
  t.range = r;
  return t;
}
Term Term::binary(BinaryOp op, Term lhs, Term rhs, SourceRange r) {
  Term t;
  t.kind = TermKind::Binary;
  t.binary_op = op;
  t.args.push_back(std::move(lhs));
  t.args.push_back(std::move(rhs));
  t.range = r;
  return t;
}
Term Term::unary(UnaryOp op, Term arg, SourceRange r) {
  Term t;
  t.kind = TermKind::Unary;
  t.unary_op = op;
  t.args.push_back(std::move(arg));
  t.range = r;
  return t;
}
Term Term::interval(Term lo, Term hi, SourceRange r) {
  Term t;
  t.kind = TermKind::Interval;
  t.args.push_back(std::move(lo));
  t.args.push_back(std::move(hi));
  t.range = r;
  return t;
}
Term Term::anonymous(SourceRange r) {
  Term t;
  t.kind = TermKind::Anonymous;
  t.range = r;
  return t;
}

bool Term::isGround() const {
  if (kind == TermKind::Variable || kind == TermKind::Anonymous) return false;
  for (const Term& a : args)
    if (!a.isGround()) return false;
  return true;
}

bool operator==(const Term& a, const Term& b) {
  if (a.kind != b.kind || a.args.size() != b.args.size()) return false;
  switch (a.kind) {
    case TermKind::Integer: return a.value == b.value;
    case TermKind::Unary:
      if (a.unary_op != b.unary_op) return false;
      break;
    case TermKind::Binary:
      if (a.binary_op != b.binary_op) return false;
      break;
    default:
      if (a.name != b.name) return false;
  }
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (!(a.args[i] == b.args[i])) return false;
  return true;
}

CompareOp flip(CompareOp op) {
  switch (op) {
    case CompareOp::Lt: return CompareOp::Gt;
    case CompareOp::Le: return CompareOp::Ge;
    case CompareOp::Gt: return CompareOp::Lt;
    case CompareOp::Ge: return CompareOp::Le;
    default: return op;
  }
}

CompareOp negate(CompareOp op) {
  switch (op) {
    case CompareOp::Eq: return CompareOp::Ne;
    case CompareOp::Ne: return CompareOp::Eq;
    case CompareOp::Lt: return CompareOp::Ge;
    case CompareOp::Le: return CompareOp::Gt;
    case CompareOp::Gt: return CompareOp::Le;
    case CompareOp::Ge: return CompareOp::Lt;
  }
  return op;
}

Literal Literal::ofAtom(Atom a, NafSign sign) {
  Literal l;
  l.kind = LiteralKind::Atom;
  l.sign = sign;
  l.range = a.range;
  l.atom = std::move(a);
  return l;
}

Literal Literal::ofComparison(Comparison c) {
  Literal l;
  l.kind = LiteralKind::Comparison;
  l.range = SourceRange::join(c.lhs.range, c.rhs.range);
  l.comparison = std::move(c);
  return l;
}

std::string_view statementKindName(StatementKind kind) {
  switch (kind) {
    case StatementKind::Rule: return "rule";
    case StatementKind::WeakConstraint: return "weak-constraint";
    case StatementKind::Optimize: return "optimize";
    case StatementKind::Query: return "query";
    case StatementKind::Show: return "show";
    case StatementKind::Const: return "const";
    case StatementKind::MaxInt: return "maxint";
    case StatementKind::Include: return "include";
    case StatementKind::Program: return "program";
    case StatementKind::External: return "external";
    case StatementKind::Heuristic: return "heuristic";
    case StatementKind::Defined: return "defined";
    case StatementKind::ProjectSignature: return "project-signature";
    case StatementKind::ProjectAtom: return "project-atom";
    case StatementKind::Edge: return "edge";
    case StatementKind::Script: return "script";
  }
  return "unknown";
}

// ---------------------------------------------------------------- traversal

void forEachAtom(const Statement& s, const std::function<void(const Atom&, bool in_head, bool positive)>& f) {
  visit(s, [&](const Atom& a, const Occurrence& o) { f(a, o.head, o.positive); });
}

namespace {

using TermVisitor = std::function<void(const Term&)>;

void termsOfAtom(const Atom& a, const TermVisitor& f) {
  for (const Term& t : a.args) f(t);
}
void termsOfGuard(const std::optional<Guard>& g, const TermVisitor& f) {
  if (g) f(g->term);
}
void termsOfLiterals(const std::vector<Literal>& ls, const TermVisitor& f);
void termsOfLiteral(const Literal& l, const TermVisitor& f) {
  switch (l.kind) {
    case LiteralKind::Atom: termsOfAtom(l.atom, f); break;
    case LiteralKind::Comparison:
      f(l.comparison.lhs);
      f(l.comparison.rhs);
      break;
    case LiteralKind::Builtin:
      for (const Term& t : l.builtin.args) f(t);
      break;
    case LiteralKind::Aggregate:
      termsOfGuard(l.aggregate.left, f);
      termsOfGuard(l.aggregate.right, f);
      for (const AggregateElement& e : l.aggregate.elements) {
        for (const Term& t : e.tuple) f(t);
        termsOfLiterals(e.condition, f);
      }
      break;
    case LiteralKind::Boolean: break;
  }
  termsOfLiterals(l.condition, f);
}
void termsOfLiterals(const std::vector<Literal>& ls, const TermVisitor& f) {
  for (const Literal& l : ls) termsOfLiteral(l, f);
}

}  // namespace

void forEachTerm(const Statement& s, const std::function<void(const Term&)>& f) {
  switch (s.kind) {
    case StatementKind::Rule: {
      const Rule& r = s.as<Rule>();
      termsOfGuard(r.head.left, f);
      termsOfGuard(r.head.right, f);
      termsOfLiterals(r.head.disjuncts, f);
      for (const ChoiceElement& c : r.head.choices) {
        if (c.comparison) {
          f(c.comparison->lhs);
          f(c.comparison->rhs);
        } else {
          termsOfAtom(c.atom, f);
        }
        termsOfLiterals(c.condition, f);
      }
      for (const HeadAggregateElement& e : r.head.head_aggregate_elements) {
        for (const Term& t : e.tuple) f(t);
        termsOfLiteral(e.literal, f);
        termsOfLiterals(e.condition, f);
      }
      termsOfLiterals(r.body, f);
      break;
    }
    case StatementKind::WeakConstraint: {
      const WeakConstraint& w = s.as<WeakConstraint>();
      termsOfLiterals(w.body, f);
      f(w.weight);
      if (w.level) f(*w.level);
      for (const Term& t : w.terms) f(t);
      break;
    }
    case StatementKind::Optimize:
      for (const auto& e : s.as<Optimize>().elements) {
        f(e.weight);
        if (e.level) f(*e.level);
        for (const Term& t : e.terms) f(t);
        termsOfLiterals(e.condition, f);
      }
      break;
    case StatementKind::Query: termsOfAtom(s.as<Query>().atom, f); break;
    case StatementKind::Show: {
      const Show& sh = s.as<Show>();
      if (sh.kind == ShowKind::Term) f(sh.term);
      termsOfLiterals(sh.body, f);
      break;
    }
    case StatementKind::Const: f(s.as<Const>().value); break;
    case StatementKind::External: {
      const ExternalDecl& e = s.as<ExternalDecl>();
      termsOfAtom(e.atom, f);
      termsOfLiterals(e.body, f);
      if (e.value) f(*e.value);
      break;
    }
    case StatementKind::Heuristic: {
      const HeuristicDecl& h = s.as<HeuristicDecl>();
      termsOfAtom(h.atom, f);
      termsOfLiterals(h.body, f);
      f(h.weight);
      if (h.priority) f(*h.priority);
      f(h.modifier);
      break;
    }
    case StatementKind::ProjectAtom: {
      const ProjectAtom& p = s.as<ProjectAtom>();
      termsOfAtom(p.atom, f);
      termsOfLiterals(p.body, f);
      break;
    }
    case StatementKind::Edge: {
      const EdgeDecl& e = s.as<EdgeDecl>();
      for (const auto& [u, v] : e.edges) {
        f(u);
        f(v);
      }
      termsOfLiterals(e.body, f);
      break;
    }
    default: break;
  }
}

void forEachVariable(const Term& term, const std::function<void(const Term&)>& f) {
  if (term.kind == TermKind::Variable || term.kind == TermKind::Anonymous) f(term);
  for (const Term& a : term.args) forEachVariable(a, f);
}

}  // namespace humanav::ir
