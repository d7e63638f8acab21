#include "planner/Verify.h"

#include <algorithm>

#include "ir/ProgramText.h"
#include "planner/Planner.h"
#include "solver/MinimalConflict.h"
#include "solver/Solver.h"

namespace humanav::planner {

std::string_view verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Correct: return "correct";
    case Verdict::UnderConstrained: return "under-constrained";
    case Verdict::OverConstrained: return "over-constrained";
    case Verdict::Wrong: return "wrong";
    case Verdict::Inconsistent: return "inconsistent";
  }
  return "wrong";
}

std::string expectedProgram(const ir::ManeuverSequence& expected) {
  std::string text = "#external hv_expect. [free]\n";  // free: switched by assumptions
  for (std::size_t i = 0; i < expected.steps.size(); ++i) {
    const ir::ManeuverStep& step = expected.steps[i];
    std::string t = std::to_string(i + 1);
    if (auto predicate = ir::maneuverPredicate(step.action))
      text += ":- hv_expect, not " + std::string(*predicate) + "(" + t + ").\n";
    if (step.action == ir::Action::Exit && step.exit)
      text += ":- hv_expect, not take_exit(" + t + "," + std::to_string(*step.exit) + ").\n";
    if (step.junction != ir::JunctionKind::Unknown)
      text += ":- hv_expect, not junction(" + t + "," + std::string(ir::junctionKindName(step.junction)) + ").\n";
    if (!step.landmark.empty()) {
      // The landmark is a value from the user: only a name of the landmark sort becomes text
      // (verify refuses the rest before it gets here; a library caller that did not gets a
      // constraint that no plan meets, never the text itself).
      ir::Term args[] = {ir::Term::integer(static_cast<std::int64_t>(i + 1)),
                         ir::Term::constant(Symbol::intern(step.landmark))};
      std::optional<std::string> atom;
      if (!ir::programtext::landmarkProblem(step.landmark)) atom = ir::programtext::groundAtomText("landmark", args);
      text += atom ? ":- hv_expect, not " + *atom + ".\n" : std::string(":- hv_expect.\n");
    }
  }
  return text;
}

ConflictEntry conflictEntry(const SourceRange& range, const SourceManager& sources) {
  ConflictEntry entry;
  PresumedLocation location = sources.presumedBegin(range);
  entry.file = std::string(location.file);
  entry.line = location.line;
  entry.text = std::string(sources.text(range));
  return entry;
}

namespace {

bool contains(const std::vector<Plan>& plans, const Plan& plan) {
  return std::binary_search(plans.begin(), plans.end(), plan, planLess);
}

// The statements (constraints, else scenario facts) that conflict with the knowledge base.
std::vector<ConflictEntry> findConflict(const Problem& problem, const SourceManager& sources,
                                        DiagnosticEngine& diagnostics) {
  std::vector<ConflictEntry> conflict;
  std::string kb = problem.kbEmitted().text + "\n" + problem.horizonText() + "\n" + inputDefinitions();
  std::vector<std::string> groups;
  for (const auto& constraint : problem.constraints()) groups.push_back(constraint.clingo);
  auto core = solver::minimalConflict(kb + "\n" + problem.scenarioText(), groups, diagnostics);
  if (core && !core->empty()) {
    for (std::size_t index : *core) conflict.push_back(conflictEntry(problem.constraints()[index].range, sources));
    return conflict;
  }
  // KB + scenario alone has no answer set: the sensor facts contradict each other or the KB.
  std::vector<std::string> facts;
  for (const auto& fact : problem.scenarioFacts()) facts.push_back(fact.atom + ".");
  auto fact_core = solver::minimalConflict(kb, facts, diagnostics);
  if (fact_core)
    for (std::size_t index : *fact_core)
      conflict.push_back(conflictEntry(problem.scenarioFacts()[index].range, sources));
  return conflict;
}

}  // namespace

