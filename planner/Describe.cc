#include "planner/Describe.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>

#include "frontend/nl/Instruction.h"
#include "planner/Planner.h"
#include "planner/Verify.h"

namespace humanav::planner {

namespace {

bool bareAny(const ir::ManeuverStep& step) {
  return step.action == ir::Action::Any && step.junction == ir::JunctionKind::Unknown && step.landmark.empty();
}

void trimFree(ir::ManeuverSequence& sequence) {
  while (!sequence.steps.empty() && bareAny(sequence.steps.back())) sequence.steps.pop_back();
}

// The reading proven by verify: every route from its reach upward and every sensor report.
bool provenBy(const Problem& problem, const ir::ManeuverSequence& reading, SourceManager& sources,
              DiagnosticEngine& diagnostics, DescribeResult* out = nullptr) {
  auto verdict = verify(problem, reading, sources, diagnostics);
  if (out && verdict) {
    out->scope = scopeText(verdict->scope);
    if (verdict->verdict != Verdict::Correct) out->not_proven = verdictLine(*verdict);
  }
  return verdict && verdict->verdict == Verdict::Correct;
}

std::string kindsOf(const Plan& plan) {
  std::string out;
  for (const auto& step : plan.steps) {
    if (!out.empty()) out += ',';
    out += ir::junctionKindName(step.junction);
  }
  return out;
}

// What every plan agrees on, junction by junction: the maneuver (else "any"), the kind, a landmark.
ir::ManeuverSequence agreedSteps(const std::vector<Plan>& plans, int horizon) {
  ir::ManeuverSequence agreed;
  for (int i = 0; i < horizon; ++i) {
    std::set<ir::Action> actions;
    std::set<ir::JunctionKind> kinds;
    std::optional<std::set<std::string>> landmarks;
    for (const Plan& p : plans) {
      const PlanStep& step = p.steps[static_cast<std::size_t>(i)];
      actions.insert(step.maneuver.value_or(ir::Action::Any));
      kinds.insert(step.junction);
      std::set<std::string> here(step.landmarks.begin(), step.landmarks.end());
      if (!landmarks)
        landmarks = here;
      else {
        std::set<std::string> common;
        std::set_intersection(landmarks->begin(), landmarks->end(), here.begin(), here.end(),
                              std::inserter(common, common.begin()));
        landmarks = common;
      }
    }
    ir::ManeuverStep s;
    s.action = actions.size() == 1 ? *actions.begin() : ir::Action::Any;
    if (kinds.size() == 1 && s.action != ir::Action::UTurn) s.junction = *kinds.begin();
    if (landmarks && !landmarks->empty()) s.landmark = *landmarks->begin();
    agreed.steps.push_back(s);
  }
  return agreed;
}

// What the constraints name: a counted feature (`feature(T,traffic_light)`) or a landmark
// (`landmark(T,church)`), with the junctions where the scenario reports it.
struct Named {
  ir::Feature feature = ir::Feature::None;
  std::string landmark;
  std::vector<int> reported;
};

std::optional<int> junctionNumber(const std::string& text) {
  int value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 1) return std::nullopt;
  return value;
}

std::vector<Named> namedInConstraints(const Problem& problem) {
  std::set<std::pair<std::string, std::string>> seen;  // (predicate, value)
  for (const auto& constraint : problem.constraints())
    ir::forEachAtom(constraint.statement, [&](const ir::Atom& atom, bool, bool) {
      std::string_view predicate = atom.predicate.str();
      if ((predicate == "feature" || predicate == "landmark") && atom.arity() == 2 &&
          atom.args[1].kind == ir::TermKind::Constant)
        seen.emplace(std::string(predicate), std::string(atom.args[1].name.str()));
    });
  std::vector<Named> out;
  for (const auto& [predicate, value] : seen) {
    Named named;
    if (predicate == "feature") {
      auto feature = ir::parseFeature(value);
      if (!feature || *feature == ir::Feature::None || *feature == ir::Feature::Roundabout) continue;
      named.feature = *feature;
    } else {
      named.landmark = value;
    }
    for (const auto& fact : problem.scenarioFacts())
      if (auto atom = splitAtom(fact.atom);
          atom && atom->predicate == predicate && atom->args.size() == 2 && atom->args[1] == value)
        if (auto junction = junctionNumber(atom->args[0]); junction && *junction <= problem.horizon())
          named.reported.push_back(*junction);
    std::sort(named.reported.begin(), named.reported.end());
    out.push_back(std::move(named));
  }
  return out;
}

bool turns(ir::Action action) { return action != ir::Action::Straight && action != ir::Action::Any; }

// The reading "... turn left at the second traffic light ..." of plans that turn at junction J, where
// `named` is at the junctions `at`: the steps before the last turn before J as they are, the step at
// J placed by what is there (the junctions between are crossed straight on), the steps after it.
// `keep_straights`: the straight steps after that turn are kept too ("go straight at the first
// junction, then turn left at the church": the church is not at junction 1).
std::optional<ir::ManeuverSequence> anchoredCandidate(const ir::ManeuverSequence& agreed, int junction,
                                                      const Named& named, const std::vector<int>& at,
                                                      bool keep_straights) {
  auto index = static_cast<std::size_t>(junction - 1);
  std::size_t turned = 0;  // junctions up to the last turn before J
  for (std::size_t i = 0; i < index; ++i)
    if (turns(agreed.steps[i].action) || keep_straights) turned = i + 1;
  for (std::size_t i = turned; i < index; ++i)
    if (agreed.steps[i].action != ir::Action::Straight) return std::nullopt;
  ir::ManeuverSequence candidate;
  for (std::size_t i = 0; i < turned; ++i) candidate.steps.push_back(agreed.steps[i]);
  ir::ManeuverStep step = agreed.steps[index];
  step.junction = ir::JunctionKind::Unknown;
  step.landmark.clear();
  if (named.feature != ir::Feature::None) {
    step.anchor = ir::AnchorKind::Feature;
    step.feature = named.feature;
    step.anchor_step = static_cast<int>(
        std::count_if(at.begin(), at.end(), [&](int j) { return j > static_cast<int>(turned) && j <= junction; }));
  } else {
    step.anchor = ir::AnchorKind::Landmark;
    step.landmark = named.landmark;
  }
  candidate.steps.push_back(step);
  for (std::size_t i = index + 1; i < agreed.steps.size(); ++i) candidate.steps.push_back(agreed.steps[i]);
  trimFree(candidate);
  return candidate;
}

// `candidate` in words, read back by the built-in reader: that reading is what is proven, so the
// words mean what is said. Not proven (the verdict): correct on every route checked, but the route
// bound does not reach a count of features.
std::optional<DescribeResult> provenInWords(const Problem& problem, SourceManager& sources, DiagnosticEngine& quiet,
                                            const ir::ManeuverSequence& candidate) {
  std::string words = frontend::sequenceToWords(candidate);
  FileId file = sources.addBuffer("<describe>", words, Origin::Synthesised);
  auto read = frontend::compileInstruction(file, sources, quiet);
  if (!read) return std::nullopt;
  auto verdict = verify(problem, *read, sources, quiet);
  if (!verdict || (verdict->verdict != Verdict::Correct && verdict->verdict != Verdict::NotProven)) return std::nullopt;
  DescribeResult out;
  out.maneuvers = *read;
  out.reading = words;
  out.proven = verdict->verdict == Verdict::Correct;
  out.scope = scopeText(verdict->scope);
  if (!out.proven) out.not_proven = verdictLine(*verdict);
  Reading only;
  only.maneuvers = *read;
  out.alternatives.push_back(only);
  out.readings = 1;
  out.anchored = true;
  return out;
}

// The reading in words of a step placed by a feature or landmark the constraints name, proven with
// verify: the words are read back by the built-in reader and that reading is what is proven, so the
// words mean what is said. Where the scenario does not report it, the plans are probed with it at
// every junction (a feature) or at one junction after another (a landmark, which is at one place).
std::optional<DescribeResult> anchoredReading(const Problem& problem, SourceManager& sources,
                                              const DescribeOptions& options) {
  int horizon = problem.horizon();
  DiagnosticEngine quiet(sources);  // probes and candidates that fail are not the user's errors
  for (const Named& named : namedInConstraints(problem)) {
    std::vector<std::vector<int>> probes;
    if (!named.reported.empty()) {
      probes.push_back(named.reported);
    } else if (named.feature != ir::Feature::None) {
      std::vector<int> every;
      for (int j = 1; j <= horizon; ++j) every.push_back(j);
      probes.push_back(every);
    } else {
      for (int j = 1; j <= horizon; ++j) probes.push_back({j});
    }
    std::string predicate = named.feature != ir::Feature::None ? "feature" : "landmark";
    std::string value =
        named.feature != ir::Feature::None ? std::string(ir::featureName(named.feature)) : named.landmark;
    for (const std::vector<int>& at : probes) {
      GroundProblem ground(problem, quiet);
      std::string facts;
      if (named.reported.empty())
        for (int j : at) facts += predicate + "(" + std::to_string(j) + "," + value + ").\n";
      ground.addText(facts);
      if (!ground.ground()) continue;
      PlanResult plans = collectPlans(ground, {}, options.model_limit);
      if (plans.plans.empty() || !plans.exhausted) continue;
      ir::ManeuverSequence agreed = agreedSteps(plans.plans, horizon);
      for (int junction : at) {
        if (!turns(agreed.steps[static_cast<std::size_t>(junction - 1)].action)) continue;
        for (bool keep_straights : {false, true})
          if (auto candidate = anchoredCandidate(agreed, junction, named, at, keep_straights))
            if (auto reading = provenInWords(problem, sources, quiet, *candidate)) {
              reading->answer_sets = plans.answer_sets;
              return reading;
            }
      }
    }
  }
  return std::nullopt;
}

}  // namespace

