// Rewrites the IR into what each target family can print, keeping the meaning
// (../shared/DIALECTS.md, "Semantic conversion traps"; docs/emitters.md explains each rewrite).
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "backend/EmitContext.h"

namespace humanav::backend::detail {

using namespace ir;

namespace {

constexpr std::size_t kMaxPoolExpansion = 4096;     // rules one statement may expand into
constexpr std::int64_t kMaxExplicitRange = 100000;  // ASP-Core-2 has no intervals: facts are listed

Literal comparisonLiteral(CompareOp op, Term lhs, Term rhs, SourceRange range = {}) {
  Literal l = Literal::ofComparison(Comparison{op, std::move(lhs), std::move(rhs)});
  l.range = range;
  return l;
}

Literal atomLiteral(const std::string& predicate, std::vector<Term> args, SourceRange range = {}) {
  Atom a;
  a.predicate = Symbol::intern(predicate);
  a.args = std::move(args);
  a.range = range;
  Literal l = Literal::ofAtom(std::move(a));
  l.range = range;
  return l;
}

Term intTerm(std::int64_t v) { return Term::integer(v); }
Term varTerm(Symbol s) { return Term::variable(s); }

bool isSimpleVariable(const Term& t) { return t.kind == TermKind::Variable; }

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

// ---------------------------------------------------------------- DLV built-ins -> arithmetic

// `#succ(X,Y)` and friends are relations over 0..#maxint; clingo's infix arithmetic is unbounded,
// so each argument gets an interval guard that binds it (and bounds it) exactly as DLV does.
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

// Replaces built-ins by arithmetic everywhere in a literal list (bodies and conditions).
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

// Anonymous variables in positive atoms of a DLV weak constraint multiply its ground instances;
// they get names so that the tuple can keep those instances apart.
void nameAnonymous(Term& t, VariableNames& vars) {
  if (t.kind == TermKind::Anonymous) {
    SourceRange r = t.range;
    t = vars.fresh("Anon");
    t.range = r;
  }
  for (Term& a : t.args) nameAnonymous(a, vars);
}

// DLV `[W:L]` counts every violated ground instance; clingo counts distinct tuples. The tuple is
// therefore the body's global variables, plus a tag when several weak constraints could collide.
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

// A DLV query `p(X)?` becomes output of exactly the matching atoms; the solver then computes
// brave or cautious consequences (EmitResult::has_query).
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

}  // namespace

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
  if (context.options.maxint && !declared) {  // --maxint N: DLV's -N=N, declared in the output
    Statement decl;
    decl.kind = StatementKind::MaxInt;
    decl.data = MaxIntDecl{*context.options.maxint};
    out.push_back(Lowered{decl, {}, {}});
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
      Lowered lowered{s, original.range, {}};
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
    if (!done.empty()) done.front().comments = original.comments;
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
    for (const auto& [name, arity] : context.names.signatures()) {
      Show show;
      show.kind = ShowKind::Signature;
      show.classical_negation = name[0] == '-';
      show.predicate = Symbol::intern(show.classical_negation ? name.substr(1) : name);
      show.arity = arity;
      Statement s;
      s.kind = StatementKind::Show;
      s.data = std::move(show);
      out.push_back(Lowered{std::move(s), {}, {}});
    }
  return out;
}

// ================================================================ DLV and ASP-Core-2

namespace {

// The shared machinery of the DLV and ASP-Core-2 lowerings.
class StrictLowering {
 public:
  StrictLowering(EmitContext& context, EmitResult& result)
      : context_(context),
        result_(result),
        dlv_(context.family == Family::Dlv),
        dlv2_(context.options.target == Dialect::Dlv2) {
    maxint_.kind = TermKind::MaxInt;
    // clingo's spelling of DLV's bound, `#const maxint = N.`, goes back to `#maxint = N.` for DLV.
    auto it = context.constants.find("maxint");
    if (dlv_ && !context.maxint && it != context.constants.end() && it->second.kind == TermKind::Integer) {
      context.maxint = it->second.value;
      maxint_from_const_ = true;
    }
  }

  static Term maxintAsNumber(const Term& t, std::int64_t value) {
    if (t.kind == TermKind::MaxInt) return Term::integer(value, t.range);
    Term copy = t;
    for (Term& a : copy.args) a = maxintAsNumber(a, value);
    return copy;
  }

  bool isMaxintConstant(const Term& t) const {
    return maxint_from_const_ && t.kind == TermKind::Constant && t.name.str() == "maxint";
  }

