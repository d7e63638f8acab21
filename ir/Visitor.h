// The IR visitor: one walk over statements, literals, atoms and terms that every check, the
// verifier and the emitters share, in the spirit of Souffle's `visit(program, [&](const Clause&){...})`.
//
//   ir::visit(statement,
//             [&](const ir::Atom& atom, const ir::Occurrence& where) { ... },  // every atom
//             [&](const ir::Term& term) { ... });                               // every term node
//
// Pass any number of callables; each node type is handed to the callable that accepts it, with or
// without its Occurrence (where the node sits: head or body, under `not`, inside an aggregate
// element or condition). Node types: Statement, Literal, Atom, Term, AggregateElement. A node with
// no matching callable is still walked into. Order: a node before its children, children in source
// order. Templates: no std::function, no allocation, so the 1M-fact check path stays fast.
#pragma once

#include <type_traits>
#include <utility>

#include "ir/Ir.h"

namespace humanav::ir {

// Where a visited node occurs in its statement.
struct Occurrence {
  const Statement* statement = nullptr;
  bool head = false;       // derived: a head literal, a choice atom, a head-aggregate literal, an #external atom
  bool positive = true;    // not under default negation (`not p`, `not #count{...}`, `not not p` count as negative)
  bool local = false;      // in a nested scope: an aggregate element, a condition, a conditional literal
  bool directive = false;  // in a directive that reads atoms without deriving or constraining them
                           // (#show, #heuristic, #project, #edge, a query, #const)
};

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

namespace detail {

template <class F>
class Walker {
 public:
  explicit Walker(F& f) : f_(f) {}

  void statement(const Statement& s) {
    Occurrence o;
    o.statement = &s;
    call(s, o);
    std::visit([&](const auto& d) { data(d, o); }, s.data);
  }
  void literals(const std::vector<Literal>& ls, const Occurrence& o) {
    for (const Literal& l : ls) literal(l, o);
  }
  void literal(const Literal& l, Occurrence o) {
    if (l.sign != NafSign::None) o.positive = false;
    if (l.conditional) o.local = true;
    call(l, o);
    switch (l.kind) {
      case LiteralKind::Atom: atom(l.atom, o); break;
      case LiteralKind::Comparison:
        term(l.comparison.lhs, o);
        term(l.comparison.rhs, o);
        break;
      case LiteralKind::Builtin:
        for (const Term& t : l.builtin.args) term(t, o);
        break;
      case LiteralKind::Aggregate:
        if (l.aggregate.left) term(l.aggregate.left->term, o);
        if (l.aggregate.right) term(l.aggregate.right->term, o);
        for (const AggregateElement& e : l.aggregate.elements) element(e, o);
        break;
      case LiteralKind::Boolean: break;
    }
    Occurrence inner = o;
    inner.head = false;
    inner.local = true;
    inner.positive = o.positive;
    literals(l.condition, inner);
  }
  void atom(const Atom& a, const Occurrence& o) {
    call(a, o);
    for (const Term& t : a.args) term(t, o);
  }
  void term(const Term& t, const Occurrence& o) {
    call(t, o);
    for (const Term& a : t.args) term(a, o);
  }

 private:
  void element(const AggregateElement& e, Occurrence o) {
    o.local = true;
    o.head = false;
    call(e, o);
    for (const Term& t : e.tuple) term(t, o);
    literals(e.condition, o);
  }

