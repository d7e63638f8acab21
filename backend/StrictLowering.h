// The shared machinery of the DLV and ASP-Core-2 lowerings (internal to backend/). One rewrite per
// file: StrictLowering.cc (statements, rules and pools, which ir::unpool expands), StrictTerms.cc
// (literal lists and term lifting), StrictAggregates.cc, StrictCosts.cc (weak constraints and
// #minimize) and StrictShows.cc (#show and queries).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "backend/LoweringSupport.h"

namespace humanav::backend::detail {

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
  static Term maxintAsNumber(const Term& t, std::int64_t value);
  bool isMaxintConstant(const Term& t) const;
  Term maxintRestored(const Term& t) const;
  std::vector<Lowered> run();

 private:
  // ------------------------------------------------------------ output
  void push(Statement s, SourceRange origin);

  // ------------------------------------------------------------ statements
  void statement(const Statement& s);
  void refuse(const Statement& s, const std::string& what, const std::string& hint = {});
  void weakAsWritten(const Statement& s);

  // ------------------------------------------------------------ rules
  void rule(const Statement& s);
  void rulePart(const Rule& r, const Statement& s);
  void lowerRule(Rule r, const Statement& s);
  bool dlvRangeFactOk(const Literal& head);

  // ------------------------------------------------------------ literal lists
  std::vector<Literal> literals(const std::vector<Literal>& in, VariableNames& vars, SourceRange range,
                                const Rule* rule = nullptr);
  void appendLowered(const Literal& l, std::vector<Literal>& out, VariableNames& vars);

  // ------------------------------------------------------------ terms
  Term constantsSubstituted(const Term& t);
  std::optional<std::int64_t> bound(const Term& t);
  Term headTerm(const Term& t, std::vector<Literal>& body, VariableNames& vars, bool range_fact);
  Term bodyTerm(const Term& t, std::vector<Literal>& lifts, VariableNames& vars);
  Term simpleOrLift(const Term& t, std::vector<Literal>& lifts, VariableNames& vars);
  Term intervalsLifted(Term t, std::vector<Literal>& lifts, VariableNames& vars);
  std::optional<Literal> rangeAtom(const Term& interval, const Term& value, SourceRange range);
  Term flatten(Term t, std::vector<Literal>& lifts, VariableNames& vars);
  static bool isOneStep(const Term& t);
  std::optional<Literal> asBuiltin(const Term& step, const Term& result, std::vector<Literal>& lifts,
                                   VariableNames& vars);

  // ------------------------------------------------------------ pools
  // The strict targets have no pools: every pool expands (ir/Unpool.h), as clingo reads it.
  std::vector<Rule> expandRulePools(const Rule& r, const Statement& like);
  std::vector<std::vector<Literal>> expandPools(const std::vector<Literal>& body, const Statement& like);

  // ------------------------------------------------------------ aggregates
  bool directAggregateOk(const Aggregate& a);
  void aggregate(const Literal& l, std::size_t index, std::vector<Literal>& out, VariableNames& vars, SourceRange range,
                 const Rule* rule, const std::vector<Literal>& siblings);
  bool projectAggregate(Literal& l, std::size_t index, VariableNames& vars, SourceRange range, const Rule* rule,
                        const std::vector<Literal>& siblings);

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
  void collectCosts();
  static bool tupleDeterminesInstance(const std::vector<Literal>& body, const std::vector<Term>& terms);
  static bool dlvWeightOk(const Term& t);
  void costSource(const Statement& s);
  static Term negated(const Term& t);
  void projectCost(const CostSource& c);
  void finishCosts();

  // ------------------------------------------------------------ output control
  void collectShows();
  static bool distinctVariables(const std::vector<Term>& args);
  bool predicateNameUsed(const std::string& name) const;
  void finishShows();

  // ------------------------------------------------------------ state
  EmitContext& context_;
  EmitResult& result_;
  bool dlv_;
  bool dlv2_;
  bool maxint_from_const_ = false;
  Term maxint_;
  std::vector<Lowered> out_;
  std::vector<std::string> comments_;
  std::vector<std::string> trailing_comments_;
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
  std::vector<Statement> takeRangeFacts();
};

}  // namespace humanav::backend::detail
