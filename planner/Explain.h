// `plan --explain`: why each maneuver of a plan is what it is. What is computed, precisely:
//
//  * KB rules: every handbook rule instance whose head is the maneuver atom and whose body holds in
//    the answer set. The solver finds them: each rule `h :- B.` gets a twin `hv_support(r, h,
//    hv_body(B+)) :- B, h.` (a fresh head predicate, so the answer sets do not change), and the
//    answer set then holds exactly the satisfied ground instances, with their positive body atoms.
//  * Sensor facts: the scenario facts reached by following those supports down through derived
//    body atoms (e.g. take_exit(2,1) <- junction(2,roundabout) <- sensed(2,roundabout)).
//  * Constraints: for every other maneuver the junction allows, the plan with only that step
//    changed is solved again; if it is no answer set, a subset-minimal set of constraint statements
//    that rule it out is found by deletion (guards switched by assumptions). When the knowledge
//    base and scenario alone rule it out, that is said instead.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/Plan.h"
#include "planner/Problem.h"
#include "planner/Verify.h"

namespace humanav::planner {

struct RuleUse {
  ConflictEntry rule;    // file:line and text of the rule
  std::string instance;  // the ground head atom it supports
};

struct Alternative {
  std::string maneuver;                    // "left", "straight", ...
  bool excluded_by_kb = false;             // the knowledge base and scenario rule it out on their own
  bool also_a_plan = false;                // another answer set does it: the constraints leave it open
  std::vector<ConflictEntry> constraints;  // subset-minimal set of statements that rule it out
};

struct StepExplanation {
  int step = 0;
  std::string maneuver;
  std::vector<RuleUse> rules;  // supports of the maneuver, junction kind and exit atoms
  std::vector<ConflictEntry> sensor_facts;
  std::vector<Alternative> alternatives;
};

struct PlanExplanation {
  Plan plan;
  std::vector<StepExplanation> steps;
};

// The support twins of the handbook's rules, as IR (emitted for clingo by the caller).
ir::Program supportRules(const ir::Program& kb);

std::optional<std::vector<PlanExplanation>> explain(const Problem& problem, SourceManager& sources,
                                                    DiagnosticEngine& diagnostics, std::size_t model_limit = 0);

nlohmann::ordered_json explanationToJson(const PlanExplanation& explanation);
std::string explanationToText(const PlanExplanation& explanation);

}  // namespace humanav::planner
