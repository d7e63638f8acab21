#include "planner/Describe.h"

#include <algorithm>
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

  // The candidate: what every plan agrees on, junction by junction.
  ir::ManeuverSequence candidate;
  for (int i = 0; i < horizon; ++i) {
    std::set<ir::Action> actions;
    std::set<ir::JunctionKind> kinds;
    std::optional<std::set<std::string>> landmarks;
    for (const Plan& p : plans->plans) {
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
    candidate.steps.push_back(s);
  }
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