  void data(const Rule& r, Occurrence o) {
    const Head& h = r.head;
    Occurrence head = o;
    head.head = true;
    literals(h.disjuncts, head);
    if (h.left) term(h.left->term, o);
    if (h.right) term(h.right->term, o);
    for (const ChoiceElement& c : h.choices) {
      Occurrence element = head;
      element.local = !c.condition.empty();
      if (c.comparison) {  // `{X=1; a}`: a comparison element has terms, no atom
        term(c.comparison->lhs, element);
        term(c.comparison->rhs, element);
      } else {
        atom(c.atom, element);
      }
      element.head = false;
      element.local = true;
      literals(c.condition, element);
    }
    for (const HeadAggregateElement& e : h.head_aggregate_elements) {
      Occurrence element = head;
      element.local = true;
      for (const Term& t : e.tuple) term(t, element);
      literal(e.literal, element);
      element.head = false;
      literals(e.condition, element);
    }
    literals(r.body, o);
  }
  void data(const WeakConstraint& w, const Occurrence& o) {
    literals(w.body, o);
    term(w.weight, o);
    if (w.level) term(*w.level, o);
    for (const Term& t : w.terms) term(t, o);
  }
  void data(const Optimize& opt, Occurrence o) {
    o.local = true;
    for (const Optimize::Element& e : opt.elements) {
      term(e.weight, o);
      if (e.level) term(*e.level, o);
      for (const Term& t : e.terms) term(t, o);
      literals(e.condition, o);
    }
  }
  void data(const Query& q, Occurrence o) {
    o.directive = true;
    atom(q.atom, o);
  }
  void data(const Show& s, Occurrence o) {
    o.directive = true;
    if (s.kind == ShowKind::Term) term(s.term, o);
    literals(s.body, o);
  }
  void data(const Const& c, Occurrence o) {
    o.directive = true;
    term(c.value, o);
  }
  void data(const ExternalDecl& e, const Occurrence& o) {
    Occurrence head = o;
    head.head = true;
    atom(e.atom, head);
    literals(e.body, o);
    if (e.value) term(*e.value, o);
  }
  void data(const HeuristicDecl& h, Occurrence o) {
    o.directive = true;
    atom(h.atom, o);
    literals(h.body, o);
    term(h.weight, o);
    if (h.priority) term(*h.priority, o);
    term(h.modifier, o);
  }
  void data(const ProjectAtom& p, Occurrence o) {
    o.directive = true;
    atom(p.atom, o);
    literals(p.body, o);
  }
  void data(const EdgeDecl& e, Occurrence o) {
    o.directive = true;
    for (const auto& [u, v] : e.edges) {
      term(u, o);
      term(v, o);
    }
    literals(e.body, o);
  }
  // No atoms or terms inside.
  void data(const MaxIntDecl&, const Occurrence&) {}
  void data(const Include&, const Occurrence&) {}
  void data(const ProgramPart&, const Occurrence&) {}
  void data(const SignatureDecl&, const Occurrence&) {}
  void data(const Script&, const Occurrence&) {}

  template <class N>
  void call(const N& node, const Occurrence& o) {
    if constexpr (std::is_invocable_v<F&, const N&, const Occurrence&>)
      f_(node, o);
    else if constexpr (std::is_invocable_v<F&, const N&>)
      f_(node);
  }

  F& f_;
};

}  // namespace detail

template <class... Fs>
void visit(const Statement& statement, Fs&&... fs) {
  Overloaded f{std::forward<Fs>(fs)...};
  detail::Walker<decltype(f)>(f).statement(statement);
}

template <class... Fs>
void visit(const Program& program, Fs&&... fs) {
  Overloaded f{std::forward<Fs>(fs)...};
  detail::Walker<decltype(f)> walker(f);
  for (const Statement& s : program.statements) walker.statement(s);
}

// A literal or a conjunction on its own (as a positive body literal unless `where` says otherwise).
template <class... Fs>
void visit(const Literal& literal, const Occurrence& where, Fs&&... fs) {
  Overloaded f{std::forward<Fs>(fs)...};
  detail::Walker<decltype(f)>(f).literal(literal, where);
}
template <class... Fs>
void visit(const std::vector<Literal>& literals, const Occurrence& where, Fs&&... fs) {
  Overloaded f{std::forward<Fs>(fs)...};
  detail::Walker<decltype(f)>(f).literals(literals, where);
}
template <class... Fs>
void visit(const Term& term, Fs&&... fs) {
  Overloaded f{std::forward<Fs>(fs)...};
  detail::Walker<decltype(f)>(f).term(term, Occurrence{});
}

}  // namespace humanav::ir
