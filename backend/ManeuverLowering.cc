#include "backend/ManeuverLowering.h"

#include <fmt/format.h>

namespace humanav::backend {

using namespace ir;

namespace {

Term var(const char* name) { return Term::variable(Symbol::intern(name)); }
Term constant(std::string_view name) { return Term::constant(Symbol::intern(std::string(name))); }

Literal atom(std::string_view predicate, std::vector<Term> args, NafSign sign = NafSign::None) {
  Atom a;
  a.predicate = Symbol::intern(std::string(predicate));
  a.args = std::move(args);
  return Literal::ofAtom(std::move(a), sign);
}

Literal compare(CompareOp op, Term lhs, Term rhs) {
  return Literal::ofComparison(Comparison{op, std::move(lhs), std::move(rhs)});
}

// #count{T0 : landmark(T0,L)[, T0 > c]} = 0
Literal noLandmark(const std::string& landmark, int after) {
  Literal l;
  l.kind = LiteralKind::Aggregate;
  l.aggregate.function = AggregateFunction::Count;
  AggregateElement element;
  element.tuple.push_back(var("T0"));
  element.condition.push_back(atom("landmark", {var("T0"), constant(landmark)}));
  if (after > 0) element.condition.push_back(compare(CompareOp::Gt, var("T0"), Term::integer(after)));
  l.aggregate.elements.push_back(std::move(element));
  l.aggregate.right = Guard{CompareOp::Eq, Term::integer(0)};
  return l;
}

// The junctions with the feature, as atoms: feature(S,F), or junction(S,roundabout) for roundabouts.
Literal featureAtom(ir::Feature feature, const Term& at) {
  if (feature == ir::Feature::Roundabout) return atom("junction", {at, constant("roundabout")});
  return atom("feature", {at, constant(featureName(feature))});
}

// #count{S : feature(S,F), S > from, S <= upto} op n
Literal featureCount(ir::Feature feature, int from, const Term& upto, CompareOp op, int n) {
  Literal l;
  l.kind = LiteralKind::Aggregate;
  l.aggregate.function = AggregateFunction::Count;
  AggregateElement element;
  element.tuple.push_back(var("S"));
  element.condition.push_back(featureAtom(feature, var("S")));
  if (from > 0) element.condition.push_back(compare(CompareOp::Gt, var("S"), Term::integer(from)));
  element.condition.push_back(compare(CompareOp::Le, var("S"), upto));
  l.aggregate.elements.push_back(std::move(element));
  l.aggregate.right = Guard{op, Term::integer(n)};
  return l;
}

Statement constraint(std::vector<Literal> body, SourceRange range, const std::string& comment) {
  Rule rule;
  rule.head.kind = HeadKind::None;
  rule.body = std::move(body);
  Statement s;
  s.kind = StatementKind::Rule;
  s.data = std::move(rule);
  s.range = range;
  s.comments.push_back(" " + comment);
  return s;
}

std::string junctionWords(int n) { return fmt::format("junction {}", n); }

std::string actionWords(const ManeuverStep& step) {
  switch (step.action) {
    case Action::Left: return "turns left";
    case Action::Right: return "turns right";
    case Action::Straight: return "goes straight";
    case Action::UTurn: return "makes a U-turn";
    case Action::Exit: return fmt::format("takes exit {}", step.exit.value_or(0));
    case Action::Any: return "may do any maneuver";
  }
  return "";
}

// The literals that fail when `step` is not done at junction `at` (a term: a number or T / T1).
std::vector<std::pair<Literal, std::string>> requirements(const ManeuverStep& step, const Term& at) {
  std::vector<std::pair<Literal, std::string>> out;
  if (auto predicate = maneuverPredicate(step.action)) out.emplace_back(atom(*predicate, {at}, NafSign::Not), "");
  if (step.action == Action::Exit && step.exit)
    out.emplace_back(atom("take_exit", {at, Term::integer(*step.exit)}, NafSign::Not), "");
  bool implied = step.action == Action::Exit && step.junction == JunctionKind::Roundabout;
  if (step.junction != JunctionKind::Unknown && !implied)
    out.emplace_back(
        atom("junction", {at, constant(junctionKindName(step.junction))}, NafSign::Not),
        fmt::format("is {}", step.junction == JunctionKind::Intersection ? "an intersection" : "a roundabout"));
  return out;
}

}  // namespace

Program lowerManeuvers(const ManeuverSequence& sequence, std::string* unsupported) {
  Program program;
  program.dialect = Dialect::Clingo;
  int junction = 0;      // absolute junction of the last step before any landmark
  std::string landmark;  // the landmark anchor, once reached
  int prefix = 0;        // junctions 1..prefix come before the landmark
  int offset = 0;        // junctions after the landmark's
  // A counted feature anchor ("the second light"): the junction T where the n-th one is.
  std::vector<Literal> feature_anchor;  // the literals that bind T
  std::string feature_words;
  for (const ManeuverStep& step : sequence.steps) {
    bool anchored = !landmark.empty() || !feature_anchor.empty();
    if (anchored && (step.anchor == AnchorKind::Landmark || step.anchor == AnchorKind::Feature)) {
      // A second anchor counted from the first is not lowered for every route; the caller lowers
      // the sequence placed by a scenario instead.
      if (unsupported)
        *unsupported = "a second landmark or counted feature after '" + (landmark.empty() ? feature_words : landmark) +
                       "' is lowered only once a scenario places it";
      return program;
    }
    if (step.anchor == AnchorKind::Feature) {
      prefix = junction;
      offset = 0;
      int from = step.counted_from < 0 ? junction : std::min(step.counted_from, junction);
      int n = std::max(1, step.anchor_step);
      std::string name = std::string(featureName(step.feature));
      feature_words = fmt::format("{} {}",
                                  n == 1   ? "first"
                                  : n == 2 ? "second"
                                  : n == 3 ? "third"
                                           : fmt::format("{}th", n),
                                  name);
      std::string after = from > 0 ? fmt::format(" after junction {}", from) : "";
      feature_anchor.push_back(featureAtom(step.feature, var("T")));
      if (prefix > 0) feature_anchor.push_back(compare(CompareOp::Gt, var("T"), Term::integer(prefix)));
      feature_anchor.push_back(featureCount(step.feature, from, var("T"), CompareOp::Eq, n));
      std::vector<Literal> until = {atom("step", {var("T1")})};
      if (prefix > 0) until.push_back(compare(CompareOp::Gt, var("T1"), Term::integer(prefix)));
      until.push_back(featureCount(step.feature, from, var("T1"), CompareOp::Lt, n));
      until.push_back(atom("cross_straight", {var("T1")}, NafSign::Not));
      program.statements.push_back(constraint(
          std::move(until), step.range, fmt::format("Until the {}{}, the car goes straight.", feature_words, after)));
      for (auto& [literal, kind] : requirements(step, var("T"))) {
        std::vector<Literal> body = feature_anchor;
        body.push_back(literal);
        std::string what = kind.empty()
                               ? fmt::format("At the {}{} the car {}.", feature_words, after, actionWords(step))
                               : fmt::format("The junction of the {}{} {}.", feature_words, after, kind);
        program.statements.push_back(constraint(std::move(body), step.range, what));
      }
      continue;
    }
    if (!feature_anchor.empty()) {
      ++offset;
      for (auto& [literal, kind] : requirements(step, var("T1"))) {
        std::vector<Literal> body = feature_anchor;
        body.push_back(atom("step", {var("T1")}));
        body.push_back(compare(CompareOp::Eq, var("T1"), Term::binary(BinaryOp::Add, var("T"), Term::integer(offset))));
        body.push_back(literal);
        std::string what = kind.empty() ? fmt::format("At junction {} after the {} the car {}.", offset, feature_words,
                                                      actionWords(step))
                                        : fmt::format("Junction {} after the {} {}.", offset, feature_words, kind);
        program.statements.push_back(constraint(std::move(body), step.range, what));
      }
      continue;
    }
    if (step.anchor == AnchorKind::Landmark && landmark.empty()) {
      landmark = step.landmark;
      prefix = junction;
      offset = 0;
      auto guard = [&](std::vector<Literal> body, const char* variable) {
        if (prefix > 0) body.insert(body.begin() + 1, compare(CompareOp::Gt, var(variable), Term::integer(prefix)));
        return body;
      };
      std::string after = prefix > 0 ? fmt::format(" after junction {}", prefix) : "";
      program.statements.push_back(constraint(guard({atom("before_landmark", {var("T"), constant(landmark)}),
                                                     atom("cross_straight", {var("T")}, NafSign::Not)},
                                                    "T"),
                                              step.range,
                                              fmt::format("Until the {}{}, the car goes straight.", landmark, after)));
      program.statements.push_back(
          constraint(guard({atom("step", {var("T")}), noLandmark(landmark, prefix),
                            atom("cross_straight", {var("T")}, NafSign::Not)},
                           "T"),
                     step.range, fmt::format("While no {} is reported{}, the car goes straight.", landmark, after)));
      for (auto& [literal, kind] : requirements(step, var("T"))) {
        std::string what = kind.empty() ? fmt::format("At the {} the car {}.", landmark, actionWords(step))
                                        : fmt::format("The junction of the {} {}.", landmark, kind);
        program.statements.push_back(
            constraint(guard({atom("landmark", {var("T"), constant(landmark)}), literal}, "T"), step.range, what));
      }
      continue;
    }
    if (!landmark.empty()) {
      ++offset;
      for (auto& [literal, kind] : requirements(step, var("T1"))) {
        std::vector<Literal> body = {atom("landmark", {var("T"), constant(landmark)})};
        if (prefix > 0) body.push_back(compare(CompareOp::Gt, var("T"), Term::integer(prefix)));
        body.push_back(atom("step", {var("T1")}));
        body.push_back(compare(CompareOp::Eq, var("T1"), Term::binary(BinaryOp::Add, var("T"), Term::integer(offset))));
        body.push_back(literal);
        std::string where = offset == 1 ? fmt::format("At the junction after the {}", landmark)
                                        : fmt::format("At the {} junction after the {}",
                                                      offset == 2   ? "second"
                                                      : offset == 3 ? "third"
                                                                    : fmt::format("{}th", offset),
                                                      landmark);
        std::string what = kind.empty() ? fmt::format("{} the car {}.", where, actionWords(step))
                                        : fmt::format("{} the junction {}.", where, kind);
        program.statements.push_back(constraint(std::move(body), step.range, what));
      }
      continue;
    }
    ++junction;
    for (auto& [literal, kind] : requirements(step, Term::integer(junction))) {
      std::string what = kind.empty() ? fmt::format("At {} the car {}.", junctionWords(junction), actionWords(step))
                                      : fmt::format("Junction {} {}.", junction, kind);
      program.statements.push_back(constraint({literal}, step.range, what));
    }
  }
  return program;
}

EmitResult emitManeuvers(const ManeuverSequence& sequence, Dialect target, DiagnosticEngine& diagnostics) {
  EmitOptions options;
  options.target = target;
  return emit(lowerManeuvers(sequence), options, diagnostics);
}

}  // namespace humanav::backend
