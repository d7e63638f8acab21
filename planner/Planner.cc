#include "planner/Planner.h"

#include <algorithm>
#include <numeric>

#include "kb/Schema.h"

namespace humanav::planner {

const std::vector<std::string>& planSignatures() {
  static const std::vector<std::string> signatures = {"junction/2", "cross_left/1", "cross_straight/1", "cross_right/1",
                                                      "u_turn/1",   "take_exit/2",  "detour/1",         "landmark/2"};
  return signatures;
}

namespace {

// planSignatures() as (name, arity), what the solver watches by literal.
const std::vector<std::pair<std::string, int>>& planSignatureList() {
  static const std::vector<std::pair<std::string, int>> list = [] {
    std::vector<std::pair<std::string, int>> out;
    for (const std::string& signature : planSignatures()) {
      std::size_t slash = signature.rfind('/');
      out.emplace_back(signature.substr(0, slash), std::stoi(signature.substr(slash + 1)));
    }
    return out;
  }();
  return list;
}

}  // namespace

std::string inputDefinitions() {
  std::string text;
  for (const auto& signature : kb::Schema::builtin().signatures())
    if (signature.role == ir::PredicateRole::Input) text += "#defined " + signature.display() + ".\n";
  return text;
}

GroundProblem::GroundProblem(const Problem& problem, DiagnosticEngine& diagnostics, const solver::SolveOptions& options)
    : problem_(problem), solver_(std::make_unique<solver::Solver>(diagnostics, options)) {
  solver_->setStats(problem.stats());
}

bool GroundProblem::ground() {
  const backend::EmitResult& kb = kb_ ? *kb_ : problem_.kbEmitted();
  // Every text here was written by humanav's emitter or the problem's own builders, and a rejection
  // ends this problem: clingo parses each once (addEmitted), not once to check and once to add.
  bool ok = solver_->addEmitted(kb.text, &kb.map);
  ok = ok && solver_->addEmitted(problem_.horizonText());
  if (include_scenario_) ok = ok && solver_->addEmitted(problem_.scenarioText());
  ok = ok && solver_->addEmitted(problem_.guardedConstraints().text, &problem_.guardedConstraints().map);
  std::string shows = problem_.guardExternals();
  for (const auto& signature : planSignatures()) shows += "#show " + signature + ".\n";
  shows += inputDefinitions();
  ok = ok && solver_->addEmitted(shows);
  for (const auto& text : extra_) ok = ok && solver_->addEmitted(text);
  return ok && solver_->ground();
}

std::vector<std::string> GroundProblem::guardAssumptions(bool on) const {
  std::vector<std::string> assumptions;
  for (const auto& constraint : problem_.constraints()) assumptions.push_back((on ? "" : "-") + constraint.guard);
  return assumptions;
}

solver::SolveResult GroundProblem::solve(bool constraints_on, const std::vector<std::string>& assumptions) {
  std::vector<std::string> all = guardAssumptions(constraints_on);
  all.insert(all.end(), assumptions.begin(), assumptions.end());
  return solver_->solve(all);
}

solver::SolveResult GroundProblem::solve(const solver::SolveOptions& options, bool constraints_on,
                                         const std::vector<std::string>& assumptions) {
  std::vector<std::string> all = guardAssumptions(constraints_on);
  all.insert(all.end(), assumptions.begin(), assumptions.end());
  return solver_->solve(options, all);
}

PlanResult collectPlans(GroundProblem& ground, const std::vector<std::string>& assumptions, std::size_t model_limit,
                        bool constraints_on) {
  solver::SolveOptions options;
  options.model_limit = model_limit;
  options.text_atoms = ground.keepsAtomText();
  options.symbol_atoms = !options.text_atoms;
  if (options.symbol_atoms) options.watched_signatures = planSignatureList();
  solver::SolveResult solved = ground.solve(options, constraints_on, assumptions);
  PlanResult result;
  result.status = solved.status;
  result.answer_sets = solved.model_count;
  result.exhausted = solved.exhausted;
  int horizon = ground.problem().horizon();
  std::vector<std::pair<Plan, std::vector<std::string>>> found;
  for (auto& model : solved.models)
    found.emplace_back(options.text_atoms ? readPlan(model.atoms, horizon)
                                          : readPlanSymbols(solved.watched_atoms, model.watched, horizon),
                       std::move(model.atoms));
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return planLess(a.first, b.first); });
  for (auto& [plan, atoms] : found) {
    if (result.not_one_plan.empty()) result.not_one_plan = plan.not_one_plan;
    if (!result.plans.empty() && result.plans.back() == plan) continue;
    result.plans.push_back(std::move(plan));
    result.models.push_back(std::move(atoms));
  }
  return result;
}

bool refuseNotOnePlan(const Plan& plan, DiagnosticEngine& diagnostics) {
  if (plan.not_one_plan.empty()) return false;
  diagnostics
      .report(DiagId::NotOnePlan, {}, "an answer set of the knowledge base is not one plan: " + plan.not_one_plan)
      .note(
          "the car does one maneuver at each junction of one kind and leaves a roundabout by one exit; a knowledge "
          "base (--kb) needs rules that say so, e.g. ':- maneuver(T,D1), maneuver(T,D2), D1 != D2.'");
  return true;
}

bool refuseNotOnePlan(const PlanResult& result, DiagnosticEngine& diagnostics) {
  Plan plan;
  plan.not_one_plan = result.not_one_plan;
  return refuseNotOnePlan(plan, diagnostics);
}

std::optional<PlanResult> plan(const Problem& problem, DiagnosticEngine& diagnostics, std::size_t model_limit) {
  GroundProblem ground(problem, diagnostics);
  if (!ground.ground()) return std::nullopt;
  PlanResult result = collectPlans(ground, {}, model_limit);
  if (result.status == solver::SolveStatus::Error) return std::nullopt;
  if (refuseNotOnePlan(result, diagnostics)) return std::nullopt;
  return result;
}

nlohmann::ordered_json planResultToJson(const PlanResult& result) {
  nlohmann::ordered_json j;
  j["answer_sets"] = result.answer_sets;
  nlohmann::ordered_json plans = nlohmann::ordered_json::array();
  for (const auto& p : result.plans) plans.push_back(planToJson(p));
  j["plans"] = plans;
  if (!result.exhausted) j["complete"] = false;
  return j;
}

std::string planResultToText(const PlanResult& result) {
  std::string out;
  for (std::size_t i = 0; i < result.plans.size(); ++i)
    out += "Plan " + std::to_string(i + 1) + ": " + planToText(result.plans[i]) + "\n";
  if (result.answer_sets == 0) out += "No plan: the constraints cannot be met (UNSATISFIABLE)\n";
  out += "Plans: " + std::to_string(result.answer_sets);
  if (!result.exhausted) out += "+ (stopped at the model limit)";
  out += "\n";
  return out;
}

}  // namespace humanav::planner
