#include "planner/RouteBound.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "ir/Visitor.h"
#include "kb/Schema.h"

namespace humanav::planner {

Locality predicateLocality(std::string_view name, std::size_t arity) {
  struct Entry {
    std::string_view name;
    std::size_t arity;
    Locality locality;
  };
  // Local: true at junction T because of T's own kind, maneuver and reports. Static: the same on
  // every route. RouteWide: depends on the junctions before or after T (the pose, the order of
  // landmarks), or on the route's length (the start).
  static constexpr Entry kTable[] = {
      {"step", 1, Locality::Local},
      {"stage", 1, Locality::Local},
      {"sensed", 2, Locality::Local},
      {"blocked", 2, Locality::Local},
      {"no_turn", 2, Locality::Local},
      {"one_way_against", 2, Locality::Local},
      {"landmark", 2, Locality::Local},
      {"closed_exit", 2, Locality::Local},
      {"feature", 2, Locality::Local},
      {"junction", 2, Locality::Local},
      {"cross_left", 1, Locality::Local},
      {"cross_straight", 1, Locality::Local},
      {"cross_right", 1, Locality::Local},
      {"u_turn", 1, Locality::Local},
      {"maneuver", 2, Locality::Local},
      {"take_exit", 2, Locality::Local},
      {"detour", 1, Locality::Local},
      {"detour_side", 2, Locality::Local},
      {"detour_turn", 3, Locality::Local},
      {"enters", 2, Locality::Local},
      {"sensed_kind", 1, Locality::Local},
      {"side_closed", 2, Locality::Local},
      {"traffic", 1, Locality::Static},
      {"traffic_side", 1, Locality::Static},
      {"turn", 3, Locality::Static},
      {"opposite", 2, Locality::Static},
      {"exit_direction", 3, Locality::Static},
      {"detour_pattern", 2, Locality::Static},
      {"vertical", 1, Locality::Static},
      {"horizontal", 1, Locality::Static},
      {"start", 3, Locality::RouteWide},
      {"heading", 2, Locality::Prefix},
      {"arrival_x", 2, Locality::RouteWide},
      {"arrival_y", 2, Locality::RouteWide},
      {"x_after", 2, Locality::RouteWide},
      {"y_after", 2, Locality::RouteWide},
      {"rejoin_x", 2, Locality::RouteWide},
      {"rejoin_y", 2, Locality::RouteWide},
      {"landmark_at", 3, Locality::RouteWide},
      {"after_landmark", 2, Locality::LandmarkOrder},
      {"before_landmark", 2, Locality::LandmarkOrder},
      {"next_step", 2, Locality::RouteWide},
      {"coord_succ", 2, Locality::RouteWide},
      {"landmark_first", 2, Locality::LandmarkOrder},
      {"landmark_x", 2, Locality::RouteWide},
      {"landmark_y", 2, Locality::RouteWide},
  };
  for (const Entry& entry : kTable)
    if (entry.name == name && entry.arity == arity) return entry.locality;
  return Locality::Unknown;
}

namespace {

using Signature = std::pair<std::string, std::size_t>;

Signature signatureOf(const ir::Atom& atom) { return {std::string(atom.predicate.str()), atom.arity()}; }

bool isStepSort(ir::Sort sort) { return sort == ir::Sort::Step || sort == ir::Sort::Stage; }

class Analysis {
 public:
  Analysis(const std::vector<const ir::Statement*>& statements, const RouteBoundOptions& options,
           const SourceManager& sources)
      : statements_(statements), options_(options), sources_(sources) {}