ir::ManeuverSequence planManeuvers(const Plan& plan) {
  ir::ManeuverSequence sequence;
  for (const auto& step : plan.steps) {
    ir::ManeuverStep s;
    s.action = step.maneuver.value_or(ir::Action::Any);
    if (s.action != ir::Action::UTurn) s.junction = step.junction;
    sequence.steps.push_back(s);
  }
  return sequence;
}

std::optional<DescribeResult> describe(const Problem& problem, SourceManager& sources, DiagnosticEngine& diagnostics,
                                       const DescribeOptions& options) {
  auto plans = plan(problem, diagnostics, options.model_limit);
  if (!plans) return std::nullopt;
  DescribeResult out;
  out.answer_sets = plans->answer_sets;
  out.exhausted = plans->exhausted;
  if (plans->plans.empty()) {
    out.inconsistent = true;
    out.reading = "the constraints allow no plan at all with the knowledge base (they are inconsistent)";
    return out;
  }
  int horizon = problem.horizon();

  // Constraints that name a counted feature or a landmark are read back by it, when that reading
  // is the meaning ("turn left at the second traffic light", not "at junction 2").
  if (out.exhausted)
    if (auto anchored = anchoredReading(problem, sources, options)) {
      anchored->answer_sets = out.answer_sets;
      anchored->alternatives.front().plans = plans->plans.size();
      return anchored;
    }

  // The candidate: what every plan agrees on, junction by junction.
  ir::ManeuverSequence candidate = agreedSteps(plans->plans, horizon);
  // Kinds first: a kind every plan has may come from the scenario rather than the constraints.
  ir::ManeuverSequence with_kinds = candidate;
  trimFree(candidate);
  if (out.exhausted && provenBy(problem, candidate, sources, diagnostics, &out)) {
    out.proven = true;
    out.not_proven.clear();
    for (auto& step : candidate.steps) {
      if (step.junction == ir::JunctionKind::Unknown) continue;
      ir::JunctionKind kept = step.junction;
      step.junction = ir::JunctionKind::Unknown;
      if (!provenBy(problem, candidate, sources, diagnostics)) step.junction = kept;
    }
    trimFree(candidate);
    out.maneuvers = candidate;
    out.reading = candidate.steps.empty() ? "no requirement: every plan of the knowledge base is allowed"
                                          : frontend::sequenceToWords(candidate);
    Reading only;
    only.maneuvers = candidate;
    only.plans = plans->plans.size();
    std::set<std::string> kinds;
    for (const Plan& p : plans->plans) kinds.insert(kindsOf(p));
    only.junctions.assign(kinds.begin(), kinds.end());
    out.alternatives.push_back(only);
    out.readings = 1;
    return out;
  }

  // No single exact reading: one per maneuver sequence of the plans.
  std::map<std::string, Reading> groups;
  std::map<std::string, std::set<std::string>> kinds;
  for (const Plan& p : plans->plans) {
    ir::ManeuverSequence sequence;
    for (const auto& step : p.steps) {
      ir::ManeuverStep s;
      s.action = step.maneuver.value_or(ir::Action::Any);
      sequence.steps.push_back(s);
    }
    std::string key = ir::formatManeuverSequence(sequence);
    Reading& reading = groups[key];
    reading.maneuvers = sequence;
    ++reading.plans;
    kinds[key].insert(kindsOf(p));
  }
  std::vector<Reading> all;
  for (auto& [key, reading] : groups) {
    reading.junctions.assign(kinds[key].begin(), kinds[key].end());
    all.push_back(reading);
  }
  std::stable_sort(all.begin(), all.end(), [](const Reading& a, const Reading& b) { return a.plans > b.plans; });
  out.readings = all.size();
  if (all.size() == 1 && !out.exhausted) {
    // The plans seen agree, but those not enumerated may not: no reading is claimed.
    out.reading = "the " + std::to_string(out.answer_sets) + " answer sets enumerated follow " +
                  frontend::sequenceToWords(all.front().maneuvers) +
                  ", but not every answer set was enumerated: raise -n to prove a reading";
  } else if (all.size() == 1) {
    // One sequence of maneuvers on this horizon, but it is not the meaning: only some junction
    // kinds, or a longer route or a sensor report breaks it (verify's verdict says which).
    out.maneuvers = with_kinds;
    trimFree(*out.maneuvers);
    out.reading = frontend::sequenceToWords(*out.maneuvers) + " (only with the junction kinds listed)";
    if (!out.not_proven.empty())
      out.reading = frontend::sequenceToWords(*out.maneuvers) + " on routes of " + std::to_string(horizon) +
                    " junctions, but not proven as the meaning: " + out.not_proven;
  } else {
    out.ambiguous = true;
    out.reading = "the constraints do not follow one sequence: they allow " + std::to_string(all.size()) + " readings" +
                  (out.exhausted ? "" : " (or more: not every answer set was enumerated)");
  }
  if (all.size() > options.max_alternatives) all.resize(options.max_alternatives);
  out.alternatives = std::move(all);
  return out;
}

