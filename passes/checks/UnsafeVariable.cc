#include "passes/checks/UnsafeVariable.h"

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <optional>
#include <set>

#include "ir/Visitor.h"

namespace humanav::passes {

namespace {

using ir::Literal;
using ir::LiteralKind;
using ir::NafSign;
using ir::Term;
using ir::TermKind;

using VarSet = std::set<std::string_view>;

// The integer a ground term evaluates to, when the statement alone says so (nullopt for a symbolic
// constant, which may be a #const, and for anything else).
std::optional<std::int64_t> groundInteger(const Term& t) {
  switch (t.kind) {
    case TermKind::Integer: return t.value;
    case TermKind::Unary:
      if (t.unary_op != ir::UnaryOp::Minus) return std::nullopt;
      if (auto v = groundInteger(t.args[0])) return -*v;
      return std::nullopt;
    case TermKind::Binary: {
      auto l = groundInteger(t.args[0]);
      auto r = groundInteger(t.args[1]);
      if (!l || !r) return std::nullopt;
      switch (t.binary_op) {
        case ir::BinaryOp::Add: return *l + *r;
        case ir::BinaryOp::Sub: return *l - *r;
        case ir::BinaryOp::Mul: return *l * *r;
        default: return std::nullopt;
      }
    }
    default: return std::nullopt;
  }
}

// Variables a positive atom argument (or the unknown side of an assignment) binds. Like gringo
// 5.4.1, which solves linear terms `m*X + n` for their one variable (libgringo's BinOpTerm::simplify):
// variables, function/tuple structure, unary minus, `+`/`-` with one ground side, and `*` by a
// ground factor that is not 0 (`Y = X*2`, `Y = 3 - 2*X`, `(X+1)*2`). Not `/`, `\`, `**`, `|X|`, `~`,
// intervals, and not a variable that occurs twice (`X+X`, `X*2+X`).
void bindingVariables(const Term& t, VarSet& out) {
  switch (t.kind) {
    case TermKind::Variable: out.insert(t.name.str()); break;
    case TermKind::Function:
    case TermKind::Tuple:
    case TermKind::Pool:
      for (const Term& a : t.args) bindingVariables(a, out);
      break;
    case TermKind::Unary:
      if (t.unary_op == ir::UnaryOp::Minus) bindingVariables(t.args[0], out);
      break;
    case TermKind::Binary:
      if (t.binary_op == ir::BinaryOp::Add || t.binary_op == ir::BinaryOp::Sub || t.binary_op == ir::BinaryOp::Mul) {
        bool left_ground = t.args[0].isGround();
        bool right_ground = t.args[1].isGround();
        // gringo keeps `X*0` as it is (not linear): nothing is bound.
        auto zero = [](const Term& factor) {
          auto v = groundInteger(factor);
          return v && *v == 0;
        };
        if (t.binary_op == ir::BinaryOp::Mul && ((right_ground && zero(t.args[1])) || (left_ground && zero(t.args[0]))))
          break;
        if (right_ground) bindingVariables(t.args[0], out);
        if (left_ground) bindingVariables(t.args[1], out);
      }
      break;
    default: break;
  }
}

void allVariables(const Term& t, VarSet& out) {
  ir::forEachVariable(t, [&](const Term& v) {
    if (v.kind == TermKind::Variable) out.insert(v.name.str());
  });
}

bool subset(const VarSet& a, const VarSet& bound) {
  for (std::string_view v : a)
    if (!bound.count(v)) return false;
  return true;
}

// The first occurrence of each variable, for the diagnostic's location.
void firstOccurrences(const Term& t, std::map<std::string_view, SourceRange>& out) {
  ir::forEachVariable(t, [&](const Term& v) {
    if (v.kind == TermKind::Variable) out.emplace(v.name.str(), v.range);
  });
}

struct Scope {
  VarSet bound;
  std::map<std::string_view, SourceRange> where;  // every variable that must be bound, first occurrence
};

// All variables occurring in a literal (including inside aggregates and conditions).
void literalVariables(const Literal& l, VarSet& vars) {
  ir::visit(l, ir::Occurrence{}, [&](const Term& t) {
    if (t.kind == TermKind::Variable) vars.insert(t.name.str());
  });
}

// Variables of a literal outside aggregate elements and conditions: the ones that are global.
void globalVariables(const Literal& l, VarSet& vars) {
  ir::visit(l, ir::Occurrence{}, [&](const Term& t, const ir::Occurrence& o) {
    if (!o.local && t.kind == TermKind::Variable) vars.insert(t.name.str());
  });
}

// The first occurrence of each variable, for the diagnostic's location.
void noteLocations(const Literal& l, std::map<std::string_view, SourceRange>& where) {
  ir::visit(l, ir::Occurrence{}, [&](const Term& t) {
    if (t.kind == TermKind::Variable) where.emplace(t.name.str(), t.range);
  });
}

void noteLocations(const std::vector<Literal>& ls, std::map<std::string_view, SourceRange>& where) {
  for (const Literal& l : ls) noteLocations(l, where);
}

// Binds what a conjunction of literals binds, given what is bound already (fixpoint over
// assignments and arithmetic built-ins, whose binding depends on the order of discovery).
void bind(const std::vector<Literal>& literals, VarSet& bound) {
  for (const Literal& l : literals)
    if (l.kind == LiteralKind::Atom && l.sign == NafSign::None && !l.conditional)
      for (const Term& t : l.atom.args) bindingVariables(t, bound);
  bool changed = true;
  while (changed) {
    changed = false;
    std::size_t before = bound.size();
    for (const Literal& l : literals) {
      if (l.sign != NafSign::None || l.conditional) continue;
      if (l.kind == LiteralKind::Comparison && l.comparison.op == ir::CompareOp::Eq) {
        VarSet lhs, rhs;
        allVariables(l.comparison.lhs, lhs);
        allVariables(l.comparison.rhs, rhs);
        if (subset(rhs, bound)) bindingVariables(l.comparison.lhs, bound);
        if (subset(lhs, bound)) bindingVariables(l.comparison.rhs, bound);
        // X = a..b binds X
        if (l.comparison.rhs.kind == TermKind::Interval && subset(rhs, bound)) bindingVariables(l.comparison.lhs, bound);
      } else if (l.kind == LiteralKind::Aggregate) {
        for (const auto* g : {&l.aggregate.left, &l.aggregate.right})
          if (*g && (*g)->op == ir::CompareOp::Eq) bindingVariables((*g)->term, bound);
      } else if (l.kind == LiteralKind::Builtin) {
        const auto& a = l.builtin.args;
        VarSet in;
        switch (l.builtin.kind) {
          case ir::BuiltinKind::Int:
            bindingVariables(a[0], bound);
            break;
          case ir::BuiltinKind::Succ:
          case ir::BuiltinKind::Prec: {
            VarSet x, y;
            allVariables(a[0], x);
            allVariables(a[1], y);
            if (subset(x, bound)) bindingVariables(a[1], bound);
            if (subset(y, bound)) bindingVariables(a[0], bound);
            break;
          }
          default:
            if (a.size() == 3) {
              allVariables(a[0], in);
              allVariables(a[1], in);
              if (subset(in, bound)) bindingVariables(a[2], bound);
            }
        }
      }
    }
    changed = bound.size() != before;
  }
}

class Safety {
 public:
  void statement(const ir::Statement& s, PassContext& context) {
    switch (s.kind) {
      case ir::StatementKind::Rule: rule(s.as<ir::Rule>(), context); break;
      case ir::StatementKind::WeakConstraint: {
        const auto& w = s.as<ir::WeakConstraint>();
        std::vector<const Term*> extra = {&w.weight};
        if (w.level) extra.push_back(&*w.level);
        for (const Term& t : w.terms) extra.push_back(&t);
        conjunction(w.body, extra, {}, context);
        break;
      }
      case ir::StatementKind::Optimize:
        for (const auto& e : s.as<ir::Optimize>().elements) {
          std::vector<const Term*> extra = {&e.weight};
          if (e.level) extra.push_back(&*e.level);
          for (const Term& t : e.terms) extra.push_back(&t);
          conjunction(e.condition, extra, {}, context);
        }
        break;
      case ir::StatementKind::Show: {
        const auto& sh = s.as<ir::Show>();
        if (sh.kind == ir::ShowKind::Term) conjunction(sh.body, {&sh.term}, {}, context);
        break;
      }
      default: break;
    }
  }