  RouteBound run() {
    bound_.from = std::max(1, options_.reach);
    if (!options_.builtin_kb) {
      fail("the bound is proven for the built-in handbook, whose rules are local in time; a --kb file may not be", {});
    }
    collectOwnAndConstants();
    for (const ir::Statement* statement : statements_) readsOnlyLocal(*statement);
    typeOwnPositions();
    checkRecursion();
    for (const ir::Statement* statement : statements_) analyseStatement(*statement);
    // The junctions that hold a landmark keep every before/after relation when others are deleted.
    if (reads_landmark_order_ || counts_landmarks_) protected_ += options_.landmark_names;
    std::int64_t m = std::max<std::int64_t>({bound_.from, largest_, options_.largest_scenario_step});
    bound_.largest_number = largest_;
    bound_.witness_junctions = witness_;
    bound_.counted_junctions = protected_;
    if (!failed_) {
      std::int64_t to = m + witness_ + protected_;
      if (to > options_.cap) {
        fail(fmt::format("the constraints would need routes of up to {} junctions checked (numbers up to {}, {} "
                         "junctions in one violation, {} for the counts), beyond the limit of {}",
                         to, largest_, witness_, protected_, options_.cap),
             {});
      } else {
        bound_.proven = true;
        bound_.to = static_cast<int>(std::max<std::int64_t>(to, bound_.from));
        return bound_;
      }
    }
    std::int64_t to = std::max<std::int64_t>(m + 1, bound_.from + options_.unproven_span);
    bound_.to = static_cast<int>(std::min<std::int64_t>(std::max<std::int64_t>(to, bound_.from), options_.cap));
    bound_.to = std::max(bound_.to, bound_.from);
    return bound_;
  }

 private:
  void fail(std::string reason, SourceRange where) {
    if (failed_) return;
    failed_ = true;
    bound_.reason = std::move(reason);
    bound_.where = where;
  }
  std::string quoted(const ir::Statement& statement) const {
    std::string text(sources_.text(statement.range));
    if (text.size() > 80) text = text.substr(0, 77) + "...";
    PresumedLocation location = sources_.presumedBegin(statement.range);
    return fmt::format("{}:{}: '{}'", location.file, location.line, text);
  }

  bool isOwn(const ir::Atom& atom) const { return own_.count(signatureOf(atom)) > 0; }
  bool isMaxInt(const ir::Term& term) const {
    return term.kind == ir::TermKind::MaxInt ||
           (term.kind == ir::TermKind::Constant && term.name.str() == "maxint" && !constants_.count("maxint"));
  }

  // #maxint grows with the route (4N+2). Only DLV's bound on a junction number is let through
  // (`T <= maxint`, `T = 0..maxint`, what `fix` writes for #succ): always true, as junction numbers
  // stay far below it; anything else that reads it is not covered.
  void checkMaxInt(const ir::Statement& statement, const std::set<std::string>& steps) {
    if (!uses_maxint_.count(&statement)) return;
    auto stepVar = [&](const ir::Term& t) {
      return t.kind == ir::TermKind::Variable && steps.count(std::string(t.name.str()));
    };
    auto bound = [&](const ir::Term& t) {
      return isMaxInt(t) || (t.kind == ir::TermKind::Interval && t.args.size() == 2 &&
                             t.args[0].kind == ir::TermKind::Integer && t.args[0].value <= 0 && isMaxInt(t.args[1]));
    };
    bool covered = true;
    ir::visit(statement, [&](const ir::Literal& literal) {
      if (literal.kind != ir::LiteralKind::Comparison) return;
      const ir::Comparison& c = literal.comparison;
      bool lhs_bound = bound(c.lhs), rhs_bound = bound(c.rhs);
      if (!lhs_bound && !rhs_bound) return;
      const ir::Term& other = lhs_bound ? c.rhs : c.lhs;
      ir::CompareOp op = lhs_bound ? ir::flip(c.op) : c.op;  // as `other op maxint`
      bool upper =
          op == ir::CompareOp::Le || op == ir::CompareOp::Lt ||
          (op == ir::CompareOp::Eq && (c.lhs.kind == ir::TermKind::Interval || c.rhs.kind == ir::TermKind::Interval));
      if (!stepVar(other) || !upper || literal.sign != ir::NafSign::None) covered = false;
    });
    int in_comparisons = 0, everywhere = 0;
    ir::visit(statement, [&](const ir::Literal& literal) {
      if (literal.kind == ir::LiteralKind::Comparison)
        for (const ir::Term* side : {&literal.comparison.lhs, &literal.comparison.rhs})
          ir::visit(*side, [&](const ir::Term& t) { in_comparisons += isMaxInt(t) ? 1 : 0; });
    });
    ir::visit(statement, [&](const ir::Term& t) { everywhere += isMaxInt(t) ? 1 : 0; });
    if (!covered || in_comparisons != everywhere)
      fail(fmt::format("{} uses #maxint, which grows with the route", quoted(statement)), statement.range);
  }

