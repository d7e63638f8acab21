// The knowledge-base problems of the solver-backed checks, for `check`, `fix` and `gate` with --kb:
// one planner problem per scenario (or one without) holding the whole program, and one more per
// scenario on a route two junctions longer (for the subsumed and no-effect checks). Also the flags
// fix and gate add for them, and one run of every check over a program in memory.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/Session.h"
#include "kb/Scenario.h"
#include "passes/Knowledge.h"
#include "passes/SolverAnalysis.h"
#include "planner/Problem.h"

namespace humanav::cli {

// --kb, --horizon, --scenario, --traffic (fix and gate). `kb_default` is shown in --help.
void addKbFlags(ArgParser& args, const std::string& kb_default);

// The horizon: `given` when > 0, else the largest junction number in a KB step argument of the
// program (`cross_left(3)` names junction 3), at least `at_least` (the length of --expect, 0 when
// none); a program that names no junction gets `at_least`, or plan's default of 3.
int horizonOf(int given, const ir::Program& program, int at_least = 0);
// --horizon as a number: 0 when not given, nullopt when malformed.
std::optional<int> kbHorizonFlag(const ArgParser& args);

// The KB file of --kb: "" for the built-in handbook ("builtin" or not given).
std::string kbFileOf(const std::string& kb);

struct KbRequest {
  std::string kb;  // "builtin" or a file
  int horizon = 1;
  planner::Traffic traffic = planner::Traffic::Right;
  std::vector<std::pair<std::string, std::vector<planner::SensorFact>>> scenarios;  // name, facts
};

// The facts of a loaded scenario, for a KbRequest.
std::vector<planner::SensorFact> sensorFacts(const kb::Scenario& scenario);

struct KbSetup {
  std::deque<planner::Problem> problems;  // stable addresses for the context
  std::vector<std::string> scenario_names;
  std::vector<bool> longer_route;  // the problem is the same scenario on the horizon + 2
  int horizon = 1;
  // The context of the solver-backed checks over these problems (built on first use, after the
  // setup has reached its final place).
  passes::SolverContext& solverContext();

 private:
  std::optional<passes::SolverContext> context_;
};

// Builds the problems; errors go to the session; nullopt when the KB or a problem does not load.
std::optional<KbSetup> loadKbSetup(Session& session, const ir::Program& program, const KbRequest& request);

// Reads --scenario files for a request; nullopt (and [io-error] or scenario diagnostics) on failure.
std::optional<KbRequest> kbRequestFromFlags(const ArgParser& args, Session& session, int horizon);

// Runs every check on `program` (with the knowledge and the solver context when given, the target
// dialect when given); diagnostics go to the session. Returns the number of errors the checks added.
std::size_t runAllChecks(ir::Program& program, Session& session, const passes::Knowledge* knowledge,
                         passes::SolverContext* solver, std::optional<Dialect> target, int horizon);

}  // namespace humanav::cli
