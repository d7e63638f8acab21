// StrictLowering: weak constraints and #minimize/#maximize.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "backend/StrictLowering.h"
#include "ir/Unpool.h"

namespace humanav::backend::detail {

void StrictLowering::collectCosts() {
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
bool StrictLowering::tupleDeterminesInstance(const std::vector<Literal>& body, const std::vector<Term>& terms) {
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

bool StrictLowering::dlvWeightOk(const Term& t) { return t.kind == TermKind::Integer || t.kind == TermKind::Variable; }

void StrictLowering::costSource(const Statement& s) {
  std::vector<CostSource> sources;
  if (s.kind == StatementKind::WeakConstraint) {
    const WeakConstraint& w = s.as<WeakConstraint>();
    sources.push_back({w.body, w.weight, w.level, w.terms, false, s.range, &s});
  } else {
    const Optimize& o = s.as<Optimize>();
    for (const Optimize::Element& e : o.elements)
      sources.push_back({e.condition, e.weight, e.level, e.terms, o.maximize, e.range.valid() ? e.range : s.range, &s});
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

Term StrictLowering::negated(const Term& t) {
  if (t.kind == TermKind::Integer) return intTerm(-t.value);
  return Term::unary(UnaryOp::Minus, t, t.range);
}

// Every cost tuple (W, L, T...) of the program goes into one projection predicate, so that equal
// tuples count once, as in clingo; one DLV weak constraint then pays each projected tuple.
void StrictLowering::projectCost(const CostSource& c) {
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

void StrictLowering::finishCosts() {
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

}  // namespace humanav::backend::detail
