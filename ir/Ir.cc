#include "ir/Ir.h"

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

namespace {
using AtomVisitor = std::function<void(const Atom&, bool in_head, bool positive)>;

void visitLiterals(const std::vector<Literal>& literals, bool in_head, const AtomVisitor& f);

void visitLiteral(const Literal& l, bool in_head, const AtomVisitor& f) {
  bool positive = l.sign == NafSign::None;
  switch (l.kind) {
    case LiteralKind::Atom: f(l.atom, in_head, positive); break;
    case LiteralKind::Aggregate:
      for (const AggregateElement& e : l.aggregate.elements) visitLiterals(e.condition, false, f);
      break;
    default: break;
  }
  visitLiterals(l.condition, false, f);
}

void visitLiterals(const std::vector<Literal>& literals, bool in_head, const AtomVisitor& f) {
  for (const Literal& l : literals) visitLiteral(l, in_head, f);
}
}  // namespace

void forEachAtom(const Statement& s, const AtomVisitor& f) {
  switch (s.kind) {
    case StatementKind::Rule: {
      const Rule& r = s.as<Rule>();
      visitLiterals(r.head.disjuncts, true, f);
      for (const ChoiceElement& c : r.head.choices) {
        if (!c.comparison) f(c.atom, true, true);
        visitLiterals(c.condition, false, f);
      }
      for (const HeadAggregateElement& e : r.head.head_aggregate_elements) {
        visitLiteral(e.literal, true, f);
        visitLiterals(e.condition, false, f);
      }
      visitLiterals(r.body, false, f);
      break;
    }
    case StatementKind::WeakConstraint: visitLiterals(s.as<WeakConstraint>().body, false, f); break;
    case StatementKind::Optimize:
      for (const auto& e : s.as<Optimize>().elements) visitLiterals(e.condition, false, f);
      break;
    case StatementKind::Query: f(s.as<Query>().atom, false, true); break;
    case StatementKind::Show: visitLiterals(s.as<Show>().body, false, f); break;
    case StatementKind::External: {
      const ExternalDecl& e = s.as<ExternalDecl>();
      f(e.atom, true, true);
      visitLiterals(e.body, false, f);
      break;
    }
    case StatementKind::Heuristic: {
      const HeuristicDecl& h = s.as<HeuristicDecl>();
      f(h.atom, false, true);
      visitLiterals(h.body, false, f);
      break;
    }
    case StatementKind::ProjectAtom: {
      const ProjectAtom& p = s.as<ProjectAtom>();
      f(p.atom, false, true);
      visitLiterals(p.body, false, f);
      break;
    }
    case StatementKind::Edge: visitLiterals(s.as<EdgeDecl>().body, false, f); break;
    default: break;
  }
}

void forEachVariable(const Term& term, const std::function<void(const Term&)>& f) {
  if (term.kind == TermKind::Variable || term.kind == TermKind::Anonymous) f(term);
  for (const Term& a : term.args) forEachVariable(a, f);
}

}  // namespace humanav::ir
