// The knowledge-base problems of the solver-backed checks (for check, fix, gate and the repair
// engine): one planner problem per scenario (or one without) holding the whole program, and one
// more per scenario on a route two junctions longer (for the subsumed and no-effect checks); and
// one run of every check over a program in memory. Nothing here prints: diagnostics go to the
// engine the caller gives.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "passes/Knowledge.h"
#include "passes/SolverAnalysis.h"
#include "planner/Problem.h"

namespace humanav::passes {

// The horizon: `given` when > 0, else the largest junction number in a KB step argument of the
// program (`cross_left(3)` names junction 3), at least `at_least` (the length of --expect, 0 when
// none); a program that names no junction gets `at_least`, or plan's default of 3.
int horizonOf(int given, const ir::Program& program, int at_least = 0);

// The KB file of a --kb value: "" for the built-in handbook ("builtin" or not given).
std::string kbFileOf(const std::string& kb);

struct KbRequest {
  std::string kb = "builtin";  // "builtin" or a file
  int horizon = 1;
  planner::Traffic traffic = planner::Traffic::Right;
  std::vector<std::pair<std::string, std::vector<planner::SensorFact>>> scenarios;  // name, facts
  bool allow_outside_fragment = false;                                              // planner/Fragment.h
};

struct KbSetup {
  std::deque<planner::Problem> problems;  // stable addresses for the context
  std::vector<std::string> scenario_names;
  std::vector<bool> longer_route;  // the problem is the same scenario on the horizon + 2
  int horizon = 1;
  // The context of the solver-backed checks over these problems (built on first use, after the
  // setup has reached its final place).
  SolverContext& solverContext();

 private:
  std::optional<SolverContext> context_;
};

// Builds the problems; errors go to `diagnostics`; nullopt when the KB or a problem does not load.
std::optional<KbSetup> loadKbSetup(SourceManager& sources, DiagnosticEngine& diagnostics, const ir::Program& program,
                                   const KbRequest& request);

// Where one run of every check reports, and the options it honours.
struct CheckEnvironment {
  SourceManager& sources;
  DiagnosticEngine& diagnostics;
  const DiagnosticOptions* diagnostic_options = nullptr;  // --warn, --no-warn, -Werror (may be null)
  Dialect requested = Dialect::Auto;                      // --from
  bool allow_scripts = false;
};

// Runs every check on `program` (with the knowledge and the solver context when given, the target
// dialect when given). Returns the number of errors the checks added.
std::size_t runAllChecks(ir::Program& program, const CheckEnvironment& environment, const Knowledge* knowledge,
                         SolverContext* solver, std::optional<Dialect> target, int horizon);

}  // namespace humanav::passes