  Term maxintRestored(const Term& t) const {
    if (isMaxintConstant(t)) return maxint_;
    Term copy = t;
    for (Term& a : copy.args) a = maxintRestored(a);
    return copy;
  }

  std::vector<Lowered> run() {
    collectCosts();
    collectShows();
    const auto& statements = context_.program.statements;
    if (dlv_ && context_.options.maxint && std::none_of(statements.begin(), statements.end(), [](const Statement& s) {
          return s.kind == StatementKind::MaxInt;
        })) {
      Statement decl;  // --maxint N: DLV's -N=N, declared in the output
      decl.kind = StatementKind::MaxInt;
      decl.data = MaxIntDecl{*context_.options.maxint};
      push(std::move(decl), {});
    }
    for (const Statement& s : context_.program.statements) {
      context_.current = s.range;
      comments_ = s.comments;
      // A statement with a refused part is left out whole, never printed half-translated.
      bool failed_before = context_.failed;
      context_.failed = false;
      std::size_t size_before = out_.size();
      statement(s);
      if (context_.failed) out_.resize(size_before);
      context_.failed = context_.failed || failed_before;
    }
    finishCosts();
    finishShows();
    return std::move(out_);
  }

 private:
  // ------------------------------------------------------------ output

  void push(Statement s, SourceRange origin) {
    Lowered l{std::move(s), origin, std::move(comments_)};
    comments_.clear();
    out_.push_back(std::move(l));
  }

  // ------------------------------------------------------------ statements

  void statement(const Statement& s) {
    switch (s.kind) {
      case StatementKind::Rule: rule(s); break;
      case StatementKind::WeakConstraint:
        if (s.as<WeakConstraint>().dlv_style && dlv_) {
          weakAsWritten(s);
        } else if (s.as<WeakConstraint>().dlv_style) {
          ++dlv_weak_seen_;
          Statement w = weakFromDlv(s, context_, maxint_,
                                    dlv_weak_count_ > 1 ? std::optional(std::int64_t(dlv_weak_seen_)) : std::nullopt);
          weakAsWritten(w);
        } else if (!dlv_) {
          weakAsWritten(s);
        } else {
          costSource(s);
        }
        break;
      case StatementKind::Optimize:
        if (dlv_ || dlv2_)
          costSource(s);
        else
          push(s, s.range);  // ASP-Core-2 has #minimize as a shortcut since 2.02
        break;
      case StatementKind::Query:
        if (context_.family == Family::Core2 && ++queries_ > 1)
          context_.notExpressible(s.range, "a second query", "ASP-Core-2 allows at most one query");
        else
          push(s, s.range);
        break;
      case StatementKind::Show: break;  // collected up front
      case StatementKind::Const:
        if (dlv_ && maxint_from_const_ && s.as<Const>().name.str() == "maxint") {
          Statement decl = s;
          decl.kind = StatementKind::MaxInt;
          decl.data = MaxIntDecl{*context_.maxint};
          push(std::move(decl), s.range);
        } else if (dlv_) {
          push(s, s.range);  // DLV2 / ASP-Core-2 have no #const: values are substituted
        }
        break;
      case StatementKind::MaxInt:
        if (dlv_) push(s, s.range);
        break;
      case StatementKind::Defined: break;  // only silences a warning: no meaning to carry over
      case StatementKind::Include: refuse(s, "#include", "pass the included file on the command line"); break;
      case StatementKind::Program: refuse(s, "#program", "program parts and multi-shot solving are clingo-only"); break;
      case StatementKind::External: refuse(s, "#external"); break;
      case StatementKind::Heuristic: refuse(s, "#heuristic"); break;
      case StatementKind::ProjectSignature:
      case StatementKind::ProjectAtom: refuse(s, "#project"); break;
      case StatementKind::Edge: refuse(s, "#edge"); break;
      case StatementKind::Script: refuse(s, "#script"); break;
    }
  }

  void refuse(const Statement& s, const std::string& what, const std::string& hint = {}) {
    context_.notExpressible(s.range, fmt::format("'{}'", what), hint);
  }

  void weakAsWritten(const Statement& s) {
    WeakConstraint w = s.as<WeakConstraint>();
    VariableNames vars;
    vars.reserveFrom(w.body);
    for (const Term& t : w.terms) vars.reserveFrom(t);
    vars.reserveFrom(w.weight);
    std::vector<Literal> body = literals(w.body, vars, s.range);
    Term weight = simpleOrLift(w.weight, body, vars);
    std::optional<Term> level;
    if (w.level) level = simpleOrLift(*w.level, body, vars);
    for (std::vector<Literal>& b : expandPools(body, s.range)) {
      WeakConstraint copy = w;
      copy.body = std::move(b);
      copy.weight = weight;
      copy.level = level;
      if (!dlv_) copy.dlv_style = false;
      Statement out = s;
      out.data = std::move(copy);
      push(std::move(out), s.range);
    }
  }

