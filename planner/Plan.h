// Plans: what an answer set of KB + scenario + constraints says the car does at each junction.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Maneuver.h"
#include "solver/Solver.h"

namespace humanav::planner {

// A ground atom as clingo prints it, split into its name and top-level arguments.
struct GroundAtom {
  std::string predicate;
  std::vector<std::string> args;
};
std::optional<GroundAtom> splitAtom(std::string_view text);

struct PlanStep {
  int step = 0;
  ir::JunctionKind junction = ir::JunctionKind::Unknown;
  std::optional<ir::Action> maneuver;  // Left, Straight, Right or UTurn; nullopt if the model has none
  std::optional<int> exit;             // the roundabout exit taken
  bool detour = false;                 // the plan goes around a block at this junction
  std::vector<std::string> landmarks;  // landmarks known at this junction, sorted
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

struct Plan {
  std::vector<PlanStep> steps;  // steps 1..horizon, in order
  bool detour = false;          // some step is a detour
  // Not empty when the answer set is not one plan: a junction with two maneuvers, two kinds or two
  // exits (a knowledge base without the handbook's "exactly one" rules). Such a model is refused,
  // never printed as a clean plan. E.g. "junction 2 has two maneuvers: cross_left and u_turn".
  std::string not_one_plan;
  friend bool operator==(const Plan& a, const Plan& b) { return a.steps == b.steps; }
};

// Deterministic order: step by step, by junction kind, maneuver, exit, detour.
bool planLess(const Plan& a, const Plan& b);
void sortPlans(std::vector<Plan>& plans);  // sorts and removes duplicates

// Reads the plan out of an answer set's atoms (steps 1..horizon; atoms for other steps are ignored).
Plan readPlan(const std::vector<std::string>& atoms, int horizon);
// The same from the model's symbols (no text): equal to readPlan on the atoms' text.
Plan readPlanSymbols(const std::vector<solver::ModelAtom>& atoms, int horizon);
// The same from the true atoms of the watched signatures (indices into `table`: the
// SolveResult's watched_atoms and a Model's watched).
Plan readPlanSymbols(const std::vector<solver::ModelAtom>& table, const std::vector<std::uint32_t>& atoms, int horizon);

// The step's maneuver in the words of the JSON output: "left", "straight", "right", "u_turn".
std::string maneuverWord(const PlanStep& step);

nlohmann::ordered_json stepToJson(const PlanStep& step);
// Key order as in the issue: step, junction, maneuver, exit.
nlohmann::ordered_json planToJson(const Plan& plan);
// One line of JSON spaced as in the examples: `{"step": 1, "junction": "intersection"}`.
std::string dumpJson(const nlohmann::ordered_json& value);
// Appends dumpJson(planToJson(plan)), written directly (drive prints a hundred plans per event).
void appendPlanJson(std::string& out, const Plan& plan);

// One readable line: "1 intersection: left, 2 roundabout: straight (exit 2), 3 intersection: right".
std::string planToText(const Plan& plan);

// Whether a plan realises an expected sequence step by step from junction 1 (steps past the end of
// the sequence are free). Exit N requires a roundabout and that exit; a kind or landmark on a step
// is required too.
bool planFollows(const Plan& plan, const ir::ManeuverSequence& expected);

}  // namespace humanav::planner
