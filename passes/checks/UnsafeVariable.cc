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
using ConstNames = UnsafeVariableCheck::ConstNames;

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

// What gringo 5.4.1's term simplification (libgringo Term::simplify) makes of a term before it
// checks safety: a term can be undefined there (`a*X`, `f(X)*X`, `X/0`, `|a|`, `-"s"`, `0**-1`), and
// a literal holding one can never be true, so gringo drops it (and, for a literal of the rule
// itself, the whole rule) without asking for safety. `numeric_consts` are the #const names seen so
// far: such a constant may stand for a number, so it is never taken as non-numeric.
struct Simplified {
  enum Kind : std::uint8_t { Undefined, Number, Symbolic, Linear, Other } kind = Other;
  std::int64_t value = 0;     // Number
  bool not_numeric = false;   // Symbolic/Other: surely not a number
  bool not_function = false;  // Symbolic/Other: surely not a function symbol (a string, #sup, an operation)
  bool isZero() const { return kind == Number && value == 0; }
  bool notNumeric() const { return kind == Undefined || ((kind == Symbolic || kind == Other) && not_numeric); }
  bool notFunction() const { return kind == Undefined || kind == Linear || kind == Number || not_function; }
};

std::int64_t wrap32(std::int64_t v) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(v)); }

std::int64_t evalBinary(ir::BinaryOp op, std::int64_t l, std::int64_t r) {
  auto u = [](std::int64_t v) { return static_cast<std::uint32_t>(v); };
  switch (op) {
    case ir::BinaryOp::Add: return wrap32(u(l) + u(r));
    case ir::BinaryOp::Sub: return wrap32(u(l) - u(r));
    case ir::BinaryOp::Mul: return wrap32(static_cast<std::uint32_t>(u(l) * u(r)));  // wraps in 32 bits
    case ir::BinaryOp::Div: return wrap32(l / r);
    case ir::BinaryOp::Mod: return wrap32(l % r);
    case ir::BinaryOp::Pow: {
      if (r < 0) return 0;
      std::uint32_t a = u(l), res = 1;
      for (std::int64_t b = r; b > 0; b >>= 1, a *= a)
        if (b & 1) res *= a;
      return wrap32(res);
    }
    case ir::BinaryOp::BitAnd: return l & r;
    case ir::BinaryOp::BitOr: return l | r;
    case ir::BinaryOp::BitXor: return l ^ r;
  }
  return 0;
}

Simplified simplify(const Term& t, bool arithmetic, const ConstNames& numeric_consts) {
  using S = Simplified;
  switch (t.kind) {
    case TermKind::Integer:
    case TermKind::MaxInt: return {S::Number, wrap32(t.value)};
    case TermKind::String:
    case TermKind::Supremum:
    case TermKind::Infimum: return {S::Symbolic, 0, true, true};
    case TermKind::Constant:
      if (numeric_consts.count(t.name.str())) return {S::Other};
      return {S::Symbolic, 0, true, false};
    case TermKind::Variable:
    case TermKind::Anonymous: return {arithmetic ? S::Linear : S::Other};
    case TermKind::Function:
    case TermKind::Tuple: {
      bool constant = true;
      for (const Term& a : t.args) {
        Simplified r = simplify(a, false, numeric_consts);
        if (r.kind == S::Undefined) return {S::Undefined};
        if (r.kind != S::Number && r.kind != S::Symbolic) constant = false;
      }
      return {constant ? S::Symbolic : S::Other, 0, true, false};
    }
    case TermKind::Interval:
    case TermKind::External:
      for (const Term& a : t.args)
        if (simplify(a, false, numeric_consts).kind == S::Undefined) return {S::Undefined};
      return {S::Linear};
    case TermKind::Pool: return {S::Other};  // gringo unpools first: each alternative on its own
    case TermKind::Unary: {
      bool multi_neg = !arithmetic && t.unary_op == ir::UnaryOp::Minus;
      Simplified r = simplify(t.args[0], !multi_neg, numeric_consts);
      if (r.kind == S::Undefined) return r;
      if (multi_neg ? (r.notNumeric() && r.notFunction()) : r.notNumeric()) return {S::Undefined};
      if (r.kind == S::Number) {
        switch (t.unary_op) {
          case ir::UnaryOp::Minus: return {S::Number, wrap32(-r.value)};
          case ir::UnaryOp::Absolute: return {S::Number, wrap32(r.value < 0 ? -r.value : r.value)};
          case ir::UnaryOp::BitNot: return {S::Number, ~r.value};
        }
      }
      if (r.kind == S::Symbolic) return r;  // -a, -f(1)
      if (r.kind == S::Linear && t.unary_op == ir::UnaryOp::Minus) return r;
      return {S::Other, 0, false, t.unary_op != ir::UnaryOp::Minus};
    }
    case TermKind::Binary: {
      Simplified l = simplify(t.args[0], true, numeric_consts);
      Simplified r = simplify(t.args[1], true, numeric_consts);
      if (l.kind == S::Undefined || r.kind == S::Undefined) return {S::Undefined};
      ir::BinaryOp op = t.binary_op;
      if (l.notNumeric() || r.notNumeric() || ((op == ir::BinaryOp::Div || op == ir::BinaryOp::Mod) && r.isZero()))
        return {S::Undefined};
      if (op == ir::BinaryOp::Mul && (l.isZero() || r.isZero())) return {S::Other, 0, false, true};
      if (l.kind == S::Number && r.kind == S::Number) {
        if (op == ir::BinaryOp::Pow && l.value == 0 && r.value < 0) return {S::Undefined};
        return {S::Number, evalBinary(op, l.value, r.value)};
      }
      bool linear_op = op == ir::BinaryOp::Add || op == ir::BinaryOp::Sub || op == ir::BinaryOp::Mul;
      if (linear_op && ((l.kind == S::Number && r.kind == S::Linear) || (l.kind == S::Linear && r.kind == S::Number)))
        return {S::Linear};
      return {S::Other, 0, false, true};
    }
  }
  return {S::Other};
}

