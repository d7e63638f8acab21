#include "ir/Unpool.h"

#include <optional>

#include "ir/Visitor.h"

namespace humanav::ir {
namespace {

// Thrown inside the transform when the alternatives grow beyond the limit; caught by unpool().
struct TooLarge {};

class Unpooler {
 public:
  Unpooler(const PoolSelector& select, std::size_t limit) : select_(select), limit_(limit) {}

  std::vector<Term> term(const Term& t) {
    if (t.kind == TermKind::Pool && select_(t, false) != PoolExpansion::Keep) {
      std::vector<Term> result;
      for (const Term& alternative : t.args)
        for (Term& expanded : term(alternative)) result.push_back(std::move(expanded));
      grown(result.size());
      return result;
    }
    if (t.args.empty()) return {t};
    std::vector<Term> result;
    for (std::vector<Term>& args : terms(t.args)) {
      Term copy = t;
      copy.args = std::move(args);
      result.push_back(std::move(copy));
    }
    return result;
  }

  // Every combination of the alternatives of a list of terms (an atom's arguments, a tuple).
  std::vector<std::vector<Term>> terms(const std::vector<Term>& list) {
    std::vector<std::vector<Term>> result{{}};
    for (const Term& t : list) {
      std::vector<Term> alternatives = term(t);
      if (alternatives.size() == 1) {
        for (auto& combination : result) combination.push_back(alternatives.front());
        continue;
      }
      result = product(result, alternatives);
    }
    return result;
  }

  std::vector<Atom> atom(const Atom& a) {
    if (a.args.size() == 1 && a.args[0].kind == TermKind::Pool &&
        select_(a.args[0], true) == PoolExpansion::Arguments) {
      std::vector<Atom> result;
      for (const Term& alternative : a.args[0].args) {
        Atom copy = a;
        copy.args = alternative.kind == TermKind::Tuple ? alternative.args : std::vector<Term>{alternative};
        for (Atom& expanded : atom(copy)) result.push_back(std::move(expanded));
      }
      grown(result.size());
      return result;
    }
    std::vector<Atom> result;
    for (std::vector<Term>& args : terms(a.args)) {
      Atom copy = a;
      copy.args = std::move(args);
      result.push_back(std::move(copy));
    }
    return result;
  }

  std::vector<AggregateElement> aggregateElements(const std::vector<AggregateElement>& elements) {
    std::vector<AggregateElement> result;
    for (const AggregateElement& element : elements)
      for (std::vector<Term>& tuple : terms(element.tuple))
        for (std::vector<Literal>& condition : conjunction(element.condition)) {
          AggregateElement copy = element;
          copy.tuple = tuple;
          copy.condition = std::move(condition);
          result.push_back(std::move(copy));
        }
    grown(result.size());
    return result;
  }

  // The alternatives of one literal. An aggregate's elements expand in place (one aggregate); its
  // guards, like the terms of a comparison or built-in, give one literal per alternative.
  std::vector<Literal> literal(const Literal& l) {
    if (l.conditional) {
      Literal plain = l;
      plain.conditional = false;
      plain.condition.clear();
      std::vector<Literal> result;
      for (std::vector<Literal>& condition : conjunction(l.condition))
        for (const Literal& head : literal(plain)) {
          Literal copy = head;
          copy.conditional = true;
          copy.condition = condition;
          result.push_back(std::move(copy));
        }
      grown(result.size());
      return result;
    }
    std::vector<Literal> result;
    switch (l.kind) {
      case LiteralKind::Atom:
        for (Atom& a : atom(l.atom)) {
          Literal copy = l;
          copy.atom = std::move(a);
          result.push_back(std::move(copy));
        }
        return result;
      case LiteralKind::Comparison:
        for (Term& lhs : term(l.comparison.lhs))
          for (Term& rhs : term(l.comparison.rhs)) {
            Literal copy = l;
            copy.comparison.lhs = lhs;
            copy.comparison.rhs = std::move(rhs);
            result.push_back(std::move(copy));
          }
        return result;
      case LiteralKind::Builtin:
        for (std::vector<Term>& args : terms(l.builtin.args)) {
          Literal copy = l;
          copy.builtin.args = std::move(args);
          result.push_back(std::move(copy));
        }
        return result;
      case LiteralKind::Aggregate: {
        Literal base = l;
        base.aggregate.elements = aggregateElements(l.aggregate.elements);
        return withGuards(
            std::vector<Literal>{std::move(base)}, [](Literal& x) -> std::optional<Guard>& { return x.aggregate.left; },
            [](Literal& x) -> std::optional<Guard>& { return x.aggregate.right; });
      }
      case LiteralKind::Boolean: break;
    }
    return {l};
  }

  // Every combination of the alternatives of a conjunction's literals. A conditional literal's
  // alternatives are all kept: they form a conjunction, not a choice.
  std::vector<std::vector<Literal>> conjunction(const std::vector<Literal>& literals) {
    std::vector<std::vector<Literal>> result{{}};
    for (const Literal& l : literals) {
      std::vector<Literal> alternatives = literal(l);
      if (l.conditional || alternatives.size() == 1) {
        for (auto& combination : result)
          for (const Literal& alternative : alternatives) combination.push_back(alternative);
        continue;
      }
      result = product(result, alternatives);
    }
    return result;
  }

