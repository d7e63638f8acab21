// StrictLowering: literal lists and term lifting.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "backend/StrictLowering.h"
#include "ir/Unpool.h"

namespace humanav::backend::detail {

// Lowers a body or condition; `rule` (when given) provides context for aggregate projections.
std::vector<Literal> StrictLowering::literals(const std::vector<Literal>& in, VariableNames& vars, SourceRange range,
                                              const Rule* rule) {
  std::vector<Literal> out;
  for (std::size_t index = 0; index < in.size(); ++index) {
    const Literal& l = in[index];
    if (l.conditional) {
      context_.notExpressible(l.range, "a conditional literal 'l : c'");
      body_ok_ = false;
      continue;
    }
    switch (l.kind) {
      case LiteralKind::Boolean:
        // `#true` and `not #false` hold trivially; `#false` makes the rule never fire.
        if (l.boolean == (l.sign != NafSign::Not)) continue;
        dropped_ = true;
        continue;
      case LiteralKind::Builtin:
        if (dlv_) {
          Literal copy = l;
          for (Term& t : copy.builtin.args) t = simpleOrLift(t, out, vars);
          out.push_back(std::move(copy));
        } else {
          for (Literal& b : lowerBuiltin(l, context_, maxint_)) appendLowered(b, out, vars);
        }
        continue;
      case LiteralKind::Aggregate: aggregate(l, index, out, vars, range, rule, in); continue;
      case LiteralKind::Atom:
      case LiteralKind::Comparison: appendLowered(l, out, vars); continue;
    }
  }
  return out;
}

void StrictLowering::appendLowered(const Literal& l, std::vector<Literal>& out, VariableNames& vars) {
  if (l.sign == NafSign::NotNot && dlv_) {
    context_.notExpressible(l.range, "double negation 'not not'");
    return;
  }
  Literal copy = l;
  std::vector<Literal> lifts;
  if (copy.kind == LiteralKind::Atom) {
    for (Term& t : copy.atom.args) t = bodyTerm(t, lifts, vars);
  } else if (copy.kind == LiteralKind::Comparison) {
    Comparison& c = copy.comparison;
    // `X = 0..maxint` is DLV's `#int(X)`; `X = 1..3` is membership of a range.
    if (dlv_ && c.op == CompareOp::Eq && copy.sign == NafSign::None && c.rhs.kind == TermKind::Interval &&
        c.rhs.args[0] == Term::integer(0) &&
        (isMaxintConstant(c.rhs.args[1]) || c.rhs.args[1].kind == TermKind::MaxInt)) {
      Literal builtin;
      builtin.kind = LiteralKind::Builtin;
      builtin.builtin.kind = BuiltinKind::Int;
      builtin.builtin.args = {bodyTerm(c.lhs, lifts, vars)};
      builtin.range = copy.range;
      for (Literal& x : lifts) out.push_back(std::move(x));
      out.push_back(std::move(builtin));
      return;
    }
    if (c.op == CompareOp::Eq && copy.sign == NafSign::None && c.rhs.kind == TermKind::Interval) {
      if (auto range_atom = rangeAtom(c.rhs, bodyTerm(c.lhs, lifts, vars), copy.range)) {
        for (Literal& x : lifts) out.push_back(std::move(x));
        out.push_back(std::move(*range_atom));
        return;
      }
    }
    c.lhs = intervalsLifted(constantsSubstituted(c.lhs), lifts, vars);
    c.rhs = intervalsLifted(constantsSubstituted(c.rhs), lifts, vars);
    if (dlv_) {
      // DLV's assignment form `X = Y op Z` stays; anything else is broken into such steps.
      bool positive_eq = c.op == CompareOp::Eq && copy.sign == NafSign::None;
      bool assigns_left = positive_eq && isSimpleVariable(c.lhs) && isOneStep(c.rhs);
      bool assigns_right = !assigns_left && positive_eq && isSimpleVariable(c.rhs) && isOneStep(c.lhs);
      if (assigns_right) std::swap(c.lhs, c.rhs);  // `Y op Z = X` is the same assignment
      if (assigns_left || assigns_right) {
        if (auto b = asBuiltin(c.rhs, c.lhs, lifts, vars)) {
          for (Literal& x : lifts) out.push_back(std::move(x));
          b->range = copy.range;
          out.push_back(std::move(*b));
          return;
        }
        for (Term& a : c.rhs.args) a = flatten(a, lifts, vars);
      } else {
        c.lhs = flatten(c.lhs, lifts, vars);
        c.rhs = flatten(c.rhs, lifts, vars);
      }
    }
  }
  // The bindings of a negative literal or a comparison come first (they are what it tests).
  if (copy.sign != NafSign::None || copy.kind == LiteralKind::Comparison) {
    for (Literal& x : lifts) out.push_back(std::move(x));
    out.push_back(std::move(copy));
  } else {
    out.push_back(std::move(copy));
    for (Literal& x : lifts) out.push_back(std::move(x));
  }
}

Term StrictLowering::constantsSubstituted(const Term& t) {
  if (dlv_) return maxint_from_const_ ? maxintRestored(t) : t;  // DLV has #const; numbers only where needed
  Term out = t;
  for (int depth = 0; depth < 16; ++depth) {  // a #const may be defined through another
    Term next = substituteConstants(out, context_.constants);
    if (next == out) break;
    out = std::move(next);
  }
  return out;
}

std::optional<std::int64_t> StrictLowering::bound(const Term& t) {
  Term value = t;
  for (int depth = 0; depth < 16; ++depth) {
    Term next = substituteConstants(value, context_.constants);
    if (next == value) break;
    value = std::move(next);
  }
  if (context_.maxint) value = maxintAsNumber(value, *context_.maxint);
  return evaluate(value);
}

// A term in a head: intervals and (for DLV) arithmetic move into the body.
Term StrictLowering::headTerm(const Term& t, std::vector<Literal>& body, VariableNames& vars, bool range_fact) {
  Term c = constantsSubstituted(t);
  if (range_fact && c.kind == TermKind::Interval) {
    auto lo = bound(c.args[0]);
    auto hi = bound(c.args[1]);
    if (lo && hi) return Term::interval(intTerm(*lo), intTerm(*hi), c.range);
  }
  c = intervalsLifted(c, body, vars);
  return dlv_ ? flatten(c, body, vars) : c;
}

Term StrictLowering::bodyTerm(const Term& t, std::vector<Literal>& lifts, VariableNames& vars) {
  Term c = intervalsLifted(constantsSubstituted(t), lifts, vars);
  return dlv_ ? flatten(c, lifts, vars) : c;
}

Term StrictLowering::simpleOrLift(const Term& t, std::vector<Literal>& lifts, VariableNames& vars) {
  Term c = intervalsLifted(constantsSubstituted(t), lifts, vars);
  return dlv_ ? flatten(c, lifts, vars) : c;
}

// Intervals become a fresh variable bound by a range predicate `hv_range(lo..hi).`
// (By value, the arguments moved down: a copy per level was quadratic, 8 s for 'T = 1+1+...+1' of
// 10 000 terms.)
Term StrictLowering::intervalsLifted(Term t, std::vector<Literal>& lifts, VariableNames& vars) {
  if (t.kind == TermKind::Interval) {
    Term v = vars.fresh("R");
    if (auto atom = rangeAtom(t, v, t.range)) {
      lifts.push_back(std::move(*atom));
      return v;
    }
    return t;
  }
  for (Term& a : t.args) a = intervalsLifted(std::move(a), lifts, vars);
  return t;
}

std::optional<Literal> StrictLowering::rangeAtom(const Term& interval, const Term& value, SourceRange range) {
  auto lo = bound(interval.args[0]);
  auto hi = bound(interval.args[1]);
  if (!lo || !hi) {
    context_.notExpressible(interval.range, "an interval with non-constant bounds",
                            fmt::format("{} only has intervals between numbers", context_.targetName()));
    return std::nullopt;
  }
  auto key = std::make_pair(*lo, *hi);
  auto it = ranges_.find(key);
  if (it == ranges_.end()) {
    std::string name = context_.names.freshPredicate("hv_range");
    it = ranges_.emplace(key, name).first;
    if (context_.family == Family::Core2 && !dlv2_) {
      if (*hi - *lo >= kMaxExplicitRange) {
        context_.notExpressible(interval.range, "an interval this large",
                                "ASP-Core-2 has no intervals; facts are listed one by one");
        return std::nullopt;
      }
      for (std::int64_t i = *lo; i <= *hi; ++i)
        range_facts_.push_back(factStatement(name, {intTerm(i)}, interval.range));
    } else {
      range_facts_.push_back(factStatement(name, {Term::interval(intTerm(*lo), intTerm(*hi))}, interval.range));
    }
  }
  return atomLiteral(it->second, {value}, range);
}

// DLV has no arithmetic inside atoms: every compound term becomes a variable bound by one
// single-operator assignment `V = A op B` (or a built-in for `\` and `|A-B|`).
Term StrictLowering::flatten(Term t, std::vector<Literal>& lifts, VariableNames& vars) {
  if (auto v = evaluate(t); v && (t.kind == TermKind::Binary || t.kind == TermKind::Unary)) return intTerm(*v);
  switch (t.kind) {
    case TermKind::Function: {
      for (Term& a : t.args) a = flatten(std::move(a), lifts, vars);
      return t;
    }
    case TermKind::Binary:
    case TermKind::Unary: {
      if (t.kind == TermKind::Unary && t.unary_op == UnaryOp::BitNot) return t;  // the printer refuses it
      const SourceRange where = t.range;
      Term step = t.kind == TermKind::Unary && t.unary_op == UnaryOp::Minus
                      ? Term::binary(BinaryOp::Sub, intTerm(0), std::move(t.args[0]), where)
                      : std::move(t);
      for (Term& a : step.args) a = flatten(std::move(a), lifts, vars);
      Term v = vars.fresh("E");
      if (auto b = asBuiltin(step, v, lifts, vars)) {
        lifts.push_back(std::move(*b));
      } else {
        lifts.push_back(comparisonLiteral(CompareOp::Eq, v, step, where));
      }
      return v;
    }
    default: return t;
  }
}

bool StrictLowering::isOneStep(const Term& t) { return t.kind == TermKind::Binary || t.kind == TermKind::Unary; }

// `V = A \ B` and `V = |A - B|` are DLV's #mod and #absdiff.
std::optional<Literal> StrictLowering::asBuiltin(const Term& step, const Term& result, std::vector<Literal>& lifts,
                                                 VariableNames& vars) {
  Literal l;
  l.kind = LiteralKind::Builtin;
  if (step.kind == TermKind::Binary && step.binary_op == BinaryOp::Mod) {
    l.builtin.kind = BuiltinKind::Mod;
    l.builtin.args = {flatten(step.args[0], lifts, vars), flatten(step.args[1], lifts, vars), result};
    return l;
  }
  if (step.kind == TermKind::Unary && step.unary_op == UnaryOp::Absolute) {
    const Term& inner = step.args[0];
    l.builtin.kind = BuiltinKind::Absdiff;
    if (inner.kind == TermKind::Binary && inner.binary_op == BinaryOp::Sub)
      l.builtin.args = {flatten(inner.args[0], lifts, vars), flatten(inner.args[1], lifts, vars), result};
    else
      l.builtin.args = {flatten(inner, lifts, vars), intTerm(0), result};
    return l;
  }
  return std::nullopt;
}

}  // namespace humanav::backend::detail