  // ------------------------------------------------------------ rules

  void rule(const Statement& s) {
    const Rule& original = s.as<Rule>();
    // Comparison heads (ComparisonHeads.cc), then choice rules for classic DLV (ChoiceDisjunction.cc).
    std::vector<Rule> stage{original};
    if (hasComparisonHead(original)) stage = lowerComparisonHeads(original, context_);
    if (context_.failed) return;
    if (dlv_) {
      std::vector<Rule> next;
      for (Rule& r : stage) {
        if (r.head.kind != HeadKind::Choice) {
          next.push_back(std::move(r));
          continue;
        }
        for (Rule& part : choiceAsDisjunction(r, context_, complements_)) next.push_back(std::move(part));
        if (context_.failed) return;
      }
      stage = std::move(next);
    }
    for (const Rule& r : stage) {
      rulePart(r, s);
      if (context_.failed) return;
    }
  }

  void rulePart(const Rule& r, const Statement& s) {
    if (r.head.kind == HeadKind::Aggregate) {
      context_.notExpressible(r.head.range, "an aggregate in a rule head");
      return;
    }
    for (const Literal& d : r.head.disjuncts) {
      if (d.conditional) {
        context_.notExpressible(d.range, "a conditional literal in a rule head");
        return;
      }
      if (d.kind == LiteralKind::Boolean && d.boolean && r.head.disjuncts.size() == 1) {
        return;  // `#true :- B.` says nothing
      }
    }
    // Pools first: each alternative is its own rule, as clingo reads them.
    std::vector<Rule> rules = expandRulePools(r, s.range);
    for (Rule& expanded : rules) lowerRule(std::move(expanded), s);
  }

  void lowerRule(Rule r, const Statement& s) {
    VariableNames vars;
    vars.reserveFrom(r.body);
    vars.reserveFrom(r.head.disjuncts);
    for (const ChoiceElement& c : r.head.choices) {
      for (const Term& t : c.atom.args) vars.reserveFrom(t);
      vars.reserveFrom(c.condition);
    }
    std::vector<Literal> extra;  // bindings the head needs, added to the body
    // Facts over literal ranges stay range facts (`p(1..3).`); other intervals become range atoms.
    bool range_fact = r.isFact() && dlvRangeFactOk(r.head.disjuncts[0]);
    std::vector<Literal> body = literals(r.body, vars, s.range, &r);
    if (!body_ok_) {
      body_ok_ = true;
      return;
    }
    for (Literal& d : r.head.disjuncts) {
      if (d.kind == LiteralKind::Boolean && !d.boolean) continue;
      if (d.kind != LiteralKind::Atom) {
        context_.notExpressible(d.range, "a non-atom in a rule head");
        return;
      }
      for (Term& t : d.atom.args) t = headTerm(t, extra, vars, range_fact);
    }
    // `#false` disjuncts add nothing; a head of only `#false` is a constraint.
    std::erase_if(r.head.disjuncts, [](const Literal& d) { return d.kind == LiteralKind::Boolean; });
    if (r.head.kind == HeadKind::Disjunction && r.head.disjuncts.empty()) r.head.kind = HeadKind::None;
    for (ChoiceElement& c : r.head.choices) {
      // `{k(0..2)} = 1` chooses among three atoms: the interval's range atom belongs to the
      // element's condition, not to the body (which would make three choices of one atom each).
      std::vector<Literal> local;
      for (Term& t : c.atom.args) t = headTerm(t, local, vars, false);
      c.condition = literals(c.condition, vars, s.range);
      c.condition.insert(c.condition.begin(), local.begin(), local.end());
    }
    if (r.head.left) r.head.left->term = simpleOrLift(r.head.left->term, extra, vars);
    if (r.head.right) r.head.right->term = simpleOrLift(r.head.right->term, extra, vars);
    for (Literal& l : extra) body.push_back(std::move(l));
    r.body = std::move(body);
    if (dropped_) {
      dropped_ = false;
      return;
    }
    push(ruleStatement(std::move(r), s), s.range);
  }

  bool dlvRangeFactOk(const Literal& head) {
    if (context_.family != Family::Dlv && !dlv2_) return false;  // ASP-Core-2: no ranges at all
    for (const Term& t : head.atom.args)
      if (containsKind(t, TermKind::Interval) && t.kind != TermKind::Interval) return false;
    return true;
  }