 private:
  // A body plus terms that must be bound by it (weights, #show terms) and already-bound variables.
  void conjunction(const std::vector<Literal>& body, const std::vector<const Term*>& must, const VarSet& outer,
                   PassContext& context) {
    VarSet bound = outer;
    bind(body, bound);
    std::map<std::string_view, SourceRange> where;
    for (const Term* t : must) firstOccurrences(*t, where);
    VarSet global;
    for (const Literal& l : body) globalVariables(l, global);
    for (const Literal& l : body) noteLocations(l, where);
    for (const Term* t : must) allVariables(*t, global);
    for (std::string_view v : global)
      if (!bound.count(v)) report(v, where[v], context);
    nested(body, bound, context);
  }

  // Aggregate elements and conditional literals bind their local variables themselves.
  void nested(const std::vector<Literal>& literals, const VarSet& bound, PassContext& context) {
    for (const Literal& l : literals) {
      if (l.kind == LiteralKind::Aggregate)
        for (const auto& e : l.aggregate.elements) {
          std::vector<const Term*> must;
          for (const Term& t : e.tuple) must.push_back(&t);
          conjunction(e.condition, must, bound, context);
        }
      if (l.conditional) {
        Literal own = l;
        own.conditional = false;
        own.condition.clear();
        VarSet inner = bound;
        bind(l.condition, inner);
        VarSet vars;
        literalVariables(own, vars);
        for (const Literal& c : l.condition) globalVariables(c, vars);
        std::map<std::string_view, SourceRange> where;
        noteLocations(own, where);
        noteLocations(l.condition, where);
        for (std::string_view v : vars)
          if (!inner.count(v)) report(v, where[v], context);
        nested(l.condition, inner, context);
      }
    }
  }