  void collectOwnAndConstants() {
    for (const ir::Statement* statement : statements_) {
      if (statement->kind == ir::StatementKind::Const) {
        const ir::Const& c = statement->as<ir::Const>();
        if (c.value.kind == ir::TermKind::Integer) constants_[std::string(c.name.str())] = c.value.value;
      }
      if (statement->kind != ir::StatementKind::Rule) continue;
      const ir::Rule& rule = statement->as<ir::Rule>();
      if (rule.head.kind != ir::HeadKind::Disjunction) continue;
      for (const auto& literal : rule.head.disjuncts)
        if (literal.kind == ir::LiteralKind::Atom &&
            !kb::Schema::builtin().lookup(literal.atom.predicate.str(), literal.atom.arity()))
          own_[signatureOf(literal.atom)].push_back(statement);
    }
  }

  void readsOnlyLocal(const ir::Statement& statement) {
    ir::visit(
        statement,
        [&](const ir::Atom& atom, const ir::Occurrence&) {
          if (isOwn(atom) || !kb::Schema::builtin().lookup(atom.predicate.str(), atom.arity())) return;
          Locality locality = predicateLocality(atom.predicate.str(), atom.arity());
          if (locality == Locality::LandmarkOrder) reads_landmark_order_ = true;
          // The heading after a junction named by its number: junctions up to it are never deleted.
          if (locality == Locality::Prefix && !atom.args.empty() && atom.args[0].kind == ir::TermKind::Integer) return;
          if (locality == Locality::RouteWide || locality == Locality::Unknown || locality == Locality::Prefix)
            fail(fmt::format("{} reads '{}/{}', which depends on the junctions before or after, not only on one "
                             "junction",
                             quoted(statement), atom.predicate.str(), atom.arity()),
                 statement.range);
        },
        [&](const ir::Term& term) {
          if (isMaxInt(term)) uses_maxint_.insert(&statement);
          if (term.kind == ir::TermKind::Integer)
            largest_ = std::max<std::int64_t>(largest_, term.value < 0 ? -term.value : term.value);
          if (term.kind == ir::TermKind::Constant)
            if (auto it = constants_.find(std::string(term.name.str())); it != constants_.end())
              largest_ = std::max<std::int64_t>(largest_, it->second < 0 ? -it->second : it->second);
        });
  }

  // The argument positions of own predicates that hold junction numbers, to a fixpoint.
  void typeOwnPositions() {
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& [signature, rules] : own_)
        for (const ir::Statement* statement : rules) {
          std::set<std::string> steps = stepVariables(*statement);
          const ir::Atom& head = statement->as<ir::Rule>().head.disjuncts.front().atom;
          for (std::size_t i = 0; i < head.args.size(); ++i) {
            const ir::Term& arg = head.args[i];
            bool step = arg.kind == ir::TermKind::Variable && steps.count(std::string(arg.name.str()));
            if (step && own_positions_[signature].insert(i).second) changed = true;
          }
        }
    }
  }

  bool stepPosition(const ir::Atom& atom, std::size_t i) const {
    if (auto it = own_positions_.find(signatureOf(atom)); it != own_positions_.end()) return it->second.count(i) > 0;
    if (isOwn(atom)) return false;
    const ir::PredicateSignature* signature = kb::Schema::builtin().lookup(atom.predicate.str(), atom.arity());
    return signature && i < signature->arguments.size() && isStepSort(signature->arguments[i]);
  }