nlohmann::ordered_json describeResultToJson(const DescribeResult& result) {
  nlohmann::ordered_json j;
  j["reading"] = result.reading;
  j["maneuvers"] = result.maneuvers ? nlohmann::ordered_json(ir::formatManeuverSequence(*result.maneuvers))
                                    : nlohmann::ordered_json(nullptr);
  j["ambiguous"] = result.ambiguous;
  nlohmann::ordered_json alternatives = nlohmann::ordered_json::array();
  for (const auto& reading : result.alternatives) {
    nlohmann::ordered_json a;
    a["maneuvers"] = ir::formatManeuverSequence(reading.maneuvers);
    a["plans"] = reading.plans;
    a["junctions"] = reading.junctions;
    alternatives.push_back(std::move(a));
  }
  j["alternatives"] = std::move(alternatives);
  j["readings"] = result.readings;
  j["proven"] = result.proven;
  j["anchored"] = result.anchored;
  j["scope"] = result.scope.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(result.scope);
  j["not_proven"] =
      result.not_proven.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(result.not_proven);
  j["answer_sets"] = result.answer_sets;
  j["exhausted"] = result.exhausted;
  return j;
}

std::string describeResultToText(const DescribeResult& result) {
  std::string out = "reading: " + result.reading + "\n";
  if (result.maneuvers) out += "maneuvers: " + ir::formatManeuverSequence(*result.maneuvers) + "\n";
  if (result.inconsistent) return out;
  if (result.proven) {
    out += "proven for " + result.scope + ": every plan follows it and every realisation of it is a plan\n";
    return out;
  }
  if (result.anchored) {
    out += result.not_proven + "\n";
    return out;
  }
  for (std::size_t i = 0; i < result.alternatives.size(); ++i) {
    const Reading& reading = result.alternatives[i];
    out += "  " + std::to_string(i + 1) + ". " + ir::formatManeuverSequence(reading.maneuvers) + "  (" +
           std::to_string(reading.plans) + (reading.plans == 1 ? " plan" : " plans") + "; junctions: ";
    std::size_t steps = reading.maneuvers.steps.size();
    if (steps < 20 && reading.junctions.size() == (std::size_t{1} << steps))
      out += "any kinds";
    else
      for (std::size_t k = 0; k < reading.junctions.size(); ++k) out += (k ? " | " : "") + reading.junctions[k];
    out += ")\n";
  }
  if (result.readings > result.alternatives.size())
    out += "  ... and " + std::to_string(result.readings - result.alternatives.size()) + " more\n";
  return out;
}

}  // namespace humanav::planner