  void rule(const ir::Rule& r, PassContext& context) {
    VarSet bound;
    bind(r.body, bound);
    std::map<std::string_view, SourceRange> where;
    VarSet global;
    for (const Literal& l : r.body) globalVariables(l, global);
    const ir::Head& h = r.head;
    for (const Literal& l : h.disjuncts) {
      if (l.conditional) continue;  // checked as a conditional literal below
      literalVariables(l, global);
      noteLocations(l, where);
    }
    for (const auto* g : {&h.left, &h.right})
      if (*g) {
        allVariables((*g)->term, global);
        firstOccurrences((*g)->term, where);
      }
    noteLocations(r.body, where);  // after the head: the first occurrence in source order
    for (std::string_view v : global)
      if (!bound.count(v)) report(v, where[v], context);
    nested(r.body, bound, context);
    nested(h.disjuncts, bound, context);
    for (const ir::ChoiceElement& c : h.choices) {
      VarSet inner = bound;
      bind(c.condition, inner);
      // clingo: a comparison element binds like a body literal of its own (`{Y = 1; a}` is safe,
      // `{Y < 1; a}` is not).
      if (c.comparison) {
        const std::vector<Literal> own{Literal::ofComparison(*c.comparison)};  // an lvalue: not std::bind
        bind(own, inner);
      }
      std::map<std::string_view, SourceRange> local_where;
      VarSet vars;
      for (const Term& t : c.atom.args) {
        allVariables(t, vars);
        firstOccurrences(t, local_where);
      }
      if (c.comparison)
        for (const Term* t : {&c.comparison->lhs, &c.comparison->rhs}) {
          allVariables(*t, vars);
          firstOccurrences(*t, local_where);
        }
      for (const Literal& l : c.condition) globalVariables(l, vars);
      noteLocations(c.condition, local_where);
      for (std::string_view v : vars)
        if (!inner.count(v)) report(v, local_where[v], context);
      nested(c.condition, inner, context);
    }
    for (const ir::HeadAggregateElement& e : h.head_aggregate_elements) {
      VarSet inner = bound;
      bind(e.condition, inner);
      VarSet vars;
      std::map<std::string_view, SourceRange> local_where;
      for (const Term& t : e.tuple) {
        allVariables(t, vars);
        firstOccurrences(t, local_where);
      }
      literalVariables(e.literal, vars);
      noteLocations(e.literal, local_where);
      for (std::string_view v : vars)
        if (!inner.count(v)) report(v, local_where[v], context);
    }
  }

  void report(std::string_view variable, SourceRange where, PassContext& context) {
    context.diagnostics
        .report(DiagId::UnsafeVariable, where,
                fmt::format("variable '{}' is unsafe: no positive body literal binds it", variable))
        .note(fmt::format("add a positive literal that gives '{}' its values (e.g. step({})), or use '_' if it "
                          "is a don't-care inside a negative literal",
                          variable, variable));
  }
};

}  // namespace

void UnsafeVariableCheck::runOnStatement(const ir::Statement& statement, PassContext& context) {
  Safety().statement(statement, context);
}

}  // namespace humanav::passes
