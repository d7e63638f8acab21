// Choice rules for classic DLV, which has none.
//
// An aggregate whose truth can only grow with more true atoms: `#count{...} >= L`. Through any
// other aggregate (an upper bound, `=`, `#sum`, `not`), a disjunction's minimality (DLV's FLP
// semantics) and a choice's support (clingo's) can tell different models apart, as in
// gringo's reify/example1.lp (`1 {p; t} :- 1 {r; s; not t} 2.`); such rules are refused.
//
// Each element `a : c` of `L {e1; ...; en} U :- B.` becomes `a v hv_not_a :- c, B.` with a fresh
// complement atom hv_not_a (same arguments) that no other rule mentions: minimality keeps exactly
// one side true, so `a` is chosen freely, as in the choice rule (the standard translation of a
// choice into disjunction). The bounds count the true atoms of the element set, as clingo does:
// `:- B, #count{a : a, c; ...} < L.` and `:- B, #count{a : a, c; ...} > U.` (the DLV lowering
// turns a several-element count into a projection).
#include <fmt/format.h>

#include "backend/EmitContext.h"

namespace humanav::backend::detail {

using namespace ir;

namespace {

bool plainName(std::string_view name) {
  if (name.empty() || name[0] < 'a' || name[0] > 'z') return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// `a(1..3)` in a choice is three elements: the interval becomes a variable with the condition
// `V = 1..3`, so that the atom and its complement share it.
Term liftIntervals(const Term& t, std::vector<Literal>& condition, VariableNames& vars) {
  if (t.kind == TermKind::Interval) {
    Term v = vars.fresh("C");
    Literal l = Literal::ofComparison(Comparison{CompareOp::Eq, v, t});
    l.range = t.range;
    condition.push_back(std::move(l));
    return v;
  }
  Term copy = t;
  for (Term& a : copy.args) a = liftIntervals(a, condition, vars);
  return copy;
}

bool monotoneAggregate(const Literal& l) {
  const Aggregate& a = l.aggregate;
  if (l.sign != NafSign::None || a.function != AggregateFunction::Count) return false;
  bool left_lower = a.left && (a.left->op == CompareOp::Le || a.left->op == CompareOp::Lt);
  bool right_lower = a.right && (a.right->op == CompareOp::Ge || a.right->op == CompareOp::Gt);
  return (left_lower && !a.right) || (right_lower && !a.left);
}

bool monotoneAggregates(const std::vector<Literal>& literals) {
  for (const Literal& l : literals)
    if (l.kind == LiteralKind::Aggregate && !monotoneAggregate(l)) return false;
  return true;
}

}  // namespace

std::vector<Rule> choiceAsDisjunction(const Rule& rule, EmitContext& context,
                                      std::map<std::string, std::string>& complements) {
  std::vector<Rule> out;
  bool monotone = monotoneAggregates(rule.body);
  for (const ChoiceElement& e : rule.head.choices) monotone = monotone && monotoneAggregates(e.condition);
  if (!monotone) {
    context.notExpressible(rule.head.range, "a choice rule whose body has an aggregate other than '#count{...} >= n'",
                           "classic DLV has no choice rules, and a disjunction through such an aggregate can "
                           "have other answer sets; emit for DLV2, which has choice rules");
    return {};
  }
  Aggregate count;
  count.function = AggregateFunction::Count;
  VariableNames vars;
  vars.reserveFrom(rule.body);
  for (const ChoiceElement& e : rule.head.choices) {
    for (const Term& t : e.atom.args) vars.reserveFrom(t);
    vars.reserveFrom(e.condition);
  }
  for (const ChoiceElement& written : rule.head.choices) {
    ChoiceElement e = written;
    std::vector<Literal> ranges;
    for (Term& t : e.atom.args) t = liftIntervals(t, ranges, vars);
    e.condition.insert(e.condition.begin(), ranges.begin(), ranges.end());
    if (e.comparison) {  // lowerComparisonHeads() has removed these
      context.notExpressible(e.range, "a comparison as a choice element");
      return {};
    }
    std::string key =
        fmt::format("{}{}/{}", e.atom.classical_negation ? "-" : "", e.atom.predicate.str(), e.atom.arity());
    auto it = complements.find(key);
    if (it == complements.end()) {
      std::string base = "hv_not_";
      if (e.atom.classical_negation) base += "neg_";
      base += plainName(e.atom.predicate.str()) ? std::string(e.atom.predicate.str()) : std::string("atom");
      it = complements.emplace(key, context.names.freshPredicate(base)).first;
    }
    Atom complement;
    complement.predicate = Symbol::intern(it->second);
    complement.args = e.atom.args;
    complement.range = e.range;

    Rule r;
    r.head.kind = HeadKind::Disjunction;
    r.head.range = e.range;
    Literal chosen = Literal::ofAtom(e.atom);
    chosen.range = e.range;
    Literal other = Literal::ofAtom(complement);
    other.range = e.range;
    r.head.disjuncts = {chosen, other};
    r.body = e.condition;
    for (const Literal& l : rule.body) r.body.push_back(l);
    out.push_back(std::move(r));

    AggregateElement element;
    element.range = e.range;
    element.tuple.push_back(atomAsTerm(e.atom));
    element.condition.push_back(chosen);
    for (const Literal& c : e.condition) element.condition.push_back(c);
    count.elements.push_back(std::move(element));
  }
  // A bound is violated where its negation holds.
  auto constraint = [&](std::optional<Guard> left, std::optional<Guard> right) {
    Rule c;
    c.head.kind = HeadKind::None;
    c.head.range = rule.head.range;
    c.body = rule.body;
    Literal l;
    l.kind = LiteralKind::Aggregate;
    l.range = rule.head.range;
    l.aggregate = count;
    l.aggregate.left = std::move(left);
    l.aggregate.right = std::move(right);
    c.body.push_back(std::move(l));
    out.push_back(std::move(c));
  };
  // A count is never negative, and DLV cannot write a negative bound (its integers are 0..#maxint):
  // a lower bound below 0 (`-1 < {...}`, left after comparison heads shift the bounds) always
  // holds and needs no constraint; an upper bound below 0 never holds, so the body alone is refused.
  auto negativeInteger = [](const Guard& g) { return g.term.kind == TermKind::Integer && g.term.value < 0; };
  if (rule.head.left) {
    const Guard& g = *rule.head.left;
    bool lower = g.op == CompareOp::Lt || g.op == CompareOp::Le;
    if (!(negativeInteger(g) && lower)) constraint(Guard{negate(g.op), g.term}, std::nullopt);
  }
  if (rule.head.right) {
    const Guard& g = *rule.head.right;
    bool upper = g.op == CompareOp::Lt || g.op == CompareOp::Le;
    if (negativeInteger(g) && upper) {
      Rule c;
      c.head.kind = HeadKind::None;
      c.head.range = rule.head.range;
      c.body = rule.body;
      out.push_back(std::move(c));
    } else {
      constraint(std::nullopt, Guard{negate(g.op), g.term});
    }
  }
  return out;
}

}  // namespace humanav::backend::detail
