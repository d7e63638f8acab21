// DLV's `#times{W,X... : Conj}` for clingo, which has no product aggregate.
//
// The product runs along the set of tuples in clingo's fixed order of terms (tests/dlv/times.hand.lp):
//   e(G,W,T)      :- Conj, Dom.                     the set's tuples T (weight W) per global binding G
//   first(G,T)    :- e(G,_,T), #count{U : e(G,_,U), U < T} = 0.
//   next(G,T,U)   :- e(G,_,T), e(G,_,U), T < U, #count{V : e(G,_,V), T < V, V < U} = 0.
//   acc(G,T,W)    :- first(G,T), e(G,W,T).
//   acc(G,U,P*W)  :- acc(G,T,P), next(G,T,U), e(G,W,U).
//   res(G,P)      :- acc(G,T,P), not next(G,T,_) ... (the last tuple)
//   res(G,1)      :- Dom, not any(G).                 the empty product
// and the aggregate literal becomes `res(G,V), L op V, V op U`. Dom are the rule's positive atoms,
// which bind the global variables G (the variables that the set shares with the rest of the rule).
#include <fmt/format.h>

#include <algorithm>

#include "backend/EmitContext.h"
#include "backend/LoweringSupport.h"

namespace humanav::backend::detail {

using namespace ir;

namespace {

std::vector<Term> with(const std::vector<Term>& globals, std::initializer_list<Term> more) {
  std::vector<Term> out = globals;
  for (const Term& t : more) out.push_back(t);
  return out;
}

Literal countIsZero(const Term& var, std::vector<Literal> condition, SourceRange range) {
  Literal l;
  l.kind = LiteralKind::Aggregate;
  l.range = range;
  l.aggregate.function = AggregateFunction::Count;
  AggregateElement e;
  e.tuple = {var};
  e.condition = std::move(condition);
  e.range = range;
  l.aggregate.elements.push_back(std::move(e));
  l.aggregate.right = Guard{CompareOp::Eq, Term::integer(0)};
  return l;
}

Rule makeRule(Literal head, std::vector<Literal> body) {
  Rule r;
  r.head.kind = HeadKind::Disjunction;
  r.head.range = head.range;
  r.head.disjuncts.push_back(std::move(head));
  r.body = std::move(body);
  return r;
}

}  // namespace

bool hasTimesAggregate(const Statement& s) {
  if (s.kind != StatementKind::Rule) return false;
  for (const Literal& l : s.as<Rule>().body)
    if (l.kind == LiteralKind::Aggregate && l.aggregate.function == AggregateFunction::Times) return true;
  return false;
}

std::vector<Statement> lowerTimes(const Statement& s, EmitContext& context) {
  Rule rule = s.as<Rule>();
  std::vector<Statement> out;
  VariableNames vars;
  vars.reserveFrom(rule.body);
  vars.reserveFrom(rule.head.disjuncts);
  for (std::size_t index = 0; index < rule.body.size(); ++index) {
    Literal& l = rule.body[index];
    if (l.kind != LiteralKind::Aggregate || l.aggregate.function != AggregateFunction::Times) continue;
    const Aggregate& a = l.aggregate;
    SourceRange where = l.range;
    if (l.sign != NafSign::None) {
      context.notExpressible(where, "a negated #times aggregate");
      return {};
    }
    if (a.elements.size() != 1 || a.elements[0].tuple.empty()) {
      context.notExpressible(where, "a #times aggregate with other than one symbolic set");
      return {};
    }
    const AggregateElement& element = a.elements[0];
    // Global variables: those of the set that the rest of the rule uses too.
    std::vector<Symbol> outside, inside;
    for (std::size_t i = 0; i < rule.body.size(); ++i)
      if (i != index) appendVariables(rule.body[i], outside);
    for (const Literal& d : rule.head.disjuncts) appendVariables(d, outside);
    if (a.left) appendVariables(a.left->term, outside);
    if (a.right) appendVariables(a.right->term, outside);
    for (const Term& t : element.tuple) appendVariables(t, inside);
    for (const Literal& c : element.condition) appendVariables(c, inside);
    std::vector<Term> globals;
    for (Symbol v : inside)
      if (std::find(outside.begin(), outside.end(), v) != outside.end()) globals.push_back(Term::variable(v));
    // The domain of the globals: the rule's positive atoms.
    std::vector<Literal> domain;
    std::vector<Symbol> bound;
    for (std::size_t i = 0; i < rule.body.size(); ++i) {
      const Literal& b = rule.body[i];
      if (i != index && b.kind == LiteralKind::Atom && b.sign == NafSign::None && !b.conditional) {
        domain.push_back(b);
        appendVariables(b, bound);
      }
    }
    for (const Term& g : globals)
      if (std::find(bound.begin(), bound.end(), g.name) == bound.end()) {
        context.notExpressible(where, "a #times aggregate whose shared variables no positive atom binds");
        return {};
      }

    const std::string e = context.names.freshPredicate("hv_times_set");
    const std::string first = context.names.freshPredicate("hv_times_first");
    const std::string next = context.names.freshPredicate("hv_times_next");
    const std::string acc = context.names.freshPredicate("hv_times_acc");
    const std::string has_next = context.names.freshPredicate("hv_times_more");
    const std::string any = context.names.freshPredicate("hv_times_any");
    const std::string res = context.names.freshPredicate("hv_times");

    // Local variable names for the auxiliary rules (they must not meet the globals' names).
    VariableNames aux = vars;
    for (const Term& t : element.tuple) aux.reserveFrom(t);
    aux.reserveFrom(element.condition);
    const Term T = aux.fresh("T"), U = aux.fresh("U"), V = aux.fresh("V"), W = aux.fresh("W"), P = aux.fresh("P");
    const Term anon = Term::anonymous();
    Term tuple = element.tuple.size() == 1 ? element.tuple[0] : Term{};
    if (element.tuple.size() > 1) {
      tuple.kind = TermKind::Tuple;
      tuple.args = element.tuple;
    }
    std::vector<Literal> set_body = element.condition;
    for (const Literal& d : domain) set_body.push_back(d);
    out.push_back(
        ruleStatement(makeRule(atomLiteral(e, with(globals, {element.tuple[0], tuple}), where), set_body), s));
    out.push_back(ruleStatement(makeRule(atomLiteral(first, with(globals, {T}), where),
                                         {atomLiteral(e, with(globals, {anon, T}), where),
                                          countIsZero(U,
                                                      {atomLiteral(e, with(globals, {anon, U}), where),
                                                       comparisonLiteral(CompareOp::Lt, U, T, where)},
                                                      where)}),
                                s));
    out.push_back(ruleStatement(
        makeRule(
            atomLiteral(next, with(globals, {T, U}), where),
            {atomLiteral(e, with(globals, {anon, T}), where), atomLiteral(e, with(globals, {anon, U}), where),
             comparisonLiteral(CompareOp::Lt, T, U, where),
             countIsZero(V,
                         {atomLiteral(e, with(globals, {anon, V}), where),
                          comparisonLiteral(CompareOp::Lt, T, V, where), comparisonLiteral(CompareOp::Lt, V, U, where)},
                         where)}),
        s));
    out.push_back(ruleStatement(
        makeRule(atomLiteral(acc, with(globals, {T, W}), where),
                 {atomLiteral(first, with(globals, {T}), where), atomLiteral(e, with(globals, {W, T}), where)}),
        s));
    out.push_back(ruleStatement(
        makeRule(atomLiteral(acc, with(globals, {U, Term::binary(BinaryOp::Mul, P, W)}), where),
                 {atomLiteral(acc, with(globals, {T, P}), where), atomLiteral(next, with(globals, {T, U}), where),
                  atomLiteral(e, with(globals, {W, U}), where)}),
        s));
    out.push_back(ruleStatement(makeRule(atomLiteral(has_next, with(globals, {T}), where),
                                         {atomLiteral(next, with(globals, {T, anon}), where)}),
                                s));
    out.push_back(ruleStatement(makeRule(atomLiteral(res, with(globals, {P}), where),
                                         {atomLiteral(acc, with(globals, {T, P}), where),
                                          atomLiteral(has_next, with(globals, {T}), where, NafSign::Not)}),
                                s));
    out.push_back(ruleStatement(
        makeRule(atomLiteral(any, globals, where), {atomLiteral(e, with(globals, {anon, anon}), where)}), s));
    std::vector<Literal> empty_body = domain;
    empty_body.push_back(atomLiteral(any, globals, where, NafSign::Not));
    out.push_back(
        ruleStatement(makeRule(atomLiteral(res, with(globals, {Term::integer(1)}), where), std::move(empty_body)), s));

    // The aggregate becomes its result and the guards on it.
    const Term value = vars.fresh("Prod");
    std::vector<Literal> replacement{atomLiteral(res, with(globals, {value}), where)};
    if (a.left) replacement.push_back(comparisonLiteral(a.left->op, a.left->term, value, where));
    if (a.right) replacement.push_back(comparisonLiteral(a.right->op, value, a.right->term, where));
    rule.body.erase(rule.body.begin() + static_cast<std::ptrdiff_t>(index));
    rule.body.insert(rule.body.begin() + static_cast<std::ptrdiff_t>(index), replacement.begin(), replacement.end());
    index += replacement.size() - 1;
  }
  out.push_back(ruleStatement(std::move(rule), s));
  return out;
}

}  // namespace humanav::backend::detail