  // A head's alternatives: its elements expand in place; a pool in a bound gives one head (and so
  // one rule) per alternative, as in a disjunct.
  std::vector<Head> heads(const Head& head) {
    return withGuards(
        elementAlternatives(head), [](Head& h) -> std::optional<Guard>& { return h.left; },
        [](Head& h) -> std::optional<Guard>& { return h.right; });
  }

 private:
  std::vector<Head> elementAlternatives(const Head& head) {
    std::vector<Head> result;
    switch (head.kind) {
      case HeadKind::None: result.push_back(head); break;
      case HeadKind::Disjunction:
        // A disjunct with alternatives gives one rule per alternative (as a normal head does).
        for (std::vector<Literal>& disjuncts : disjunctions(head.disjuncts)) {
          Head copy = head;
          copy.disjuncts = std::move(disjuncts);
          result.push_back(std::move(copy));
        }
        break;
      case HeadKind::Choice: {
        Head copy = head;
        copy.choices.clear();
        for (const ChoiceElement& element : head.choices) {
          std::vector<Atom> atoms = element.comparison ? std::vector<Atom>{element.atom} : atom(element.atom);
          for (const Atom& a : atoms)
            for (std::vector<Literal>& condition : conjunction(element.condition)) {
              ChoiceElement expanded = element;
              expanded.atom = a;
              expanded.condition = std::move(condition);
              copy.choices.push_back(std::move(expanded));
            }
        }
        grown(copy.choices.size());
        result.push_back(std::move(copy));
        break;
      }
      case HeadKind::Aggregate: {
        Head copy = head;
        copy.head_aggregate_elements.clear();
        for (const HeadAggregateElement& element : head.head_aggregate_elements)
          for (std::vector<Term>& tuple : terms(element.tuple))
            for (const Literal& l : literal(element.literal))
              for (std::vector<Literal>& condition : conjunction(element.condition)) {
                HeadAggregateElement expanded = element;
                expanded.tuple = tuple;
                expanded.literal = l;
                expanded.condition = std::move(condition);
                copy.head_aggregate_elements.push_back(std::move(expanded));
              }
        grown(copy.head_aggregate_elements.size());
        result.push_back(std::move(copy));
        break;
      }
    }
    return result;
  }

  // One item per alternative of the term in each of its two guards (either may be absent).
  template <class T, class Left, class Right>
  std::vector<T> withGuards(std::vector<T> items, Left left, Right right) {
    for (auto get : {std::function<std::optional<Guard>&(T&)>(left), std::function<std::optional<Guard>&(T&)>(right)}) {
      std::vector<T> next;
      for (T& item : items) {
        std::optional<Guard>& g = get(item);
        if (!g) {
          next.push_back(std::move(item));
          continue;
        }
        for (Term& t : term(g->term)) {
          T copy = item;
          get(copy) = Guard{g->op, std::move(t)};
          next.push_back(std::move(copy));
        }
      }
      grown(next.size());
      items = std::move(next);
    }
    return items;
  }

  template <class T>
  std::vector<std::vector<T>> product(const std::vector<std::vector<T>>& prefixes, const std::vector<T>& alternatives) {
    std::vector<std::vector<T>> next;
    for (const auto& prefix : prefixes)
      for (const T& alternative : alternatives) {
        next.push_back(prefix);
        next.back().push_back(alternative);
      }
    grown(next.size());
    return next;
  }

  std::vector<std::vector<Literal>> disjunctions(const std::vector<Literal>& disjuncts) {
    std::vector<std::vector<Literal>> result{{}};
    for (const Literal& d : disjuncts) result = product(result, literal(d));
    return result;
  }

  void grown(std::size_t size) const {
    if (size > limit_) throw TooLarge{};
  }

  const PoolSelector& select_;
  std::size_t limit_;
};

bool hasSelectedPool(const Statement& statement, const PoolSelector& select) {
  bool found = false;
  visit(statement, [&](const Term& t) {
    if (!found && t.kind == TermKind::Pool)
      found = select(t, false) != PoolExpansion::Keep || select(t, true) != PoolExpansion::Keep;
  });
  return found;
}

}  // namespace

UnpoolResult unpool(const Statement& statement, const PoolSelector& select, std::size_t limit) {
  UnpoolResult result;
  if (!hasSelectedPool(statement, select)) {
    result.statements.push_back(statement);
    return result;
  }
  Unpooler unpooler(select, limit);
  try {
    if (statement.kind == StatementKind::WeakConstraint) {
      for (std::vector<Literal>& body : unpooler.conjunction(statement.as<WeakConstraint>().body)) {
        Statement copy = statement;
        copy.as<WeakConstraint>().body = std::move(body);
        result.statements.push_back(std::move(copy));
      }
      return result;
    }
    if (statement.kind != StatementKind::Rule) {
      result.status = UnpoolResult::Status::Unsupported;
      return result;
    }
    const Rule& rule = statement.as<Rule>();
    std::vector<Head> heads = unpooler.heads(rule.head);
    for (std::vector<Literal>& body : unpooler.conjunction(rule.body))
      for (const Head& head : heads) {
        Statement copy = statement;
        copy.as<Rule>().head = head;
        copy.as<Rule>().body = body;
        result.statements.push_back(std::move(copy));
        if (result.statements.size() > limit) throw TooLarge{};
      }
  } catch (const TooLarge&) {
    result.status = UnpoolResult::Status::TooLarge;
    result.statements.clear();
  }
  return result;
}

}  // namespace humanav::ir