  // The variables of a statement that hold junction numbers: those in step positions, and those
  // compared with one.
  std::set<std::string> stepVariables(const ir::Statement& statement) const {
    std::set<std::string> steps;
    ir::visit(statement, [&](const ir::Atom& atom, const ir::Occurrence&) {
      for (std::size_t i = 0; i < atom.args.size(); ++i)
        if (stepPosition(atom, i))
          ir::forEachVariable(atom.args[i], [&](const ir::Term& v) {
            if (v.kind == ir::TermKind::Variable) steps.insert(std::string(v.name.str()));
          });
    });
    for (bool changed = true; changed;) {
      changed = false;
      ir::visit(statement, [&](const ir::Literal& literal) {
        if (literal.kind != ir::LiteralKind::Comparison) return;
        std::set<std::string> vars;
        bool touches = false;
        for (const ir::Term* side : {&literal.comparison.lhs, &literal.comparison.rhs})
          ir::forEachVariable(*side, [&](const ir::Term& v) {
            if (v.kind != ir::TermKind::Variable) return;
            vars.insert(std::string(v.name.str()));
            touches = touches || steps.count(std::string(v.name.str()));
          });
        if (!touches) return;
        for (const auto& v : vars) changed = steps.insert(v).second || changed;
      });
    }
    return steps;
  }

  void checkRecursion() {
    // Own predicates reached from an own predicate's rules; any cycle defeats the witness count.
    std::map<Signature, int> state;  // 0 new, 1 on the path, 2 done
    std::function<bool(const Signature&)> cyclic = [&](const Signature& p) {
      int& s = state[p];
      if (s == 1) return true;
      if (s == 2) return false;
      s = 1;
      for (const ir::Statement* rule : own_[p]) {
        bool found = false;
        ir::visit(rule->as<ir::Rule>().body, ir::Occurrence{rule, false, true, false, false},
                  [&](const ir::Atom& atom, const ir::Occurrence&) {
                    if (!found && isOwn(atom)) found = cyclic(signatureOf(atom));
                  });
        if (found) {
          if (!failed_)
            fail(fmt::format("{} is recursive: a chain of its derivations can run over any number of junctions",
                             quoted(*rule)),
                 rule->range);
          return true;
        }
      }
      state[p] = 2;
      return false;
    };
    for (const auto& [signature, rules] : own_) cyclic(signature);
  }

  // Junctions one instance of an own atom needs (its rule's step variables, and those of the own
  // atoms it needs in turn), the largest over its rules.
  int weight(const Signature& p) {
    if (auto it = weights_.find(p); it != weights_.end()) return it->second;
    weights_[p] = 0;  // recursion is refused before this is used
    int best = 0;
    for (const ir::Statement* rule : own_[p]) best = std::max(best, statementWeight(*rule));
    return weights_[p] = best;
  }

  int statementWeight(const ir::Statement& statement) {
    int w = static_cast<int>(stepVariables(statement).size());
    const std::vector<ir::Literal>& body = statement.as<ir::Rule>().body;
    for (const ir::Literal& literal : body)
      if (literal.kind == ir::LiteralKind::Atom && literal.sign == ir::NafSign::None && isOwn(literal.atom))
        w += weight(signatureOf(literal.atom));
    return w;
  }

  // Whether an own predicate's rules quantify over a junction the head does not name
  // ("seen_left :- cross_left(T).").
  bool existential(const Signature& p) {
    for (const ir::Statement* rule : own_[p]) {
      std::set<std::string> steps = stepVariables(*rule);
      std::set<std::string> head;
      for (const ir::Term& arg : rule->as<ir::Rule>().head.disjuncts.front().atom.args)
        ir::forEachVariable(arg, [&](const ir::Term& v) { head.insert(std::string(v.name.str())); });
      for (const auto& v : steps)
        if (!head.count(v)) return true;
      for (const ir::Literal& literal : rule->as<ir::Rule>().body)
        if (literal.kind == ir::LiteralKind::Atom && isOwn(literal.atom) && existential(signatureOf(literal.atom)))
          return true;
    }
    return false;
  }

  static void variablesOf(const ir::Literal& literal, std::set<std::string>& out) {
    ir::visit(literal, ir::Occurrence{}, [&](const ir::Term& term) {
      if (term.kind == ir::TermKind::Variable) out.insert(std::string(term.name.str()));
    });
  }

