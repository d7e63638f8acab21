// Comparison heads (clingo) for the targets that have none: DLV, DLV2 and ASP-Core-2.
//
// A disjunct `t1 op t2` holds or fails once the body has bound its variables (a comparison head
// binds nothing), and a rule whose head holds is satisfied. So the comparison moves into the body,
// negated: `q(X) ; X = 1 :- p(X).` is `q(X) :- p(X), X != 1.`, and a head of comparisons only is
// the constraint `:- body, not (t1 op t2)`: `X < 3 :- p(X).` is `:- p(X), X >= 3.`
//
// A choice element that is a comparison counts as one true element when it holds (clingo 5.4.1:
// `{1=1; 2=2} = 2.` is satisfiable; two equal comparison elements count twice; atoms count as a
// set). So the rule splits by which of its k comparison elements hold: for every subset S,
//   L-|S| {atoms} U-|S| :- body, Ci (i in S), not Cj (j not in S).
// A case without atoms left is a constraint when its bounds fail and says nothing otherwise.
#include <fmt/format.h>

#include <algorithm>

#include "backend/EmitContext.h"

namespace humanav::backend::detail {

using namespace ir;

namespace {

constexpr std::size_t kMaxComparisonElements = 8;  // 2^8 cases at most

Literal comparison(CompareOp op, const Term& lhs, const Term& rhs, SourceRange range) {
  Literal l = Literal::ofComparison(Comparison{op, lhs, rhs});
  l.range = range;
  return l;
}

// The comparison a head literal states (a `not` in front negates it).
CompareOp statedOp(const Literal& l) { return l.sign == NafSign::Not ? negate(l.comparison.op) : l.comparison.op; }

// `t - n`, evaluated when t is a number.
Term shifted(const Term& t, std::int64_t n) {
  if (n == 0) return t;
  if (t.kind == TermKind::Integer) return Term::integer(t.value - n, t.range);
  return Term::binary(BinaryOp::Sub, t, Term::integer(n), t.range);
}

// Whether `lhs op rhs` holds for numbers; nullopt when either side is not a number.
std::optional<bool> holds(CompareOp op, const Term& lhs, const Term& rhs) {
  auto a = evaluate(lhs);
  auto b = evaluate(rhs);
  if (!a || !b) return std::nullopt;
  switch (op) {
    case CompareOp::Eq: return *a == *b;
    case CompareOp::Ne: return *a != *b;
    case CompareOp::Lt: return *a < *b;
    case CompareOp::Le: return *a <= *b;
    case CompareOp::Gt: return *a > *b;
    case CompareOp::Ge: return *a >= *b;
  }
  return std::nullopt;
}

std::vector<Rule> disjunction(const Rule& rule, EmitContext& context) {
  Rule out = rule;
  out.head.disjuncts.clear();
  for (const Literal& d : rule.head.disjuncts) {
    if (d.kind != LiteralKind::Comparison) {
      out.head.disjuncts.push_back(d);
      continue;
    }
    if (d.conditional) {
      context.notExpressible(d.range, "a conditional comparison in a rule head");
      return {};
    }
    out.body.push_back(comparison(negate(statedOp(d)), d.comparison.lhs, d.comparison.rhs, d.range));
  }
  if (out.head.disjuncts.empty()) out.head.kind = HeadKind::None;
  return {std::move(out)};
}

// The constraint bodies of a choice without atoms: where `L op n` or `n op U` fails.
void boundViolations(const Rule& rule, const std::vector<Literal>& body, std::int64_t n, std::vector<Rule>& out) {
  const Term count = Term::integer(n);
  auto add = [&](CompareOp op, const Term& lhs, const Term& rhs) {
    std::optional<bool> ok = holds(op, lhs, rhs);
    if (ok && *ok) return;  // the bound holds in this case: nothing to say
    Rule constraint;
    constraint.head.kind = HeadKind::None;
    constraint.head.range = rule.head.range;
    constraint.body = body;
    if (!ok) constraint.body.push_back(comparison(negate(op), lhs, rhs, rule.head.range));
    out.push_back(std::move(constraint));
  };
  if (rule.head.left) add(rule.head.left->op, rule.head.left->term, count);
  if (rule.head.right) add(rule.head.right->op, count, rule.head.right->term);
}

std::vector<Rule> choice(const Rule& rule, EmitContext& context) {
  std::vector<const ChoiceElement*> comparisons;
  std::vector<ChoiceElement> atoms;
  for (const ChoiceElement& e : rule.head.choices) {
    if (!e.comparison) {
      atoms.push_back(e);
      continue;
    }
    if (!e.condition.empty()) {
      context.notExpressible(e.range, "a comparison with a condition as a choice element",
                             "write the condition into the rule body, or one rule per case");
      return {};
    }
    comparisons.push_back(&e);
  }
  // A comparison element may bind variables of its own (`{Y = 1..3; a}` counts three elements);
  // the cases below only express comparisons over the body's variables.
  std::vector<Symbol> body_vars, own;
  for (const Literal& l : rule.body) appendVariables(l, body_vars);
  for (const ChoiceElement* e : comparisons) {
    own.clear();
    appendVariables(e->comparison->lhs, own);
    appendVariables(e->comparison->rhs, own);
    for (Symbol v : own)
      if (std::find(body_vars.begin(), body_vars.end(), v) == body_vars.end()) {
        context.notExpressible(e->range, "a comparison choice element with variables of its own",
                               "bind the variable in the rule body");
        return {};
      }
  }
  if (comparisons.empty()) return {rule};
  if (!rule.head.left && !rule.head.right) {  // without bounds a comparison element changes nothing
    Rule r = rule;
    r.head.choices = std::move(atoms);
    if (r.head.choices.empty()) return {};
    return {std::move(r)};
  }
  if (comparisons.size() > kMaxComparisonElements) {
    context.notExpressible(rule.head.range,
                           fmt::format("a choice with more than {} comparison elements", kMaxComparisonElements));
    return {};
  }
  std::vector<Rule> out;
  const std::size_t k = comparisons.size();
  for (std::size_t mask = 0; mask < (std::size_t{1} << k); ++mask) {
    std::vector<Literal> body = rule.body;
    std::int64_t n = 0;
    for (std::size_t i = 0; i < k; ++i) {
      const Comparison& c = *comparisons[i]->comparison;
      bool holds_here = (mask >> i) & 1U;
      n += holds_here ? 1 : 0;
      body.push_back(comparison(holds_here ? c.op : negate(c.op), c.lhs, c.rhs, comparisons[i]->range));
    }
    if (atoms.empty()) {
      boundViolations(rule, body, n, out);
      continue;
    }
    Rule r = rule;
    r.head.choices = atoms;
    r.body = std::move(body);
    if (r.head.left) r.head.left->term = shifted(r.head.left->term, n);
    if (r.head.right) r.head.right->term = shifted(r.head.right->term, n);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

bool hasComparisonHead(const Rule& rule) {
  for (const Literal& d : rule.head.disjuncts)
    if (d.kind == LiteralKind::Comparison) return true;
  for (const ChoiceElement& e : rule.head.choices)
    if (e.comparison) return true;
  return false;
}

std::vector<Rule> lowerComparisonHeads(const Rule& rule, EmitContext& context) {
  switch (rule.head.kind) {
    case HeadKind::Disjunction: return disjunction(rule, context);
    case HeadKind::Choice: return choice(rule, context);
    default: return {rule};
  }
}

}  // namespace humanav::backend::detail
