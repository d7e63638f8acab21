// StrictLowering: statements, rules and pools.
#include "backend/StrictLowering.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "ir/Unpool.h"

namespace humanav::backend::detail {

Term StrictLowering::maxintAsNumber(const Term& t, std::int64_t value) {
  if (t.kind == TermKind::MaxInt) return Term::integer(value, t.range);
  Term copy = t;
  for (Term& a : copy.args) a = maxintAsNumber(a, value);
  return copy;
}

bool StrictLowering::isMaxintConstant(const Term& t) const {
  return maxint_from_const_ && t.kind == TermKind::Constant && t.name.str() == "maxint";
}

Term StrictLowering::maxintRestored(const Term& t) const {
  if (isMaxintConstant(t)) return maxint_;
  Term copy = t;
  for (Term& a : copy.args) a = maxintRestored(a);
  return copy;
}

std::vector<Lowered> StrictLowering::run() {
  collectCosts();
  collectShows();
  const auto& statements = context_.program.statements;
  if (dlv_ && context_.options.maxint && !context_.options.maxint_declared_elsewhere &&
      std::none_of(statements.begin(), statements.end(),
                   [](const Statement& s) { return s.kind == StatementKind::MaxInt; })) {
    Statement decl;  // --maxint N: DLV's -N=N, declared in the output
    decl.kind = StatementKind::MaxInt;
    decl.data = MaxIntDecl{*context_.options.maxint};
    push(std::move(decl), {});
  }
  for (const Statement& s : context_.program.statements) {
    context_.current = s.range;
    comments_ = s.comments;
    trailing_comments_ = s.trailing_comments;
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

void StrictLowering::push(Statement s, SourceRange origin) {
  Lowered l{std::move(s), origin, std::move(comments_), std::move(trailing_comments_)};
  comments_.clear();
  trailing_comments_.clear();
  out_.push_back(std::move(l));
}

void StrictLowering::statement(const Statement& s) {
  switch (s.kind) {
    case StatementKind::Rule: rule(s); break;
    case StatementKind::WeakConstraint:
      if (s.as<WeakConstraint>().dlv_style == dlv_) {  // already in the target's own form
        weakAsWritten(s);
      } else if (s.as<WeakConstraint>().dlv_style) {
        ++dlv_weak_seen_;
        Statement w = weakFromDlv(s, context_, maxint_,
                                  dlv_weak_count_ > 1 ? std::optional(std::int64_t(dlv_weak_seen_)) : std::nullopt);
        weakAsWritten(w);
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

void StrictLowering::refuse(const Statement& s, const std::string& what, const std::string& hint) {
  context_.notExpressible(s.range, fmt::format("'{}'", what), hint);
}

void StrictLowering::weakAsWritten(const Statement& s) {
  WeakConstraint w = s.as<WeakConstraint>();
  VariableNames vars;
  vars.reserveFrom(w.body);
  for (const Term& t : w.terms) vars.reserveFrom(t);
  vars.reserveFrom(w.weight);
  std::vector<Literal> body = literals(w.body, vars, s.range);
  Term weight = simpleOrLift(w.weight, body, vars);
  std::optional<Term> level;
  if (w.level) level = simpleOrLift(*w.level, body, vars);
  for (std::vector<Literal>& b : expandPools(body, s)) {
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

void StrictLowering::rule(const Statement& s) {
  const Rule& original = s.as<Rule>();
  // Comparison heads (ComparisonHeads.cc), then choice rules for classic DLV (ChoiceDisjunction.cc).
  std::vector<Rule> stage{original};
  if (hasComparisonHead(original)) stage = lowerComparisonHeads(original, context_);
  if (context_.failed) return;
  // Pools next, each alternative its own rule or element as clingo reads them: before the choice
  // rewrite, whose complement atoms must pair with single alternatives.
  std::vector<Rule> unpooled;
  for (const Rule& r : stage)
    for (Rule& expanded : expandRulePools(r, s)) unpooled.push_back(std::move(expanded));
  if (context_.failed) return;
  stage = std::move(unpooled);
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

void StrictLowering::rulePart(const Rule& r, const Statement& s) {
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
  lowerRule(r, s);
}

void StrictLowering::lowerRule(Rule r, const Statement& s) {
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

bool StrictLowering::dlvRangeFactOk(const Literal& head) {
  if (context_.family != Family::Dlv && !dlv2_) return false;  // ASP-Core-2: no ranges at all
  for (const Term& t : head.atom.args)
    if (containsKind(t, TermKind::Interval) && t.kind != TermKind::Interval) return false;
  return true;
}

std::vector<Rule> StrictLowering::expandRulePools(const Rule& r, const Statement& like) {
  ir::UnpoolResult unpooled = ir::unpool(
      ruleStatement(r, like), [](const Term&, bool) { return ir::PoolExpansion::Term; }, kMaxPoolExpansion);
  if (unpooled.status != ir::UnpoolResult::Status::Ok) {
    context_.notExpressible(like.range, "a pool expansion this large");
    return {};
  }
  std::vector<Rule> rules;
  for (Statement& expanded : unpooled.statements) rules.push_back(std::move(expanded.as<Rule>()));
  return rules;
}

std::vector<std::vector<Literal>> StrictLowering::expandPools(const std::vector<Literal>& body, const Statement& like) {
  Rule r;
  r.head.kind = HeadKind::None;
  r.body = body;
  std::vector<std::vector<Literal>> bodies;
  for (Rule& e : expandRulePools(r, like)) bodies.push_back(std::move(e.body));
  return bodies;
}

std::vector<Statement> StrictLowering::takeRangeFacts() { return std::move(range_facts_); }

}  // namespace humanav::backend::detail