  void analyseStatement(const ir::Statement& statement) {
    if (statement.kind != ir::StatementKind::Rule) return;
    const ir::Rule& rule = statement.as<ir::Rule>();
    std::set<std::string> steps = stepVariables(statement);
    checkMaxInt(statement, steps);
    if (failed_) return;
    auto isStep = [&](const ir::Term& v) {
      return v.kind == ir::TermKind::Variable && steps.count(std::string(v.name.str()));
    };
    // Arithmetic on junction numbers, and DLV's built-ins over them. One shape is let through: an
    // offset `T+d` (or #succ, #prec) from a junction T where the statement requires a landmark,
    // "the junction after the bus stop". Such an instance names a landmark's junction and the ones
    // within d of it: those are kept (counted_junctions), so no deletion can join it anew.
    std::set<std::string> offset_from;
    std::int64_t offset = 0;
    auto isOffset = [&](const ir::Term& term) {
      if (term.kind != ir::TermKind::Binary ||
          (term.binary_op != ir::BinaryOp::Add && term.binary_op != ir::BinaryOp::Sub) || term.args.size() != 2)
        return false;
      const ir::Term* var = &term.args[0];
      const ir::Term* number = &term.args[1];
      if (term.binary_op == ir::BinaryOp::Add && var->kind == ir::TermKind::Integer) std::swap(var, number);
      if (!isStep(*var) || number->kind != ir::TermKind::Integer) return false;
      offset_from.insert(std::string(var->name.str()));
      offset = std::max<std::int64_t>(offset, number->value < 0 ? -number->value : number->value);
      return true;
    };
    std::set<const ir::Term*> offsets;
    ir::visit(
        statement,
        [&](const ir::Literal& literal) {
          if (literal.kind == ir::LiteralKind::Builtin &&
              (literal.builtin.kind == ir::BuiltinKind::Succ || literal.builtin.kind == ir::BuiltinKind::Prec) &&
              literal.builtin.args.size() == 2 && isStep(literal.builtin.args[0]) &&
              literal.builtin.args[1].kind == ir::TermKind::Variable) {
            offset_from.insert(std::string(literal.builtin.args[0].name.str()));
            offset_from.insert(std::string(literal.builtin.args[1].name.str()));
            offset = std::max<std::int64_t>(offset, 1);
            return;
          }
          if (literal.kind == ir::LiteralKind::Builtin)
            for (const ir::Term& arg : literal.builtin.args)
              ir::forEachVariable(arg, [&](const ir::Term& v) {
                if (isStep(v))
                  fail(fmt::format("{} computes with the junction number {} (a DLV built-in)", quoted(statement),
                                   v.name.str()),
                       statement.range);
              });
        },
        [&](const ir::Term& term) {
          if (offsets.count(&term)) return;
          if (isOffset(term)) {
            offsets.insert(&term.args[0]);
            offsets.insert(&term.args[1]);
            return;
          }
          // Function terms and tuples only label junctions (`{ cross_left(T) : step(T) }` counts atoms);
          // arithmetic, intervals and pools compute with their numbers.
          if (term.kind != ir::TermKind::Binary && term.kind != ir::TermKind::Unary &&
              term.kind != ir::TermKind::Interval && term.kind != ir::TermKind::Pool)
            return;
          bool step = false;
          ir::forEachVariable(term, [&](const ir::Term& v) { step = step || isStep(v); });
          if (step)
            fail(fmt::format("{} computes with a junction number ('{}'), so the junctions past the largest number "
                             "it names are not all alike to it",
                             quoted(statement), sources_.text(term.range)),
                 statement.range);
        });
    if (failed_) return;
    if (!offset_from.empty()) {
      // The anchor: a landmark's junction (one at most, kept) or a junction of a feature value the
      // scenario places (at junctions <= m, never deleted).
      bool anchored = false;
      for (const ir::Literal& literal : rule.body) {
        if (literal.kind != ir::LiteralKind::Atom || literal.sign != ir::NafSign::None || literal.atom.arity() != 2 ||
            literal.atom.args[0].kind != ir::TermKind::Variable ||
            !offset_from.count(std::string(literal.atom.args[0].name.str())))
          continue;
        std::string name(literal.atom.predicate.str());
        const ir::Term& value = literal.atom.args[1];
        if (name == "landmark" || (value.kind == ir::TermKind::Constant &&
                                   options_.sparse_values.count({name, std::string(value.name.str())})))
          anchored = true;
      }
      if (!anchored) {
        fail(fmt::format("{} relates junctions by their numbers (an offset such as T+1) away from any landmark, so "
                         "a longer route can join junctions it could not join before",
                         quoted(statement)),
             statement.range);
        return;
      }
      protected_ += options_.landmark_names * static_cast<int>(2 * offset + 1);
      offset_witness_ += static_cast<int>(offset);
    }
    // Counting: aggregates and negated atoms over junctions the rest of the statement does not name.
    std::set<std::string> outer;  // variables outside aggregates
    for (const ir::Literal& literal : rule.body)
      if (literal.kind != ir::LiteralKind::Aggregate) variablesOf(literal, outer);
    for (const ir::Literal& literal : rule.head.disjuncts) variablesOf(literal, outer);
    for (const ir::Literal& literal : rule.body) {
      if (literal.kind == ir::LiteralKind::Aggregate) {
        analyseAggregate(statement, literal, steps, outer);
      } else if (literal.kind == ir::LiteralKind::Atom) {
        bool anonymous_step = false;
        for (std::size_t i = 0; i < literal.atom.args.size(); ++i)
          if (stepPosition(literal.atom, i) && literal.atom.args[i].kind == ir::TermKind::Anonymous)
            anonymous_step = true;
        bool negative = literal.sign != ir::NafSign::None;
        if (negative && anonymous_step) protected_ += 1 + ownWeight(literal.atom);
        if (negative && isOwn(literal.atom) && existential(signatureOf(literal.atom))) {
          std::set<std::string> vars;
          variablesOf(literal, vars);
          if (!vars.empty())
            fail(fmt::format("{} negates '{}', whose rules look for some junction relative to another one",
                             quoted(statement), sources_.text(literal.range)),
                 statement.range);
          else
            protected_ += ownWeight(literal.atom);
        }
      }
    }
    if (rule.head.kind == ir::HeadKind::None)
      witness_ = std::max(witness_, statementWeight(statement) + offset_witness_);
    offset_witness_ = 0;
  }

