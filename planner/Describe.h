// `describe`: constraints read back into words. The plans of KB + scenario + constraints are lifted
// into the Maneuver IR: step by step, the maneuver every plan agrees on (else "any"), the junction
// kind every plan agrees on when the constraints need it, trailing free steps dropped. That reading
// is then proven with `verify`: it is the meaning of the constraints only when the constraints are
// sound and complete for it. Otherwise the constraints do not follow one sequence, and the readings
// they allow are listed (one per maneuver sequence of the plans, with the junction kinds each needs).
//
// Readings name directions, not exits: a step "take exit 2" comes back as "roundabout:straight"
// (the exit a direction leads to depends on the traffic side; the plans show both).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ir/Maneuver.h"
#include "planner/Plan.h"
#include "planner/Problem.h"

namespace humanav::planner {

struct Reading {
  ir::ManeuverSequence maneuvers;  // over all junctions of the horizon (trailing free steps dropped)
  std::size_t plans = 0;
  std::vector<std::string> junctions;  // the junction kinds of its plans, "intersection,roundabout,..."
};

struct DescribeOptions {
  std::size_t model_limit = 20000;    // answer sets enumerated at most
  std::size_t max_alternatives = 20;  // readings listed at most (the count is always given)
};

struct DescribeResult {
  std::optional<ir::ManeuverSequence> maneuvers;  // the exact reading, when there is one
  std::string reading;                            // in words
  bool ambiguous = false;
  bool inconsistent = false;  // no plan at all
  bool exhausted = true;      // every answer set was seen
  std::size_t answer_sets = 0;
  std::vector<Reading> alternatives;  // when ambiguous (and the single one otherwise)
  std::size_t readings = 0;           // how many readings there are in all
  bool proven = false;                // verify called the reading correct (for `scope`)
  std::string scope;                  // what verify covered ("routes of 3 or more junctions and ...")
  std::string not_proven;             // verify's verdict line when the candidate reading was not correct
  // The reading places a step by a counted feature or a landmark that the constraints name; when
  // not proven, it is correct on every route checked (not_proven says how far).
  bool anchored = false;
};

std::optional<DescribeResult> describe(const Problem& problem, SourceManager& sources, DiagnosticEngine& diagnostics,
                                       const DescribeOptions& options = {});

// The maneuver of each plan step as a sequence ("left,roundabout:straight,right": kinds written).
ir::ManeuverSequence planManeuvers(const Plan& plan);

nlohmann::ordered_json describeResultToJson(const DescribeResult& result);
std::string describeResultToText(const DescribeResult& result);

}  // namespace humanav::planner