bool undefinedTerm(const Term& t, const ConstNames& numeric_consts) {
  return simplify(t, false, numeric_consts).kind == Simplified::Undefined;
}

bool undefinedAtom(const ir::Atom& a, const ConstNames& numeric_consts) {
  for (const Term& t : a.args)
    if (undefinedTerm(t, numeric_consts)) return true;
  return false;
}

// A literal gringo drops as never true: an atom or comparison with an undefined term, or an
// aggregate whose guard is undefined (its elements are dropped one by one, see undefinedElement).
bool undefinedLiteral(const Literal& l, const ConstNames& numeric_consts) {
  switch (l.kind) {
    case LiteralKind::Atom: return undefinedAtom(l.atom, numeric_consts);
    case LiteralKind::Comparison:
      return undefinedTerm(l.comparison.lhs, numeric_consts) || undefinedTerm(l.comparison.rhs, numeric_consts);
    case LiteralKind::Aggregate:
      for (const auto* g : {&l.aggregate.left, &l.aggregate.right})
        if (*g && undefinedTerm((*g)->term, numeric_consts)) return true;
      return false;
    default: return false;
  }
}

// A condition (of an aggregate element, a conditional literal, a choice element) that can never
// hold: one of its plain literals is undefined.
bool undefinedCondition(const std::vector<Literal>& condition, const ConstNames& numeric_consts) {
  for (const Literal& l : condition)
    if (!l.conditional && undefinedLiteral(l, numeric_consts)) return true;
  return false;
}

