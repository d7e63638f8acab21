// Rewrites the IR into what each target family can print, keeping the meaning
// (../shared/DIALECTS.md, "Semantic conversion traps"; docs/emitters.md explains each rewrite).
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "backend/LoweringSupport.h"
#include "backend/StrictLowering.h"

namespace humanav::backend::detail {

using namespace ir;

Literal comparisonLiteral(CompareOp op, Term lhs, Term rhs, SourceRange range) {
  Literal l = Literal::ofComparison(Comparison{op, std::move(lhs), std::move(rhs)});
  l.range = range;
  return l;
}

Literal atomLiteral(const std::string& predicate, std::vector<Term> args, SourceRange range, NafSign sign) {
  Atom a;
  a.predicate = Symbol::intern(predicate);
  a.args = std::move(args);
  a.range = range;
  Literal l = Literal::ofAtom(std::move(a), sign);
  l.range = range;
  return l;
}

Statement ruleStatement(Rule rule, const Statement& like) {
  Statement s;
  s.kind = StatementKind::Rule;
  s.data = std::move(rule);
  s.range = like.range;
  s.features = like.features;
  return s;
}

Statement factStatement(const std::string& predicate, std::vector<Term> args, SourceRange range) {
  Rule rule;
  rule.head.kind = HeadKind::Disjunction;
  rule.head.disjuncts.push_back(atomLiteral(predicate, std::move(args), range));
  Statement s;
  s.kind = StatementKind::Rule;
  s.data = std::move(rule);
  s.range = range;
  return s;
}

Statement signatureShow(const std::string& name, std::size_t arity) {
  Show show;
  show.kind = ShowKind::Signature;
  show.classical_negation = !name.empty() && name[0] == '-';
  show.predicate = Symbol::intern(show.classical_negation ? name.substr(1) : name);
  show.arity = arity;
  Statement s;
  s.kind = StatementKind::Show;
  s.data = std::move(show);
  return s;
}

// ---------------------------------------------------------------- DLV built-ins -> arithmetic

std::vector<Literal> lowerBuiltin(const Literal& l, EmitContext& context, const Term& maxint) {
  const Builtin& b = l.builtin;
  std::vector<Literal> out;
  if (l.sign != NafSign::None) {
    context.notExpressible(l.range, "a negated DLV built-in");
    return out;
  }
  bool bounded = context.maxint.has_value();
  auto domain = [&](const Term& t, std::int64_t low) {
    if (bounded && t.kind != TermKind::Integer && t.kind != TermKind::Anonymous)
      out.push_back(comparisonLiteral(CompareOp::Eq, t, Term::interval(intTerm(low), maxint), l.range));
  };
  auto upper = [&](const Term& t) {
    if (bounded) out.push_back(comparisonLiteral(CompareOp::Le, t, maxint, l.range));
  };
  auto lower = [&](const Term& t) {
    if (bounded) out.push_back(comparisonLiteral(CompareOp::Ge, t, intTerm(0), l.range));
  };
  const std::vector<Term>& a = b.args;
  auto arity = [&](std::size_t n) {
    if (a.size() == n) return true;
    context.notExpressible(l.range, fmt::format("a DLV built-in with {} arguments", a.size()));
    return false;
  };
  switch (b.kind) {
    case BuiltinKind::Int:
      if (!arity(1)) break;
      if (!bounded) {
        context.notExpressible(l.range, "'#int' without a '#maxint = N.' declaration",
                               "DLV takes the bound from -N on its command line; add '#maxint = N.'");
        break;
      }
      out.push_back(comparisonLiteral(CompareOp::Eq, a[0], Term::interval(intTerm(0), maxint), l.range));
      break;
    case BuiltinKind::Succ:
    case BuiltinKind::Prec: {
      if (!arity(2)) break;
      BinaryOp op = b.kind == BuiltinKind::Succ ? BinaryOp::Add : BinaryOp::Sub;
      domain(a[0], 0);
      out.push_back(comparisonLiteral(CompareOp::Eq, a[1], Term::binary(op, a[0], intTerm(1)), l.range));
      if (b.kind == BuiltinKind::Succ)
        upper(a[1]);
      else
        lower(a[1]);
      break;
    }
    case BuiltinKind::Plus:
    case BuiltinKind::Times: {
      if (!arity(3)) break;
      BinaryOp op = b.kind == BuiltinKind::Plus ? BinaryOp::Add : BinaryOp::Mul;
      domain(a[0], 0);
      domain(a[1], 0);
      out.push_back(comparisonLiteral(CompareOp::Eq, a[2], Term::binary(op, a[0], a[1]), l.range));
      upper(a[2]);
      break;
    }
    case BuiltinKind::Mod:
      if (!arity(3)) break;
      domain(a[0], 0);
      domain(a[1], 1);
      out.push_back(comparisonLiteral(CompareOp::Eq, a[2], Term::binary(BinaryOp::Mod, a[0], a[1]), l.range));
      break;
    case BuiltinKind::Absdiff:
      if (!arity(3)) break;
      domain(a[0], 0);
      domain(a[1], 0);
      out.push_back(comparisonLiteral(
          CompareOp::Eq, a[2], Term::unary(UnaryOp::Absolute, Term::binary(BinaryOp::Sub, a[0], a[1])), l.range));
      break;
    case BuiltinKind::Rand:
      context.notExpressible(l.range, "the DLV built-in '#rand'", "a random choice has no deterministic counterpart");
      break;
  }
  return out;
}

std::vector<Literal> lowerBuiltins(const std::vector<Literal>& literals, EmitContext& context, const Term& maxint) {
  std::vector<Literal> out;
  for (const Literal& l : literals) {
    if (l.kind == LiteralKind::Builtin) {
      for (Literal& r : lowerBuiltin(l, context, maxint)) out.push_back(std::move(r));
      continue;
    }
    Literal copy = l;
    copy.condition = lowerBuiltins(l.condition, context, maxint);
    if (copy.kind == LiteralKind::Aggregate)
      for (AggregateElement& e : copy.aggregate.elements) e.condition = lowerBuiltins(e.condition, context, maxint);
    out.push_back(std::move(copy));
  }
  return out;
}

void nameAnonymous(Term& t, VariableNames& vars) {
  if (t.kind == TermKind::Anonymous) {
    SourceRange r = t.range;
    t = vars.fresh("Anon");
    t.range = r;
  }
  for (Term& a : t.args) nameAnonymous(a, vars);
}

Statement weakFromDlv(const Statement& s, EmitContext& context, const Term& maxint, std::optional<std::int64_t> tag) {
  WeakConstraint w = s.as<WeakConstraint>();
  VariableNames vars;
  vars.reserveFrom(w.body);
  for (Literal& l : w.body)
    if (l.kind == LiteralKind::Atom && l.sign == NafSign::None && !l.conditional)
      for (Term& t : l.atom.args) nameAnonymous(t, vars);
  w.body = lowerBuiltins(w.body, context, maxint);
  std::vector<Term> tuple;
  if (tag) tuple.push_back(intTerm(*tag));
  for (Symbol v : globalVariables(w.body)) tuple.push_back(varTerm(v));
  w.terms = std::move(tuple);
  if (!w.level) w.level = intTerm(1);  // DLV's default level; clingo's would be 0
  w.dlv_style = false;
  Statement out = s;
  out.data = std::move(w);
  return out;
}

std::size_t countDlvWeak(const Program& program) {
  std::size_t n = 0;
  for (const Statement& s : program.statements)
    if (s.kind == StatementKind::WeakConstraint && s.as<WeakConstraint>().dlv_style) ++n;
  return n;
}

Statement showForQuery(const Statement& s, EmitResult& result) {
  const Atom& a = s.as<Query>().atom;
  result.has_query = true;
  result.shown.push_back(fmt::format("{}{}/{}", a.classical_negation ? "-" : "", a.predicate.str(), a.arity()));
  std::vector<Symbol> seen;
  bool all_distinct_variables = true;
  for (const Term& t : a.args) {
    if (t.kind != TermKind::Variable || std::find(seen.begin(), seen.end(), t.name) != seen.end())
      all_distinct_variables = false;
    else
      seen.push_back(t.name);
  }
  Show show;
  if (all_distinct_variables) {
    show.kind = ShowKind::Signature;
    show.predicate = a.predicate;
    show.arity = a.arity();
    show.classical_negation = a.classical_negation;
  } else {
    show.kind = ShowKind::Term;
    show.term = a.args.empty() ? Term::constant(a.predicate) : Term::function(a.predicate, a.args);
    if (a.classical_negation) show.term = Term::unary(UnaryOp::Minus, show.term);
    show.body.push_back(Literal::ofAtom(a));
  }
  Statement out;
  out.kind = StatementKind::Show;
  out.data = std::move(show);
  out.range = s.range;
  return out;
}

// ================================================================ clingo

std::vector<Lowered> lowerForClingo(EmitContext& context, EmitResult& result) {
  std::vector<Lowered> out;
  Term maxint;
  maxint.kind = TermKind::MaxInt;
  bool several_weak = countDlvWeak(context.program) > 1;
  std::int64_t weak_tag = 0;
  // DLV's integers are 0..#maxint: a DLV program's arithmetic keeps that bound (MaxintBounds.cc).
  const bool bound_arithmetic = context.program.dialect == Dialect::Dlv && context.maxint.has_value();
  bool auxiliary = false;  // the output has predicates that the program does not
  const bool declared = std::any_of(context.program.statements.begin(), context.program.statements.end(),
                                    [](const Statement& s) { return s.kind == StatementKind::MaxInt; });
  if (context.options.maxint && !declared &&
      !context.options.maxint_declared_elsewhere) {  // --maxint N: DLV's -N=N, declared in the output
    Statement decl;
    decl.kind = StatementKind::MaxInt;
    decl.data = MaxIntDecl{*context.options.maxint};
    out.push_back(Lowered{decl, {}, {}, {}});
  }
  for (const Statement& original : context.program.statements) {
    context.current = original.range;
    bool failed_before = context.failed;
    context.failed = false;
    // #times has no clingo counterpart: its rule becomes a recursive product (TimesProduct.cc).
    std::vector<Statement> pieces{original};
    if (hasTimesAggregate(original)) {
      pieces = lowerTimes(original, context);
      auxiliary = true;
    }
    std::vector<Lowered> done;
    for (const Statement& s : pieces) {
      Lowered lowered{s, original.range, {}, {}};
      // The product's own rules are not DLV arithmetic: only the program's rule is bounded.
      if (bound_arithmetic && &s == &pieces.back()) boundDlvArithmetic(lowered.statement, maxint);
      switch (s.kind) {
        case StatementKind::Rule: {
          Rule& r = lowered.statement.as<Rule>();
          r.body = lowerBuiltins(r.body, context, maxint);
          for (Literal& d : r.head.disjuncts) d.condition = lowerBuiltins(d.condition, context, maxint);
          for (ChoiceElement& c : r.head.choices) c.condition = lowerBuiltins(c.condition, context, maxint);
          break;
        }
        case StatementKind::WeakConstraint: {
          WeakConstraint& w = lowered.statement.as<WeakConstraint>();
          if (w.dlv_style) {
            ++weak_tag;
            lowered.statement =
                weakFromDlv(lowered.statement, context, maxint, several_weak ? std::optional(weak_tag) : std::nullopt);
          } else {
            w.body = lowerBuiltins(w.body, context, maxint);
          }
          break;
        }
        case StatementKind::Query: lowered.statement = showForQuery(s, result); break;
        default: break;
      }
      done.push_back(std::move(lowered));
    }
    if (!done.empty()) {
      done.front().comments = original.comments;
      done.front().trailing_comments = original.trailing_comments;
    }
    // A statement with a refused part is left out whole, never printed half-translated.
    if (!context.failed)
      for (Lowered& l : done) out.push_back(std::move(l));
    context.failed = context.failed || failed_before;
  }
  // Auxiliary predicates stay hidden: show the program's own ones (unless its #show already hides).
  const bool hides =
      std::any_of(context.program.statements.begin(), context.program.statements.end(), [](const Statement& s) {
        return s.kind == StatementKind::Query || (s.kind == StatementKind::Show && s.as<Show>().kind != ShowKind::Term);
      });
  if (auxiliary && !hides)
    for (const auto& [name, arity] : context.names.signatures())
      out.push_back(Lowered{signatureShow(name, arity), {}, {}, {}});
  return out;
}

// ================================================================ DLV and ASP-Core-2

namespace {

std::vector<Lowered> lowerStrict(EmitContext& context, EmitResult& result) {
  StrictLowering lowering(context, result);
  std::vector<Lowered> body = lowering.run();
  // Range predicates first, so a reader sees the domains before their uses.
  std::vector<Lowered> out;
  for (Statement& s : lowering.takeRangeFacts()) {
    SourceRange r = s.range;
    out.push_back(Lowered{std::move(s), r, {}, {}});
  }
  for (Lowered& l : body) out.push_back(std::move(l));
  return out;
}
}  // namespace

std::vector<Lowered> lowerForDlv(EmitContext& context, EmitResult& result) { return lowerStrict(context, result); }
std::vector<Lowered> lowerForCore2(EmitContext& context, EmitResult& result) { return lowerStrict(context, result); }

}  // namespace humanav::backend::detail