std::optional<VerifyResult> verify(const Problem& problem, const ir::ManeuverSequence& expected, SourceManager& sources,
                                   DiagnosticEngine& diagnostics) {
  for (const ir::ManeuverStep& step : expected.steps) {
    if (step.landmark.empty()) continue;
    if (auto problem_text = ir::programtext::landmarkProblem(step.landmark)) {
      diagnostics.report(
          DiagId::ScenarioBadValue, step.range,
          "'" + ir::programtext::displayValue(step.landmark) + "' is not a landmark name: " + *problem_text);
      return std::nullopt;
    }
  }
  GroundProblem ground(problem, diagnostics);
  ground.addText(expectedProgram(expected));
  if (!ground.ground()) return std::nullopt;

  PlanResult constrained = collectPlans(ground, {"-hv_expect"}, 0, true);
  PlanResult intended = collectPlans(ground, {"hv_expect"}, 0, false);
  if (constrained.status == solver::SolveStatus::Error || intended.status == solver::SolveStatus::Error ||
      constrained.status == solver::SolveStatus::Unknown || intended.status == solver::SolveStatus::Unknown)
    return std::nullopt;

  VerifyResult result;
  result.answer_sets = constrained.answer_sets;
  result.expected_plans = intended.plans.size();
  if (constrained.plans.empty()) {
    result.verdict = Verdict::Inconsistent;
    result.conflict = findConflict(problem, sources, diagnostics);
    result.summary = "the constraints have no answer set with the knowledge base";
    if (intended.plans.empty()) result.summary += " (and the expected sequence is impossible in this scenario too)";
    return result;
  }
  for (const auto& plan : constrained.plans)
    if (!planFollows(plan, expected)) {
      result.counterexample = plan;
      break;
    }
  for (const auto& plan : intended.plans)
    if (!contains(constrained.plans, plan)) {
      result.missing = plan;
      break;
    }
  bool sound = !result.counterexample;
  bool complete = !result.missing;
  std::string sequence = formatManeuverSequence(expected);
  if (sound && complete) {
    result.verdict = Verdict::Correct;
    result.summary = "every answer set follows " + sequence + " and every realisation of it is an answer set";
  } else if (complete) {
    result.verdict = Verdict::UnderConstrained;
    result.summary = "the constraints admit a plan that breaks " + sequence;
  } else if (sound) {
    result.verdict = Verdict::OverConstrained;
    result.summary = "the constraints exclude a plan that realises " + sequence;
  } else {
    result.verdict = Verdict::Wrong;
    result.summary = "the constraints admit a plan that breaks " + sequence + " and exclude one that realises it";
  }
  return result;
}

nlohmann::ordered_json conflictEntryToJson(const ConflictEntry& entry) {
  nlohmann::ordered_json j;
  j["file"] = entry.file;
  j["line"] = entry.line;
  j["text"] = entry.text;
  return j;
}

nlohmann::ordered_json conflictToJson(const std::vector<ConflictEntry>& entries) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& entry : entries) out.push_back(conflictEntryToJson(entry));
  return out;
}

std::string conflictEntryToText(const ConflictEntry& entry) {
  return entry.file + ":" + std::to_string(entry.line) + ": " + entry.text;
}

nlohmann::ordered_json verifyResultToJson(const VerifyResult& result) {
  nlohmann::ordered_json j;
  j["verdict"] = std::string(verdictName(result.verdict));
  j["answer_sets"] = result.answer_sets;
  j["expected_plans"] = result.expected_plans;
  j["counterexample"] = result.counterexample ? nlohmann::ordered_json(planToJson(*result.counterexample))
                                              : nlohmann::ordered_json(nullptr);
  j["missing"] = result.missing ? nlohmann::ordered_json(planToJson(*result.missing)) : nlohmann::ordered_json(nullptr);
  j["conflict"] = conflictToJson(result.conflict);
  j["summary"] = result.summary;
  return j;
}

std::string verifyResultToText(const VerifyResult& result) {
  std::string out = "verdict: " + std::string(verdictName(result.verdict)) + "\n";
  out += result.summary + "\n";
  out += "answer sets: " + std::to_string(result.answer_sets) +
         ", expected plans: " + std::to_string(result.expected_plans) + "\n";
  if (result.counterexample)
    out += "counterexample (admitted, breaks the sequence): " + planToText(*result.counterexample) + "\n";
  if (result.missing) out += "missing (intended, excluded): " + planToText(*result.missing) + "\n";
  if (!result.conflict.empty()) {
    out += "smallest conflicting set:\n";
    for (const auto& entry : result.conflict) out += "  " + conflictEntryToText(entry) + "\n";
  }
  return out;
}

}  // namespace humanav::planner