bool undefinedTerms(const std::vector<Term>& terms, const ConstNames& numeric_consts) {
  for (const Term& t : terms)
    if (undefinedTerm(t, numeric_consts)) return true;
  return false;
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
        if (l.comparison.rhs.kind == TermKind::Interval && subset(rhs, bound))
          bindingVariables(l.comparison.lhs, bound);
      } else if (l.kind == LiteralKind::Aggregate) {
        for (const auto* g : {&l.aggregate.left, &l.aggregate.right})
          if (*g && (*g)->op == ir::CompareOp::Eq) bindingVariables((*g)->term, bound);
      } else if (l.kind == LiteralKind::Builtin) {
        const auto& a = l.builtin.args;
        VarSet in;
        switch (l.builtin.kind) {
          case ir::BuiltinKind::Int: bindingVariables(a[0], bound); break;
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
  explicit Safety(const ConstNames& consts) : consts_(consts) {}

  void statement(const ir::Statement& s, PassContext& context) {
    switch (s.kind) {
      case ir::StatementKind::Rule: rule(s.as<ir::Rule>(), context); break;
      case ir::StatementKind::WeakConstraint: {
        const auto& w = s.as<ir::WeakConstraint>();
        if (undefinedCondition(w.body, consts_)) break;  // gringo drops it
        std::vector<const Term*> extra = {&w.weight};
        if (w.level) extra.push_back(&*w.level);
        for (const Term& t : w.terms) extra.push_back(&t);
        conjunction(w.body, extra, {}, context);
        break;
      }
      case ir::StatementKind::Optimize:
        for (const auto& e : s.as<ir::Optimize>().elements) {
          if (undefinedCondition(e.condition, consts_)) continue;
          std::vector<const Term*> extra = {&e.weight};
          if (e.level) extra.push_back(&*e.level);
          for (const Term& t : e.terms) extra.push_back(&t);
          conjunction(e.condition, extra, {}, context);
        }
        break;
      case ir::StatementKind::Show: {
        const auto& sh = s.as<ir::Show>();
        if (sh.kind == ir::ShowKind::Term && !undefinedCondition(sh.body, consts_) && !undefinedTerm(sh.term, consts_))
          conjunction(sh.body, {&sh.term}, {}, context);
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
          // gringo drops an element that can never hold: it asks nothing.
          if (undefinedTerms(e.tuple, consts_) || undefinedCondition(e.condition, consts_)) continue;
          std::vector<const Term*> must;
          for (const Term& t : e.tuple) must.push_back(&t);
          conjunction(e.condition, must, bound, context);
        }
      if (l.conditional && !undefinedCondition(l.condition, consts_)) {
        Literal own = l;
        own.conditional = false;
        own.condition.clear();
        VarSet inner = bound;
        bind(l.condition, inner);
        // An undefined head leaves `#false : condition`: only the condition's variables count.
        bool own_undefined = undefinedLiteral(own, consts_);
        VarSet vars;
        if (!own_undefined) literalVariables(own, vars);
        for (const Literal& c : l.condition) globalVariables(c, vars);
        std::map<std::string_view, SourceRange> where;
        if (!own_undefined) noteLocations(own, where);
        noteLocations(l.condition, where);
        for (std::string_view v : vars)
          if (!inner.count(v)) report(v, where[v], context);
        nested(l.condition, inner, context);
      }
    }
  }

  // gringo 5.4.1 drops a rule one of whose literals (head or body, not inside a condition) holds an
  // undefined term before it checks safety: nothing is asked of it.
  bool dropped(const ir::Rule& r) const {
    if (undefinedCondition(r.body, consts_)) return true;
    for (const Literal& l : r.head.disjuncts)
      if (!l.conditional && undefinedLiteral(l, consts_)) return true;
    for (const auto* g : {&r.head.left, &r.head.right})
      if (*g && undefinedTerm((*g)->term, consts_)) return true;
    return false;
  }

  void rule(const ir::Rule& r, PassContext& context) {
    if (dropped(r)) return;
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
      if (undefinedAtom(c.atom, consts_) || undefinedCondition(c.condition, consts_)) continue;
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
      if (undefinedTerms(e.tuple, consts_) || undefinedLiteral(e.literal, consts_) ||
          undefinedCondition(e.condition, consts_))
        continue;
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

  const ConstNames& consts_;
};

}  // namespace

namespace {
// Integers, names and strings, also inside function terms and tuples: no variable to bind, and
// nothing gringo could find undefined.
bool plainValue(const Term& t) {
  switch (t.kind) {
    case TermKind::Integer:
    case TermKind::String:
    case TermKind::Constant: return true;
    case TermKind::Function:
    case TermKind::Tuple:
      for (const Term& a : t.args)
        if (!plainValue(a)) return false;
      return true;
    default: return false;
  }
}

// `edge(1,2,"n3").`: the commonest statement has nothing to check.
bool plainFact(const ir::Statement& s) {
  if (s.kind != ir::StatementKind::Rule) return false;
  const ir::Rule& r = s.as<ir::Rule>();
  if (!r.isFact()) return false;
  const Literal& l = r.head.disjuncts.front();
  if (l.kind != LiteralKind::Atom || l.conditional) return false;
  for (const Term& t : l.atom.args)
    if (!plainValue(t)) return false;
  return true;
}
}  // namespace

void UnsafeVariableCheck::runOnStatement(const ir::Statement& statement, PassContext& context) {
  if (statement.kind == ir::StatementKind::Const) consts_.emplace(statement.as<ir::Const>().name.str());
  if (plainFact(statement)) return;
  Safety(consts_).statement(statement, context);
}

}  // namespace humanav::passes
