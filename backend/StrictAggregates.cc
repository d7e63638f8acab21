// StrictLowering: aggregates.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "backend/StrictLowering.h"
#include "ir/Unpool.h"

namespace humanav::backend::detail {

bool StrictLowering::directAggregateOk(const Aggregate& a) {
  if (a.elements.size() != 1) return false;
  const AggregateElement& e = a.elements[0];
  if (e.tuple.empty()) return false;
  for (const Term& t : e.tuple)
    if (t.kind != TermKind::Variable) return false;
  for (const Literal& c : e.condition)
    if (c.kind == LiteralKind::Aggregate || c.conditional) return false;
  return true;
}

void StrictLowering::aggregate(const Literal& l, std::size_t index, std::vector<Literal>& out, VariableNames& vars,
                               SourceRange range, const Rule* rule, const std::vector<Literal>& siblings) {
  Literal copy = l;
  Aggregate& a = copy.aggregate;
  if (a.function == AggregateFunction::SumPlus) {
    context_.notExpressible(l.range, "the aggregate #sum+",
                            "#sum+ ignores negative weights; no DLV aggregate does that");
    body_ok_ = false;
    return;
  }
  if (a.function == AggregateFunction::Times && !dlv_) {
    context_.notExpressible(l.range, "the aggregate #times");
    body_ok_ = false;
    return;
  }
  // A literal `p(1..3)` counted as itself: one interval variable serves tuple and condition.
  for (AggregateElement& e : a.elements) {
    if (!isLiteralForm(e)) continue;
    Literal& lit = e.condition[0];
    bool positive = lit.sign == NafSign::None;
    std::vector<Literal> ranges;
    for (Term& t : lit.atom.args) t = intervalsLifted(constantsSubstituted(t), ranges, vars);
    e.tuple[0] = atomAsTerm(lit.atom);
    for (Literal& r : ranges) e.condition.insert(positive ? e.condition.end() : e.condition.begin(), std::move(r));
  }
  std::vector<Literal> lifts;
  if (a.left) a.left->term = simpleOrLift(a.left->term, lifts, vars);
  if (a.right) a.right->term = simpleOrLift(a.right->term, lifts, vars);
  if (dlv_) {
    // DLV guards have no `!=`: `#f{...} != t` is `not #f{...} = t`.
    bool left_ne = a.left && a.left->op == CompareOp::Ne;
    bool right_ne = a.right && a.right->op == CompareOp::Ne;
    if (left_ne || right_ne) {
      if (a.left && a.right) {
        context_.notExpressible(l.range, "an aggregate with '!=' and a second guard");
        body_ok_ = false;
        return;
      }
      (left_ne ? a.left : a.right)->op = CompareOp::Eq;
      copy.sign = copy.sign == NafSign::None ? NafSign::Not : NafSign::None;
    }
    if (!directAggregateOk(a)) {
      if (!projectAggregate(copy, index, vars, range, rule, siblings)) {
        body_ok_ = false;
        return;
      }
    } else {
      VariableNames inner = vars;
      a.elements[0].condition = literals(a.elements[0].condition, inner, range);
    }
  } else {
    for (AggregateElement& e : a.elements) {
      for (Term& t : e.tuple) t = bodyTerm(t, e.condition, vars);
      e.condition = literals(e.condition, vars, range);
    }
  }
  // Guards' bindings come before the aggregate so that DLV sees them bound.
  for (Literal& x : lifts) out.push_back(std::move(x));
  out.push_back(std::move(copy));
}

// One DLV symbolic set cannot hold several elements or constant terms: the elements are unioned
// into an auxiliary predicate first. Tuples keep clingo's set semantics: equal tuples from
// different elements count once, tuples of different lengths stay apart by a length tag.
bool StrictLowering::projectAggregate(Literal& l, std::size_t index, VariableNames& vars, SourceRange range,
                                      const Rule* rule, const std::vector<Literal>& siblings) {
  Aggregate& a = l.aggregate;
  // Variables shared with the rest of the rule are the aggregate's global variables.
  std::vector<Symbol> outside;
  for (std::size_t i = 0; i < siblings.size(); ++i)
    if (i != index) appendVariables(siblings[i], outside);
  if (rule)
    for (const Literal& d : rule->head.disjuncts) appendVariables(d, outside);
  if (a.left) appendVariables(a.left->term, outside);
  if (a.right) appendVariables(a.right->term, outside);
  std::vector<Symbol> inside;
  for (const AggregateElement& e : a.elements) {
    for (const Term& t : e.tuple) appendVariables(t, inside);
    for (const Literal& c : e.condition) appendVariables(c, inside);
  }
  std::vector<Symbol> globals;
  for (Symbol v : inside)
    if (std::find(outside.begin(), outside.end(), v) != outside.end()) globals.push_back(v);
  // The projection rules need the globals bound: take the positive atoms of the rule that bind them.
  std::vector<Literal> domain;
  if (!globals.empty()) {
    std::vector<Symbol> bound_vars;
    std::vector<bool> taken(siblings.size(), false);
    for (std::size_t i = 0; i < siblings.size(); ++i) {
      const Literal& s = siblings[i];
      if (s.kind == LiteralKind::Atom && s.sign == NafSign::None && !s.conditional) {
        domain.push_back(s);
        appendVariables(s, bound_vars);
        taken[i] = true;
      }
    }
    for (bool changed = true; changed;) {  // assignments `X = t` over bound variables bind X
      changed = false;
      for (std::size_t i = 0; i < siblings.size(); ++i) {
        const Literal& s = siblings[i];
        if (taken[i] || s.kind != LiteralKind::Comparison || s.sign != NafSign::None) continue;
        std::vector<Symbol> sv;
        appendVariables(s, sv);
        std::size_t unbound = 0;
        for (Symbol v : sv) unbound += std::find(bound_vars.begin(), bound_vars.end(), v) == bound_vars.end();
        if (unbound == 0 || (unbound == 1 && s.comparison.op == CompareOp::Eq)) {
          domain.push_back(s);
          taken[i] = true;
          for (Symbol v : sv)
            if (std::find(bound_vars.begin(), bound_vars.end(), v) == bound_vars.end()) bound_vars.push_back(v);
          changed = true;
        }
      }
    }
    for (Symbol g : globals)
      if (std::find(bound_vars.begin(), bound_vars.end(), g) == bound_vars.end()) {
        context_.notExpressible(l.range, "an aggregate whose shared variables are bound only by another aggregate");
        return false;
      }
  }
  std::size_t width = 0;
  bool lengths_differ = false;
  for (const AggregateElement& e : a.elements) {
    if (width != 0 && e.tuple.size() != width) lengths_differ = true;
    width = std::max(width, e.tuple.size());
  }
  for (const AggregateElement& e : a.elements) lengths_differ = lengths_differ || e.tuple.size() != width;
  bool tag = lengths_differ || width == 0;
  std::string name = context_.names.freshPredicate("hv_agg");
  for (const AggregateElement& e : a.elements) {
    Rule aux;
    aux.head.kind = HeadKind::Disjunction;
    std::vector<Term> args;
    args.reserve(globals.size() + 1 + std::max(width, e.tuple.size()));
    for (Symbol g : globals) args.push_back(varTerm(g));
    if (tag) args.push_back(intTerm(static_cast<std::int64_t>(e.tuple.size())));
    for (const Term& t : e.tuple) args.push_back(t);
    for (std::size_t i = e.tuple.size(); i < width; ++i) args.push_back(intTerm(0));
    aux.head.disjuncts.push_back(atomLiteral(name, std::move(args), e.range));
    aux.body = e.condition;
    for (const Literal& d : domain) aux.body.push_back(d);
    Statement s;
    s.kind = StatementKind::Rule;
    s.data = aux;
    s.range = range;
    // The projection is printed before the rule that uses it, lowered like any other rule.
    std::vector<std::string> saved_comments = std::move(comments_);
    std::vector<std::string> saved_trailing = std::move(trailing_comments_);
    comments_.clear();
    trailing_comments_.clear();
    bool saved_ok = body_ok_, saved_dropped = dropped_;
    body_ok_ = true;
    dropped_ = false;
    lowerRule(std::move(aux), s);
    body_ok_ = saved_ok;
    dropped_ = saved_dropped;
    comments_ = std::move(saved_comments);
    trailing_comments_ = std::move(saved_trailing);
  }
  // The DLV set: weight first, then the tag, then the rest of the tuple.
  std::vector<Term> tuple_vars;
  for (std::size_t i = 0; i < width; ++i) tuple_vars.push_back(vars.fresh("T"));
  std::optional<Term> tag_var;
  if (tag) tag_var = vars.fresh("N");
  std::vector<Term> atom_args;
  atom_args.reserve(globals.size() + 1 + tuple_vars.size());
  for (Symbol g : globals) atom_args.push_back(varTerm(g));
  if (tag_var) atom_args.push_back(*tag_var);
  for (const Term& t : tuple_vars) atom_args.push_back(t);
  AggregateElement element;
  element.range = l.range;
  if (!tuple_vars.empty()) element.tuple.push_back(tuple_vars[0]);
  if (tag_var) element.tuple.push_back(*tag_var);
  for (std::size_t i = 1; i < tuple_vars.size(); ++i) element.tuple.push_back(tuple_vars[i]);
  element.condition.push_back(atomLiteral(name, std::move(atom_args), l.range));
  a.elements = {std::move(element)};
  return true;
}

}  // namespace humanav::backend::detail