  int ownWeight(const ir::Atom& atom) { return isOwn(atom) ? weight(signatureOf(atom)) : 0; }

  void analyseAggregate(const ir::Statement& statement, const ir::Literal& literal, const std::set<std::string>& steps,
                        const std::set<std::string>& outer) {
    const ir::Aggregate& aggregate = literal.aggregate;
    auto stepVar = [&](const ir::Term& v) {
      return v.kind == ir::TermKind::Variable && steps.count(std::string(v.name.str()));
    };
    if (aggregate.function == ir::AggregateFunction::Times) {
      fail(fmt::format("{} multiplies over junctions (#times)", quoted(statement)), statement.range);
      return;
    }
    bool local_step = false, global = false;
    int element_weight = 0;
    for (const ir::AggregateElement& element : aggregate.elements) {
      std::set<std::string> vars;
      for (const ir::Term& t : element.tuple)
        ir::forEachVariable(t, [&](const ir::Term& v) {
          if (v.kind == ir::TermKind::Variable) vars.insert(std::string(v.name.str()));
        });
      for (const ir::Literal& c : element.condition) {
        variablesOf(c, vars);
        if (c.kind == ir::LiteralKind::Atom) {
          for (std::size_t i = 0; i < c.atom.args.size(); ++i)
            if (stepPosition(c.atom, i) && c.atom.args[i].kind == ir::TermKind::Anonymous) local_step = true;
          if (isOwn(c.atom)) {
            if (existential(signatureOf(c.atom))) {
              fail(fmt::format("{} counts '{}', whose rules look for some junction relative to another one",
                               quoted(statement), sources_.text(c.range)),
                   statement.range);
              return;
            }
            element_weight += weight(signatureOf(c.atom));
          }
        }
      }
      for (const auto& v : vars) {
        bool is_step = steps.count(v) > 0;
        if (outer.count(v))
          global = true;
        else if (is_step)
          local_step = true;
      }
      // #sum/#sum+ weights: constant and not negative (a weight that is a junction number grows
      // with the route; a negative one makes the sum fall as junctions are added).
      if ((aggregate.function == ir::AggregateFunction::Sum || aggregate.function == ir::AggregateFunction::SumPlus) &&
          !element.tuple.empty()) {
        const ir::Term& w = element.tuple.front();
        bool ok =
            (w.kind == ir::TermKind::Integer && w.value >= 0) ||
            (aggregate.function == ir::AggregateFunction::SumPlus && !stepVar(w) && w.kind != ir::TermKind::Variable);
        if (!ok) {
          fail(fmt::format("{} sums weights that are not constant non-negative numbers", quoted(statement)),
               statement.range);
          return;
        }
      }
    }
    // A guard that is a variable compared with a junction number compares a count with a place.
    for (const auto* guard : {&aggregate.left, &aggregate.right})
      if (*guard && stepVar((*guard)->term)) {
        fail(fmt::format("{} compares a count with a junction number", quoted(statement)), statement.range);
        return;
      }
    if (!local_step) return;  // the elements are at the junctions the statement names
    if (global) {
      // Counting relative to another junction ("the second light": #count{S : feature(S,traffic_light),
      // S <= T} = 2) is covered when every element is at a sparse place: a landmark (one junction at
      // most, kept) or a feature value the scenario places (at junctions <= m, never deleted).
      for (const ir::AggregateElement& element : aggregate.elements) {
        bool sparse = false;
        for (const ir::Literal& c : element.condition) {
          if (c.kind != ir::LiteralKind::Atom || c.sign != ir::NafSign::None || c.atom.arity() != 2) continue;
          std::string name(c.atom.predicate.str());
          const ir::Term& value = c.atom.args[1];
          if (name == "landmark") {
            sparse = true;
            counts_landmarks_ = true;
          } else if (value.kind == ir::TermKind::Constant &&
                     options_.sparse_values.count({name, std::string(value.name.str())})) {
            sparse = true;
          }
        }
        if (!sparse) {
          fail(fmt::format("{} counts junctions relative to another junction", quoted(statement)), statement.range);
          return;
        }
      }
      return;
    }
    // K+1 contributors keep every comparison of the count with a number up to K: K is the count's
    // own bound when it is written as a number, else the largest number the constraints name.
    std::int64_t threshold = 0;
    bool numeric = true;
    for (const auto* guard : {&aggregate.left, &aggregate.right})
      if (*guard) {
        if ((*guard)->term.kind == ir::TermKind::Integer)
          threshold = std::max<std::int64_t>(threshold,
                                             (*guard)->term.value < 0 ? -(*guard)->term.value : (*guard)->term.value);
        else
          numeric = false;
      }
    if (!numeric) threshold = largest_;
    protected_ += static_cast<int>(std::min<std::int64_t>(threshold + 1, 1 << 20)) * (1 + element_weight);
  }

  const std::vector<const ir::Statement*>& statements_;
  const RouteBoundOptions& options_;
  const SourceManager& sources_;
  RouteBound bound_;
  bool failed_ = false;
  bool reads_landmark_order_ = false;
  std::set<const ir::Statement*> uses_maxint_;
  bool counts_landmarks_ = false;
  int offset_witness_ = 0;
  std::int64_t largest_ = 0;
  int witness_ = 0;
  int protected_ = 0;
  std::map<std::string, std::int64_t> constants_;
  std::map<Signature, std::vector<const ir::Statement*>> own_;
  std::map<Signature, std::set<std::size_t>> own_positions_;
  std::map<Signature, int> weights_;
};

}  // namespace

RouteBound deriveRouteBound(const std::vector<const ir::Statement*>& statements, const RouteBoundOptions& options,
                            const SourceManager& sources) {
  return Analysis(statements, options, sources).run();
}

}  // namespace humanav::planner
