// `plan`: the answer sets of KB + scenario + constraints, read as maneuver plans.
#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/Plan.h"
#include "planner/Problem.h"
#include "solver/Solver.h"

namespace humanav::planner {

// The predicates a plan is read from (for #show).
const std::vector<std::string>& planSignatures();  // "junction/2", "cross_left/1", ...
// `#defined p/n.` for every sensor input of the schema: they are optional facts, and clingo would
// warn about each one that is absent.
std::string inputDefinitions();

// One grounding of a Problem in the embedded solver: the KB, horizon, scenario, the guarded
// constraints and any extra text (an expected sequence, sensor externals, explanation rules).
// Solving chooses which guards are on through assumptions, so the same grounding is reused.
class GroundProblem {
 public:
  GroundProblem(const Problem& problem, DiagnosticEngine& diagnostics, const solver::SolveOptions& options = {});
  // Adds clingo text to the base part before grounding (e.g. "#external hv_expect.").
  void addText(std::string text) { extra_.push_back(std::move(text)); }
  // Leaves the scenario facts out of the base (drive declares them as externals instead).
  void omitScenario() { include_scenario_ = false; }
  // Grounds `kb` (which must outlive the grounding) instead of the problem's emitted handbook.
  void replaceKb(const backend::EmitResult* kb) { kb_ = kb; }
  bool ground();
  // Models keep the text of their atoms (PlanResult::models); otherwise plans are read from the
  // symbols alone, without formatting an atom (what plan, verify and drive need).
  void keepAtomText() { keep_text_ = true; }
  bool keepsAtomText() const { return keep_text_; }
  // Solves with the constraint guards on (or off) plus further assumptions.
  solver::SolveResult solve(bool constraints_on, const std::vector<std::string>& assumptions = {});
  solver::SolveResult solve(const solver::SolveOptions& options, bool constraints_on,
                            const std::vector<std::string>& assumptions = {});
  solver::Solver& solver() { return *solver_; }
  const Problem& problem() const { return problem_; }

  // The guard assumptions ("hv_on(0)", ... or "-hv_on(0)", ...).
  std::vector<std::string> guardAssumptions(bool on) const;

 private:
  const Problem& problem_;
  std::unique_ptr<solver::Solver> solver_;
  std::vector<std::string> extra_;
  bool include_scenario_ = true;
  bool keep_text_ = false;
  const backend::EmitResult* kb_ = nullptr;
};

struct PlanResult {
  solver::SolveStatus status = solver::SolveStatus::Unknown;
  std::size_t answer_sets = 0;
  bool exhausted = true;                         // false: stopped at the model limit
  std::vector<Plan> plans;                       // sorted, distinct
  std::vector<std::vector<std::string>> models;  // the shown atoms of each answer set, in `plans` order
  std::string not_one_plan;                      // the first answer set that is not one plan (Plan::not_one_plan)
                                                 // (only when the grounding keeps atom text)
};

// Answer sets (all when model_limit is 0) of the ground problem with the constraints on.
PlanResult collectPlans(GroundProblem& ground, const std::vector<std::string>& assumptions = {},
                        std::size_t model_limit = 0, bool constraints_on = true);

// Reports [not-one-plan] when `result` holds an answer set that is not one plan; true when it did.
bool refuseNotOnePlan(const PlanResult& result, DiagnosticEngine& diagnostics);
bool refuseNotOnePlan(const Plan& plan, DiagnosticEngine& diagnostics);

// Loads nothing: grounds `problem` and enumerates its plans (nullopt, reported, when an answer set
// is not one plan).
std::optional<PlanResult> plan(const Problem& problem, DiagnosticEngine& diagnostics, std::size_t model_limit = 0);

nlohmann::ordered_json planResultToJson(const PlanResult& result);
// "Plan 1: 1 intersection: left, ...", one line per plan, then "Plans: N".
std::string planResultToText(const PlanResult& result);

}  // namespace humanav::planner
