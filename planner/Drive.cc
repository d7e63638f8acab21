#include "planner/Drive.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <map>

#include "ir/ProgramText.h"
#include "ir/Sort.h"
#include "kb/Schema.h"

namespace humanav::planner {

namespace {

// The values an argument of `sort` can take in a sensor fact; empty when not enumerable.
std::vector<std::string> sortValues(ir::Sort sort, int horizon, const std::set<std::string>& landmarks) {
  std::vector<std::string> values;
  if (sort == ir::Sort::Step) {
    for (int t = 1; t <= horizon; ++t) values.push_back(std::to_string(t));
  } else if (sort == ir::Sort::Landmark) {
    // These become program text (`#external hv_in(landmark(T,L)).`): only names of the sort.
    for (const auto& landmark : landmarks)
      if (!ir::programtext::landmarkProblem(landmark)) values.push_back(landmark);
  } else if (sort == ir::Sort::Exit) {
    for (int n = 1; n <= 4; ++n) values.push_back(std::to_string(n));
  } else {
    for (std::string_view constant : ir::sortConstants(sort)) values.emplace_back(constant);
  }
  return values;
}

// Landmark names used by facts and constraints, so that they can be declared up front.
void collectLandmarks(const std::vector<SensorFact>& facts, std::set<std::string>& out) {
  for (const auto& fact : facts)
    if (auto atom = splitAtom(fact.atom); atom && atom->predicate == "landmark" && atom->args.size() == 2)
      out.insert(atom->args[1]);
}

void collectLandmarks(const Problem& problem, std::set<std::string>& out) {
  for (const auto& constraint : problem.constraints())
    ir::forEachAtom(constraint.statement, [&](const ir::Atom& atom, bool, bool) {
      if (atom.predicate.str() == "landmark" && atom.args.size() == 2 && atom.args[1].kind == ir::TermKind::Constant)
        out.insert(std::string(atom.args[1].name.str()));
    });
  collectLandmarks(problem.scenarioFacts(), out);
}

std::optional<std::string> maneuverAtom(ir::Action action, int step) {
  auto predicate = ir::maneuverPredicate(action);
  if (!predicate) return std::nullopt;
  return std::string(*predicate) + "(" + std::to_string(step) + ")";
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string sensorAtom(const std::string& fact) { return "hv_in(" + fact + ")"; }

namespace {

// The sensor inputs of the schema whose facts drive can take as externals: every input but the
// horizon facts (fixed for the drive), with an enumerable sort for each argument.
struct SensorPredicate {
  std::string name;
  std::vector<std::vector<std::string>> columns;  // the values of each argument
};

std::vector<SensorPredicate> sensorPredicates(int horizon, const std::set<std::string>& landmarks) {
  std::vector<SensorPredicate> out;
  for (const auto& signature : kb::Schema::builtin().signatures()) {
    if (signature.role != ir::PredicateRole::Input) continue;
    std::string name(signature.name.str());
    // The horizon facts are fixed for the drive; only perception changes.
    if (name == "step" || name == "start" || name == "traffic") continue;
    SensorPredicate predicate{name, {}};
    bool enumerable = !signature.arguments.empty();
    for (ir::Sort sort : signature.arguments) {
      predicate.columns.push_back(sortValues(sort, horizon, landmarks));
      if (predicate.columns.back().empty()) enumerable = false;
    }
    if (enumerable) out.push_back(std::move(predicate));
  }
  return out;
}

// The bridge rule of a sensor predicate: the fact holds while its external does. A bridge rule
// rather than the fact itself as the external: the handbook may also derive the predicate
// (blocked/2 from closed_exit/2), and an atom with rules is no external.
std::string bridgeRule(const SensorPredicate& predicate) {
  std::string variables;
  for (std::size_t i = 0; i < predicate.columns.size(); ++i) variables += (i ? ",V" : "V") + std::to_string(i);
  return predicate.name + "(" + variables + ") :- " + sensorAtom(predicate.name + "(" + variables + ")") + ".\n";
}

}  // namespace

namespace {

// Calls `visit` with every fact of `predicate` (the product of its columns).
template <typename Visit>
void forEachFact(const SensorPredicate& predicate, Visit&& visit) {
  const auto& columns = predicate.columns;
  std::vector<std::size_t> index(columns.size(), 0);
  while (true) {
    std::string fact = predicate.name + "(";
    for (std::size_t i = 0; i < columns.size(); ++i) fact += (i ? "," : "") + columns[i][index[i]];
    fact += ")";
    visit(std::move(fact));
    std::size_t i = columns.size();
    while (i > 0 && ++index[i - 1] == columns[i - 1].size()) index[--i] = 0;
    if (i == 0) break;
  }
}

}  // namespace

SensorExternals sensorExternals(int horizon, const std::set<std::string>& landmarks) {
  SensorExternals out;
  for (const SensorPredicate& predicate : sensorPredicates(horizon, landmarks)) {
    out.text += bridgeRule(predicate);
    forEachFact(predicate, [&](std::string fact) {
      out.text += "#external " + sensorAtom(fact) + ".\n";
      out.facts.insert(std::move(fact));
    });
  }
  return out;
}

struct DriveSession::Impl {
  const Problem& problem;
  SourceManager& sources;
  DiagnosticEngine& diagnostics;
  DriveOptions options;
  std::set<std::string> landmarks;
  // Every sensor fact that can be an external (the schema's sensor inputs over the horizon, the
  // landmarks known): a report of one is assigned, or declared by a new grounding.
  std::set<std::string> coverable;
  // The externals of the current grounding: the junction kinds of every junction (the report that
  // nearly every event makes) and the reported facts. The other possible reports are not declared:
  // as externals over the whole horizon they grounded the detours and landmark places of every
  // junction (five times the program of `plan`, and as much more time per solve), while a
  // reported fact holds from then on, so the one that is not declared yet costs one grounding.
  std::set<std::string> declared;
  std::map<std::string, SensorFact> active;  // reported facts, by atom
  std::map<int, std::string> fixed;          // passed junctions: their maneuver atom
  std::unique_ptr<GroundProblem> ground;
  std::size_t events = 0;

  Impl(const Problem& p, SourceManager& s, DiagnosticEngine& d, DriveOptions o)
      : problem(p), sources(s), diagnostics(d), options(std::move(o)) {}

  // A fresh grounding with the junction kinds and every reported sensor fact as externals, the
  // reported ones set true.
  bool reground() {
    ground = std::make_unique<GroundProblem>(problem, diagnostics);
    ground->omitScenario();
    std::string text = "#defined hv_in/1.\n";  // no report of some predicates yet
    coverable.clear();
    declared.clear();
    for (const SensorPredicate& predicate : sensorPredicates(problem.horizon(), landmarks)) {
      text += bridgeRule(predicate);
      const bool every = predicate.name == "sensed";
      forEachFact(predicate, [&](std::string fact) {
        if (every || active.count(fact)) {
          text += "#external " + sensorAtom(fact) + ".\n";
          declared.insert(fact);
        }
        coverable.insert(std::move(fact));
      });
    }
    // A reported fact that no external covers (a predicate outside the schema's sensor inputs) is
    // added as a plain fact: it holds for the rest of the drive.
    for (const auto& [atom, fact] : active)
      if (!declared.count(atom)) text += atom + ".\n";
    ground->addText(std::move(text));
    if (!ground->ground()) return false;
    for (const auto& [atom, fact] : active)
      if (declared.count(atom) && !ground->solver().assignExternal(sensorAtom(atom), true)) return false;
    return true;
  }

  std::vector<std::string> fixedAssumptions() const {
    std::vector<std::string> out;
    for (const auto& [step, atom] : fixed) out.push_back(atom);
    return out;
  }

  int currentStep() const {
    int step = 1;
    while (fixed.count(step)) ++step;
    return step;
  }

  std::optional<NextManeuver> next(const PlanResult& plans) {
    int step = currentStep();
    if (plans.plans.empty() || step > problem.horizon()) return std::nullopt;
    NextManeuver next;
    next.step = step;
    std::set<std::string> offered;
    std::set<std::optional<int>> exits;
    for (const auto& plan : plans.plans) {
      const PlanStep& s = plan.steps[static_cast<std::size_t>(step - 1)];
      offered.insert(maneuverWord(s));
      exits.insert(s.exit);
    }
    if (offered.size() == 1) {
      next.maneuver = plans.plans.front().steps[static_cast<std::size_t>(step - 1)].maneuver;
      if (exits.size() == 1) next.exit = *exits.begin();
      // Enumeration may have stopped early: ask the solver whether any answer set does otherwise.
      if (next.maneuver) {
        if (plans.exhausted) {
          next.certain = true;
        } else if (auto atom = maneuverAtom(*next.maneuver, step)) {
          auto assumptions = fixedAssumptions();
          assumptions.push_back("-" + *atom);
          solver::SolveOptions one;
          one.model_limit = 1;
          next.certain = ground->solve(one, true, assumptions).status == solver::SolveStatus::Unsatisfiable;
        }
      }
    } else {
      next.options.assign(offered.begin(), offered.end());
    }
    return next;
  }

  // Deletion-based minimal conflict over the reported facts and the constraint statements, on the
  // same grounding: the facts' externals are left free and assumed instead while searching.
  std::vector<ConflictEntry> conflict() {
    struct Element {
      std::string atom;  // an external fact or a guard
      SourceRange range;
    };
    std::vector<Element> elements;
    for (const auto& [atom, fact] : active)
      if (declared.count(atom)) elements.push_back({sensorAtom(atom), fact.range});
    for (const auto& constraint : problem.constraints()) elements.push_back({constraint.guard, constraint.range});
    for (const auto& [atom, fact] : active)
      if (declared.count(atom)) ground->solver().assignExternal(sensorAtom(atom), std::nullopt);
    std::vector<bool> kept(elements.size(), true);
    auto unsatisfiable = [&]() {
      std::vector<std::string> assumptions = fixedAssumptions();
      for (std::size_t i = 0; i < elements.size(); ++i) assumptions.push_back((kept[i] ? "" : "-") + elements[i].atom);
      solver::SolveOptions one;
      one.model_limit = 1;
      return ground->solver().solve(one, assumptions).status == solver::SolveStatus::Unsatisfiable;
    };
    std::vector<ConflictEntry> out;
    if (unsatisfiable()) {
      for (std::size_t i = 0; i < elements.size(); ++i) {
        kept[i] = false;
        if (!unsatisfiable()) kept[i] = true;
      }
      for (std::size_t i = 0; i < elements.size(); ++i)
        if (kept[i]) out.push_back(conflictEntry(elements[i].range, sources));
    }
    for (const auto& [atom, fact] : active)
      if (declared.count(atom)) ground->solver().assignExternal(sensorAtom(atom), true);
    return out;
  }

  DriveUpdate replan(std::vector<SensorFact> facts, bool regrounded, std::string message,
                     std::chrono::steady_clock::time_point started) {
    DriveUpdate update;
    update.event = events;
    update.facts = std::move(facts);
    update.regrounded = regrounded;
    update.message = std::move(message);
    update.plans = collectPlans(*ground, fixedAssumptions(), options.model_limit);
    if (update.plans.status == solver::SolveStatus::Unsatisfiable) {
      update.impossible = true;
      update.conflict = conflict();
      std::string why;
      for (const auto& entry : update.conflict) why += (why.empty() ? "" : "; ") + conflictEntryToText(entry);
      if (!update.message.empty()) update.message += "; ";
      update.message += "the instruction cannot be followed any more" +
                        (why.empty() ? std::string(" (the knowledge base alone is inconsistent)") : ": " + why);
    } else {
      update.next = next(update.plans);
    }
    update.seconds = secondsSince(started);
    return update;
  }
};

DriveSession::DriveSession(const Problem& problem, SourceManager& sources, DiagnosticEngine& diagnostics,
                           DriveOptions options, const std::vector<SensorFact>& known_facts)
    : impl_(std::make_unique<Impl>(problem, sources, diagnostics, std::move(options))) {
  impl_->landmarks.insert(impl_->options.landmarks.begin(), impl_->options.landmarks.end());
  collectLandmarks(problem, impl_->landmarks);
  collectLandmarks(known_facts, impl_->landmarks);
  for (const auto& fact : problem.scenarioFacts()) impl_->active[fact.atom] = fact;
}

DriveSession::~DriveSession() = default;

bool DriveSession::start() { return impl_->reground(); }

DriveUpdate DriveSession::initial() { return impl_->replan({}, false, "", std::chrono::steady_clock::now()); }

DriveUpdate DriveSession::apply(const std::vector<SensorFact>& facts) {
  auto started = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  ++s.events;
  std::string message;
  bool needs_ground = !s.options.incremental;
  bool new_constant = false;  // a fact that no external of the schema covers (today's landmarks)
  for (const auto& fact : facts) {
    auto atom = splitAtom(fact.atom);
    // A new report on a junction's kind replaces the earlier one (perception corrects itself).
    if (atom && atom->predicate == "sensed" && atom->args.size() == 2) {
      for (auto it = s.active.begin(); it != s.active.end();) {
        auto old = splitAtom(it->first);
        if (old && old->predicate == "sensed" && old->args.size() == 2 && old->args[0] == atom->args[0] &&
            it->first != fact.atom) {
          message += (message.empty() ? "" : "; ") +
                     ("junction " + atom->args[0] + " is a " + atom->args[1] + ", not a " + old->args[1]);
          if (!needs_ground && s.declared.count(it->first))
            s.ground->solver().assignExternal(sensorAtom(it->first), false);
          it = s.active.erase(it);
        } else {
          ++it;
        }
      }
    }
    if (atom && atom->predicate == "landmark" && atom->args.size() == 2 && !s.landmarks.count(atom->args[1])) {
      s.landmarks.insert(atom->args[1]);
      needs_ground = true;
      new_constant = true;
    }
    s.active[fact.atom] = fact;
    // A fact that no external can cover (a predicate outside the schema's sensor inputs) becomes
    // a fact of a new grounding, and the update says so.
    if (!s.coverable.count(fact.atom)) new_constant = true;
    if (!needs_ground) {
      if (s.declared.count(fact.atom))
        s.ground->solver().assignExternal(sensorAtom(fact.atom), true);
      else
        needs_ground = true;  // not declared yet: a new grounding declares it
    }
  }
  // Where the instruction said its landmarks would be: a report elsewhere is said (its own field),
  // and plans nothing.
  std::vector<OffRouteSighting> off_route = offRouteSightings(s.options.sightings, facts);
  bool regrounded = false;
  if (needs_ground) {
    if (!s.reground()) {
      DriveUpdate failed;
      failed.event = s.events;
      failed.facts = facts;
      failed.plans.status = solver::SolveStatus::Error;
      failed.message = "the solver could not ground the problem";
      failed.off_route = std::move(off_route);
      return failed;
    }
    // The from-scratch baseline always grounds: not news; nor is declaring a fact that could
    // always be reported.
    regrounded = s.options.incremental && new_constant;
    if (regrounded) message += (message.empty() ? "" : "; ") + std::string("new constant: re-grounded");
  }
  DriveUpdate update = s.replan(facts, regrounded, std::move(message), started);
  update.off_route = std::move(off_route);
  return update;
}

void DriveSession::passed(int step) {
  Impl& s = *impl_;
  PlanResult plans = collectPlans(*s.ground, s.fixedAssumptions(), s.options.model_limit);
  auto next = s.next(plans);
  if (next && next->step == step && next->maneuver && next->certain)
    if (auto atom = maneuverAtom(*next->maneuver, step)) s.fixed[step] = *atom;
}

DriveUpdate DriveSession::pass(int step) {
  auto started = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  ++s.events;
  std::string message;
  for (int t = s.currentStep(); t <= step && t <= s.problem.horizon(); t = s.currentStep()) {
    passed(t);
    if (!s.fixed.count(t)) {
      message = "passed junction " + std::to_string(step) +
                ", but the plans do not agree on the maneuver at junction " + std::to_string(t) +
                "; it stays the next one";
      break;
    }
  }
  if (message.empty()) message = "passed junction " + std::to_string(step);
  return s.replan({}, false, std::move(message), started);
}

namespace {

nlohmann::ordered_json nextToJson(const std::optional<NextManeuver>& next) {
  if (!next) return nullptr;
  nlohmann::ordered_json j;
  j["step"] = next->step;
  if (next->maneuver)
    j["maneuver"] = std::string(ir::actionName(*next->maneuver));
  else
    j["maneuver"] = nullptr;
  if (next->exit) j["exit"] = *next->exit;
  if (!next->options.empty()) j["options"] = next->options;
  j["certain"] = next->certain;
  return j;
}

}  // namespace

std::vector<OffRouteSighting> offRouteSightings(const std::vector<ExpectedSighting>& sightings,
                                                const std::vector<SensorFact>& facts) {
  std::vector<OffRouteSighting> out;
  for (const auto& fact : facts) {
    auto atom = splitAtom(fact.atom);
    if (!atom || atom->predicate != "landmark" || atom->args.size() != 2) continue;
    int reported = 0;
    const std::string& step = atom->args[0];
    auto [end, error] = std::from_chars(step.data(), step.data() + step.size(), reported);
    if (error != std::errc() || end != step.data() + step.size()) continue;  // not a junction number
    const std::string& landmark = atom->args[1];
    auto expects = [&](const ExpectedSighting& seen) {
      return seen.junction == reported || (seen.between && seen.junction + 1 == reported);
    };
    bool described = false, expected = false;
    for (const auto& seen : sightings)
      if (seen.landmark == landmark) {
        described = true;
        expected = expected || expects(seen);
      }
    if (!described || expected) continue;
    for (const auto& seen : sightings)
      if (seen.landmark == landmark) out.push_back({landmark, reported, seen, fact.range});
  }
  return out;
}

std::string driveUpdateText(const DriveUpdate& update) {
  std::string out = "event " + std::to_string(update.event) + ": ";
  if (update.impossible) {
    out += "impossible";
  } else if (!update.next) {
    out += update.plans.plans.empty() ? "no plan" : "no junction left";
  } else if (update.next->maneuver) {
    out += "next junction " + std::to_string(update.next->step) + ": " +
           std::string(ir::actionName(*update.next->maneuver)) +
           (update.next->exit ? " (exit " + std::to_string(*update.next->exit) + ")" : "") +
           (update.next->certain ? "" : " (not certain)");
  } else {
    std::string options;
    for (const auto& option : update.next->options) options += (options.empty() ? "" : " | ") + option;
    out += "next junction " + std::to_string(update.next->step) + ": the plans disagree: " + options;
  }
  out += "; " + std::to_string(update.plans.answer_sets) + (update.plans.answer_sets == 1 ? " plan" : " plans") +
         (update.plans.exhausted ? "" : " (or more)") + "\n";
  for (const auto& sighting : update.off_route)
    out += "  off route: " + offRouteText(sighting) + ": the car may be off the described route\n";
  if (update.regrounded) out += "  regrounded\n";
  // The message names the conflicting statements; their text is the user's, so escaped for a terminal.
  if (!update.message.empty()) out += "  " + printable(update.message) + "\n";
  return out;
}

std::string offRouteText(const OffRouteSighting& sighting) {
  const ExpectedSighting& seen = sighting.expected;
  std::string where = !seen.between        ? "at junction " + std::to_string(seen.junction)
                      : seen.junction == 0 ? std::string("before junction 1")
                                           : "between junctions " + std::to_string(seen.junction) + " and " +
                                                 std::to_string(seen.junction + 1);
  return "the " + sighting.landmark + " was expected " + where + " but is reported at junction " +
         std::to_string(sighting.reported);
}

namespace {

nlohmann::ordered_json offRouteToJson(const std::vector<OffRouteSighting>& off_route) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& sighting : off_route)
    out.push_back({{"landmark", sighting.landmark},
                   {"reported_at", sighting.reported},
                   {"expected_at", sighting.expected.junction},
                   {"where", sighting.expected.between ? "on the road after it" : "at its junction"}});
  return out;
}

}  // namespace

nlohmann::ordered_json driveUpdateToJson(const DriveUpdate& update, bool timing) {
  nlohmann::ordered_json j;
  j["event"] = update.event;
  j["answer_sets"] = update.plans.answer_sets;
  j["next"] = nextToJson(update.next);
  nlohmann::ordered_json plans = nlohmann::ordered_json::array();
  for (const auto& plan : update.plans.plans) plans.push_back(planToJson(plan));
  j["plans"] = plans;
  if (!update.plans.exhausted) j["complete"] = false;
  if (update.impossible) {
    j["impossible"] = true;
    j["conflict"] = conflictToJson(update.conflict);
  }
  if (update.regrounded) j["regrounded"] = true;
  if (!update.off_route.empty()) j["off_route"] = offRouteToJson(update.off_route);
  if (!update.message.empty()) j["message"] = update.message;
  if (timing) j["ms"] = update.seconds * 1000.0;
  return j;
}

std::string driveUpdateLine(const DriveUpdate& update, bool timing, const nlohmann::ordered_json* stats) {
  // The members around the plans are few: as JSON values, cut where the plans go.
  nlohmann::ordered_json head;
  head["event"] = update.event;
  head["answer_sets"] = update.plans.answer_sets;
  head["next"] = nextToJson(update.next);
  nlohmann::ordered_json tail = nlohmann::ordered_json::object();
  if (!update.plans.exhausted) tail["complete"] = false;
  if (update.impossible) {
    tail["impossible"] = true;
    tail["conflict"] = conflictToJson(update.conflict);
  }
  if (update.regrounded) tail["regrounded"] = true;
  if (!update.off_route.empty()) tail["off_route"] = offRouteToJson(update.off_route);
  if (!update.message.empty()) tail["message"] = update.message;
  if (timing) tail["ms"] = update.seconds * 1000.0;
  if (stats) tail["stats"] = *stats;
  std::string out = dumpJson(head);
  out.pop_back();  // the closing brace
  out += ", \"plans\": [";
  for (std::size_t i = 0; i < update.plans.plans.size(); ++i) {
    if (i) out += ", ";
    appendPlanJson(out, update.plans.plans[i]);
  }
  out += "]";
  if (!tail.empty()) {
    std::string rest = dumpJson(tail);
    out += ", ";
    out.append(rest, 1, std::string::npos);  // without the opening brace
  } else {
    out += "}";
  }
  return out;
}

}  // namespace humanav::planner