  // ------------------------------------------------------------ literal lists

  // Lowers a body or condition; `rule` (when given) provides context for aggregate projections.
  std::vector<Literal> literals(const std::vector<Literal>& in, VariableNames& vars, SourceRange range,
                                const Rule* rule = nullptr) {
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

  void appendLowered(const Literal& l, std::vector<Literal>& out, VariableNames& vars) {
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

  // ------------------------------------------------------------ terms

  Term constantsSubstituted(const Term& t) {
    if (dlv_) return maxint_from_const_ ? maxintRestored(t) : t;  // DLV has #const; numbers only where needed
    Term out = t;
    for (int depth = 0; depth < 16; ++depth) {  // a #const may be defined through another
      Term next = substituteConstants(out, context_.constants);
      if (next == out) break;
      out = std::move(next);
    }
    return out;
  }

  std::optional<std::int64_t> bound(const Term& t) {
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
  Term headTerm(const Term& t, std::vector<Literal>& body, VariableNames& vars, bool range_fact) {
    Term c = constantsSubstituted(t);
    if (range_fact && c.kind == TermKind::Interval) {
      auto lo = bound(c.args[0]);
      auto hi = bound(c.args[1]);
      if (lo && hi) return Term::interval(intTerm(*lo), intTerm(*hi), c.range);
    }
    c = intervalsLifted(c, body, vars);
    return dlv_ ? flatten(c, body, vars) : c;
  }

  Term bodyTerm(const Term& t, std::vector<Literal>& lifts, VariableNames& vars) {
    Term c = intervalsLifted(constantsSubstituted(t), lifts, vars);
    return dlv_ ? flatten(c, lifts, vars) : c;
  }

  Term simpleOrLift(const Term& t, std::vector<Literal>& lifts, VariableNames& vars) {
    Term c = intervalsLifted(constantsSubstituted(t), lifts, vars);
    return dlv_ ? flatten(c, lifts, vars) : c;
  }

  // Intervals become a fresh variable bound by a range predicate `hv_range(lo..hi).`
  Term intervalsLifted(const Term& t, std::vector<Literal>& lifts, VariableNames& vars) {
    if (t.kind == TermKind::Interval) {
      Term v = vars.fresh("R");
      if (auto atom = rangeAtom(t, v, t.range)) {
        lifts.push_back(std::move(*atom));
        return v;
      }
      return t;
    }
    Term copy = t;
    for (Term& a : copy.args) a = intervalsLifted(a, lifts, vars);
    return copy;
  }

  std::optional<Literal> rangeAtom(const Term& interval, const Term& value, SourceRange range) {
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
  Term flatten(const Term& t, std::vector<Literal>& lifts, VariableNames& vars) {
    if (auto v = evaluate(t); v && (t.kind == TermKind::Binary || t.kind == TermKind::Unary)) return intTerm(*v);
    switch (t.kind) {
      case TermKind::Function: {
        Term copy = t;
        for (Term& a : copy.args) a = flatten(a, lifts, vars);
        return copy;
      }
      case TermKind::Binary:
      case TermKind::Unary: {
        Term step = t;
        if (t.kind == TermKind::Unary && t.unary_op == UnaryOp::Minus)
          step = Term::binary(BinaryOp::Sub, intTerm(0), t.args[0], t.range);
        if (t.kind == TermKind::Unary && t.unary_op == UnaryOp::BitNot) return t;  // the printer refuses it
        for (Term& a : step.args) a = flatten(a, lifts, vars);
        Term v = vars.fresh("E");
        if (auto b = asBuiltin(step, v, lifts, vars)) {
          lifts.push_back(std::move(*b));
        } else {
          lifts.push_back(comparisonLiteral(CompareOp::Eq, v, step, t.range));
        }
        return v;
      }
      default: return t;
    }
  }

  static bool isOneStep(const Term& t) { return t.kind == TermKind::Binary || t.kind == TermKind::Unary; }

  // `V = A \ B` and `V = |A - B|` are DLV's #mod and #absdiff.
  std::optional<Literal> asBuiltin(const Term& step, const Term& result, std::vector<Literal>& lifts,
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

  // ------------------------------------------------------------ pools

  static bool findPool(Term& t, Term*& found) {
    if (t.kind == TermKind::Pool) {
      found = &t;
      return true;
    }
    for (Term& a : t.args)
      if (findPool(a, found)) return true;
    return false;
  }

  // The first pool in the parts of a rule where a pool means "one rule per alternative".
  static Term* firstPool(Rule& r) {
    Term* found = nullptr;
    if (r.head.kind == HeadKind::Disjunction && r.head.disjuncts.size() == 1)
      for (Term& t : r.head.disjuncts[0].atom.args)
        if (findPool(t, found)) return found;
    for (Literal& l : r.body) {
      if (l.kind == LiteralKind::Atom)
        for (Term& t : l.atom.args)
          if (findPool(t, found)) return found;
      if (l.kind == LiteralKind::Comparison && (findPool(l.comparison.lhs, found) || findPool(l.comparison.rhs, found)))
        return found;
    }
    return nullptr;
  }

  static bool anyPool(const Rule& r) {
    bool found = false;
    auto check = [&](const Term& t) { found = found || containsKind(t, TermKind::Pool); };
    for (const Literal& d : r.head.disjuncts)
      for (const Term& t : d.atom.args) check(t);
    for (const ChoiceElement& c : r.head.choices)
      for (const Term& t : c.atom.args) check(t);
    for (const Literal& l : r.body) {
      if (l.kind == LiteralKind::Atom)
        for (const Term& t : l.atom.args) check(t);
      if (l.kind == LiteralKind::Comparison) {
        check(l.comparison.lhs);
        check(l.comparison.rhs);
      }
      if (l.kind == LiteralKind::Aggregate)
        for (const AggregateElement& e : l.aggregate.elements) {
          for (const Term& t : e.tuple) check(t);
          for (const Literal& c : e.condition)
            if (c.kind == LiteralKind::Atom)
              for (const Term& t : c.atom.args) check(t);
        }
    }
    return found;
  }

  std::vector<Rule> expandRulePools(const Rule& r, SourceRange range) {
    std::vector<Rule> done;
    std::vector<Rule> work{r};
    while (!work.empty()) {
      Rule current = std::move(work.back());
      work.pop_back();
      Term* pool = firstPool(current);
      if (!pool) {
        if (anyPool(current)) {
          context_.notExpressible(range, "a pool 'p(1;2)' inside a disjunction, choice or aggregate");
          return {};
        }
        done.push_back(std::move(current));
        continue;
      }
      for (std::size_t i = pool->args.size(); i-- > 0;) {
        Rule copy = current;
        Term* target = firstPool(copy);
        Term replacement = target->args[i];
        if (replacement.kind == TermKind::Tuple && replacement.name.empty() && replacement.args.size() != 1) {
          context_.notExpressible(range, "a pool of argument tuples 'p(1,2;3,4)'");
          return {};
        }
        *target = std::move(replacement);
        work.push_back(std::move(copy));
      }
      if (work.size() + done.size() > kMaxPoolExpansion) {
        context_.notExpressible(range, "a pool expansion this large");
        return {};
      }
    }
    return done;
  }

  std::vector<std::vector<Literal>> expandPools(const std::vector<Literal>& body, SourceRange range) {
    Rule r;
    r.head.kind = HeadKind::None;
    r.body = body;
    std::vector<std::vector<Literal>> out;
    for (Rule& e : expandRulePools(r, range)) out.push_back(std::move(e.body));
    return out;
  }

  // ------------------------------------------------------------ aggregates

  bool directAggregateOk(const Aggregate& a) {
    if (a.elements.size() != 1) return false;
    const AggregateElement& e = a.elements[0];
    if (e.tuple.empty()) return false;
    for (const Term& t : e.tuple)
      if (t.kind != TermKind::Variable) return false;
    for (const Literal& c : e.condition)
      if (c.kind == LiteralKind::Aggregate || c.conditional) return false;
    return true;
  }

  void aggregate(const Literal& l, std::size_t index, std::vector<Literal>& out, VariableNames& vars, SourceRange range,
                 const Rule* rule, const std::vector<Literal>& siblings) {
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
  bool projectAggregate(Literal& l, std::size_t index, VariableNames& vars, SourceRange range, const Rule* rule,
                        const std::vector<Literal>& siblings) {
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
      comments_.clear();
      bool saved_ok = body_ok_, saved_dropped = dropped_;
      body_ok_ = true;
      dropped_ = false;
      lowerRule(std::move(aux), s);
      body_ok_ = saved_ok;
      dropped_ = saved_dropped;
      comments_ = std::move(saved_comments);
    }
    // The DLV set: weight first, then the tag, then the rest of the tuple.
    std::vector<Term> tuple_vars;
    for (std::size_t i = 0; i < width; ++i) tuple_vars.push_back(vars.fresh("T"));
    std::optional<Term> tag_var;
    if (tag) tag_var = vars.fresh("N");
    std::vector<Term> atom_args;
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

  // ------------------------------------------------------------ optimisation

  struct CostSource {
    std::vector<Literal> body;
    Term weight;
    std::optional<Term> level;
    std::vector<Term> terms;
    bool maximize = false;
    SourceRange range;
    const Statement* statement = nullptr;
  };

  void collectCosts() {
    for (const Statement& s : context_.program.statements) {
      if (s.kind == StatementKind::WeakConstraint) {
        const WeakConstraint& w = s.as<WeakConstraint>();
        if (w.dlv_style)
          ++dlv_weak_count_;
        else
          ++cost_sources_;
      }
      if (s.kind == StatementKind::Optimize) cost_sources_ += s.as<Optimize>().elements.size();
    }
    if (dlv_) direct_cost_ = cost_sources_ == 1 && dlv_weak_count_ == 0;
  }

  // Whether `[W@L, T]` can be written `[W:L]`: T must determine the ground instance.
  static bool tupleDeterminesInstance(const std::vector<Literal>& body, const std::vector<Term>& terms) {
    for (const Literal& l : body)
      if (l.kind == LiteralKind::Atom && l.sign == NafSign::None && containsAnonymous(l)) return false;
    std::vector<Symbol> globals = globalVariables(body);
    for (Symbol g : globals) {
      bool in_tuple = false;
      for (const Term& t : terms) in_tuple = in_tuple || (t.kind == TermKind::Variable && t.name == g);
      if (!in_tuple) return false;
    }
    return true;
  }

  static bool dlvWeightOk(const Term& t) { return t.kind == TermKind::Integer || t.kind == TermKind::Variable; }

  void costSource(const Statement& s) {
    std::vector<CostSource> sources;
    if (s.kind == StatementKind::WeakConstraint) {
      const WeakConstraint& w = s.as<WeakConstraint>();
      sources.push_back({w.body, w.weight, w.level, w.terms, false, s.range, &s});
    } else {
      const Optimize& o = s.as<Optimize>();
      for (const Optimize::Element& e : o.elements)
        sources.push_back(
            {e.condition, e.weight, e.level, e.terms, o.maximize, e.range.valid() ? e.range : s.range, &s});
    }
    for (CostSource& c : sources) {
      if (!dlv_) {
        // DLV2: `#minimize{W@L,T : B}` is `:~ B. [W@L,T]` (DLV2 ignores #minimize silently).
        WeakConstraint w;
        w.body = c.body;
        w.weight = c.maximize ? negated(c.weight) : c.weight;
        w.level = c.level;
        w.terms = c.terms;
        Statement out;
        out.kind = StatementKind::WeakConstraint;
        out.data = std::move(w);
        out.range = c.range;
        weakAsWritten(out);
        continue;
      }
      if (c.maximize && !(c.weight.kind == TermKind::Integer && c.weight.value == 0)) {
        // Maximising is minimising negated weights, and DLV's integers are 0..#maxint: a negative
        // weight cannot be written (nor read back) in DLV.
        context_.notExpressible(c.range, "#maximize for DLV",
                                "DLV's weights are non-negative; write the cost to minimise with #minimize or :~");
        continue;
      }
      if (direct_cost_ && !c.maximize && dlvWeightOk(c.weight) && (!c.level || dlvWeightOk(*c.level)) &&
          tupleDeterminesInstance(c.body, c.terms) && !c.body.empty()) {
        WeakConstraint w;
        w.body = c.body;
        w.weight = c.weight;
        w.level = c.level;
        w.dlv_style = true;
        Statement out;
        out.kind = StatementKind::WeakConstraint;
        out.data = std::move(w);
        out.range = c.range;
        weakAsWritten(out);
        continue;
      }
      projectCost(c);
    }
  }

  static Term negated(const Term& t) {
    if (t.kind == TermKind::Integer) return intTerm(-t.value);
    return Term::unary(UnaryOp::Minus, t, t.range);
  }

  // Every cost tuple (W, L, T...) of the program goes into one projection predicate, so that equal
  // tuples count once, as in clingo; one DLV weak constraint then pays each projected tuple.
  void projectCost(const CostSource& c) {
    if (cost_predicate_.empty()) {
      cost_predicate_ = context_.names.freshPredicate("hv_cost");
      cost_origin_ = c.range;
      cost_width_ = 0;
      cost_lengths_differ_ = false;
      std::optional<std::size_t> first;
      for (const Statement& s : context_.program.statements) {
        auto see = [&](std::size_t n) {
          if (first && *first != n) cost_lengths_differ_ = true;
          if (!first) first = n;
          cost_width_ = std::max(cost_width_, n);
        };
        if (s.kind == StatementKind::WeakConstraint && !s.as<WeakConstraint>().dlv_style)
          see(s.as<WeakConstraint>().terms.size());
        if (s.kind == StatementKind::Optimize)
          for (const Optimize::Element& e : s.as<Optimize>().elements) see(e.terms.size());
      }
    }
    Rule aux;
    aux.head.kind = HeadKind::Disjunction;
    // Levels move up by one so that clingo's default level 0 stays a valid DLV level (>= 1).
    Term level = c.level ? Term::binary(BinaryOp::Add, *c.level, intTerm(1)) : intTerm(1);
    std::vector<Term> args{c.maximize ? negated(c.weight) : c.weight, level};
    if (cost_lengths_differ_) args.push_back(intTerm(static_cast<std::int64_t>(c.terms.size())));
    for (const Term& t : c.terms) args.push_back(t);
    for (std::size_t i = c.terms.size(); i < cost_width_; ++i) args.push_back(intTerm(0));
    aux.head.disjuncts.push_back(atomLiteral(cost_predicate_, std::move(args), c.range));
    aux.body = c.body;
    Statement s;
    s.kind = StatementKind::Rule;
    s.data = aux;
    s.range = c.range;
    lowerRule(std::move(aux), s);
  }

  void finishCosts() {
    if (cost_predicate_.empty()) return;
    context_.current = cost_origin_;
    VariableNames vars;
    Term w = vars.fresh("W");
    Term l = vars.fresh("L");
    std::vector<Term> args{w, l};
    if (cost_lengths_differ_) args.push_back(vars.fresh("N"));
    for (std::size_t i = 0; i < cost_width_; ++i) args.push_back(vars.fresh("T"));
    WeakConstraint weak;
    weak.body.push_back(atomLiteral(cost_predicate_, std::move(args), cost_origin_));
    weak.weight = w;
    weak.level = l;
    weak.dlv_style = true;
    Statement s;
    s.kind = StatementKind::WeakConstraint;
    s.data = std::move(weak);
    s.range = cost_origin_;
    push(std::move(s), cost_origin_);
  }

  // ------------------------------------------------------------ output control

  void collectShows() {
    bool any = false;
    bool signature_shows = false;
    for (const Statement& s : context_.program.statements) {
      if (s.kind != StatementKind::Show) continue;
      any = true;
      context_.current = s.range;
      const Show& show = s.as<Show>();
      if (context_.family == Family::Core2 && !dlv2_) {
        context_.notExpressible(s.range, "'#show'", "ASP-Core-2 has no output directives");
        continue;
      }
      // `#show.` and `#show p/n.` hide what is not shown; `#show t : B.` alone hides nothing.
      if (show.kind != ShowKind::Term) signature_shows = true;
      if (show.kind == ShowKind::All) continue;
      if (show.kind == ShowKind::Signature) {
        if (show.classical_negation) {
          context_.notExpressible(s.range, "'#show' of a classically negated predicate");
          continue;
        }
        shown_.insert({std::string(show.predicate.str()), show.arity});
        continue;
      }
      // `#show p(X) : p(X).` shows p; `#show f(X) : B.` derives a fresh f and shows it.
      const Term& t = show.term;
      if (t.kind != TermKind::Function && t.kind != TermKind::Constant) {
        context_.notExpressible(s.range, "'#show' of a term that is not an atom",
                                fmt::format("{} shows atoms only", context_.targetName()));
        continue;
      }
      std::string name(t.name.str());
      std::size_t arity = t.kind == TermKind::Function ? t.args.size() : 0;
      bool identity = show.body.size() == 1 && show.body[0].kind == LiteralKind::Atom &&
                      show.body[0].sign == NafSign::None && !show.body[0].atom.classical_negation &&
                      show.body[0].atom.predicate == t.name && show.body[0].atom.args == t.args &&
                      distinctVariables(t.args);
      if (identity) {
        shown_.insert({name, arity});
        continue;
      }
      if (predicateNameUsed(name)) {
        context_.notExpressible(s.range, fmt::format("'#show {}' with a condition", name),
                                "the shown atoms would mix with the program's own atoms of that name");
        continue;
      }
      Rule r;
      r.head.kind = HeadKind::Disjunction;
      Atom a;
      a.predicate = t.name;
      a.args = t.args;
      a.range = t.range;
      r.head.disjuncts.push_back(Literal::ofAtom(a));
      r.body = show.body;
      show_rules_.push_back(ruleStatement(std::move(r), s));
      shown_.insert({name, arity});
    }
    show_filter_ = any && signature_shows;
  }

  static bool distinctVariables(const std::vector<Term>& args) {
    std::vector<Symbol> seen;
    for (const Term& t : args) {
      if (t.kind != TermKind::Variable || std::find(seen.begin(), seen.end(), t.name) != seen.end()) return false;
      seen.push_back(t.name);
    }
    return true;
  }

  bool predicateNameUsed(const std::string& name) const {
    for (const auto& [n, arity] : context_.names.signatures())
      if (n == name || n == "-" + name) return true;
    return false;
  }

  void finishShows() {
    for (const Statement& s : show_rules_) {
      context_.current = s.range;
      lowerRule(s.as<Rule>(), s);
    }
    if (context_.family == Family::Core2 && !dlv2_) return;
    if (!show_filter_) {
      // The program showed everything: keep it so, but hide the auxiliary predicates we invented.
      if (!context_.names.invented()) return;
      for (const auto& [name, arity] : context_.names.signatures()) shown_.insert({name, arity});
      show_filter_ = true;
      result_.dlv_options_for_aux = true;
    }
    if (dlv_) {
      // DLV's -filter selects by name, so every arity of a shown name must be shown.
      std::set<std::string> names;
      for (const auto& [name, arity] : shown_) names.insert(name[0] == '-' ? name.substr(1) : name);
      for (const auto& [n, arity] : context_.names.signatures()) {
        std::string base = n[0] == '-' ? n.substr(1) : n;
        if (names.count(base) && !shown_.count({n, arity})) {
          context_.notExpressible(context_.current, fmt::format("showing only some arities or signs of '{}'", base),
                                  "DLV's -filter selects predicates by name");
          return;
        }
      }
      if (names.empty()) names.insert(context_.names.freshPredicate("hv_nothing"));
      result_.dlv_options.push_back(fmt::format("-filter={}", fmt::join(names, ",")));
      return;
    }
    if (shown_.empty()) shown_.insert({context_.names.freshPredicate("hv_nothing"), 0});
    for (const auto& [name, arity] : shown_) {
      Show show;
      show.kind = ShowKind::Signature;
      show.classical_negation = name[0] == '-';
      show.predicate = Symbol::intern(show.classical_negation ? name.substr(1) : name);
      show.arity = arity;
      Statement s;
      s.kind = StatementKind::Show;
      s.data = std::move(show);
      push(std::move(s), context_.current);
    }
  }

  // ------------------------------------------------------------ state

  EmitContext& context_;
  EmitResult& result_;
  bool dlv_;
  bool dlv2_;
  bool maxint_from_const_ = false;
  Term maxint_;
  std::vector<Lowered> out_;
  std::vector<std::string> comments_;
  bool body_ok_ = true;
  bool dropped_ = false;
  std::size_t queries_ = 0;

  std::map<std::pair<std::int64_t, std::int64_t>, std::string> ranges_;
  std::map<std::string, std::string> complements_;  // choice atoms' complements for DLV
  std::vector<Statement> range_facts_;

  std::size_t cost_sources_ = 0;
  std::size_t dlv_weak_count_ = 0;
  std::size_t dlv_weak_seen_ = 0;
  bool direct_cost_ = false;
  std::string cost_predicate_;
  SourceRange cost_origin_;
  std::size_t cost_width_ = 0;
  bool cost_lengths_differ_ = false;

  std::set<std::pair<std::string, std::size_t>> shown_;
  std::vector<Statement> show_rules_;
  bool show_filter_ = false;

 public:
  std::vector<Statement> takeRangeFacts() { return std::move(range_facts_); }
};

}  // namespace

namespace {
std::vector<Lowered> lowerStrict(EmitContext& context, EmitResult& result) {
  StrictLowering lowering(context, result);
  std::vector<Lowered> body = lowering.run();
  // Range predicates first, so a reader sees the domains before their uses.
  std::vector<Lowered> out;
  for (Statement& s : lowering.takeRangeFacts()) {
    SourceRange r = s.range;
    out.push_back(Lowered{std::move(s), r, {}});
  }
  for (Lowered& l : body) out.push_back(std::move(l));
  return out;
}
}  // namespace

std::vector<Lowered> lowerForDlv(EmitContext& context, EmitResult& result) { return lowerStrict(context, result); }
std::vector<Lowered> lowerForCore2(EmitContext& context, EmitResult& result) { return lowerStrict(context, result); }

}  // namespace humanav::backend::detail
