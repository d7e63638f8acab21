// The program of the symbolic verifier (planner/Verify.h): added to the grounding of a problem laid
// out over route lengths (Problem::overRouteLengths), it turns each question of verify into one
// solve under an assumption `hv_mode(M)`:
//   consistent : a route, a report and a plan of KB + constraints (constraint guards on);
//   sound      : the same, where the plan breaks the expected sequence (`:- hv_follows.`);
//   complete   : a route, a report and a realisation of the sequence that violates an integrity
//                constraint (guards of the constraints off, of the rules on; `hv_viol(I)` is the
//                body of constraint I, derived beside them);
//   expected   : a route, a report and a realisation of the sequence (is it possible at all?).
// The sensor reports the scenario leaves open are free choices: every input of the schema over
// the junctions of the route, subject only to the handbook's own consistency rules (a roundabout
// where an exit is closed, no two kinds at one junction, ...). A landmark named by the
// constraints, the sequence or the scenario may be at one junction of the route or none, unless
// the scenario places it.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ir/Maneuver.h"
#include "planner/Problem.h"

namespace humanav::planner {

struct SymbolicProgram {
  std::string text;
  std::vector<std::string> varied;        // the inputs left free, for the scope ("sensed/2", "landmark(_,bank)")
  std::vector<std::string> shown_inputs;  // the input signatures shown, to read a witness's report
};

// nullopt when a constraint cannot be emitted as a violation rule (diagnosed).
std::optional<SymbolicProgram> symbolicProgram(const Problem& problem, const ir::ManeuverSequence& expected,
                                               bool vary_reports, DiagnosticEngine& diagnostics);

// The values of a counted sensor input (a Feature) that the scenario places: the check keeps them
// where the scenario says and nowhere else, as it does with landmarks, e.g. ("feature",
// "traffic_light") when the scenario reports lights at junctions 1 and 3.
std::set<std::pair<std::string, std::string>> scenarioPlacedValues(const Problem& problem);

// The landmark names whose place the check varies or the scenario fixes.
std::size_t landmarkNameCount(const Problem& problem, const ir::ManeuverSequence& expected);

// The assumptions that select a mode: "hv_mode(sound)" true, the others false.
std::vector<std::string> modeAssumptions(std::string_view mode);

// Whether statement `index` of the problem's constraints is an integrity constraint (its guard is
// off in the complete mode; the guards of rules stay on there).
bool isIntegrityConstraint(const ConstraintStatement& statement);

}  // namespace humanav::planner
