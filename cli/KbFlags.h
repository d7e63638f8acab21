// The knowledge-base flags of `fix` and `gate` (--kb builtin|FILE, --horizon N, --scenario FILE...,
// --traffic) and the solver context of the solver-backed checks built from them: one planner
// problem per scenario (or one without), each holding the whole program.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "cli/Session.h"
#include "passes/SolverAnalysis.h"
#include "planner/Problem.h"

namespace humanav::cli {

// --kb, --horizon, --scenario, --traffic. `kb_default` is shown in --help ("" = no KB checks).
void addKbFlags(ArgParser& args, const std::string& kb_default);

// The horizon: --horizon when given, else the largest junction number in a KB step argument of the
// program (`cross_left(3)` names junction 3), at least `at_least` and at least 1.
std::optional<int> horizonOf(const ArgParser& args, const ir::Program& program, int at_least = 1);

// The KB file of --kb: "" for the built-in handbook ("builtin" or not given).
std::string kbFileOf(const ArgParser& args);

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

// Loads the KB and the scenarios and builds one Problem per scenario holding `program`, and one more
// per scenario on a route two junctions longer (for the subsumed and no-effect checks). Reports
// errors through the session; nullopt on failure with `status` set (usage: unreadable scenario file).
std::optional<KbSetup> loadKbSetup(const ArgParser& args, Session& session, const ir::Program& program, int horizon,
                                   int& status);

}  // namespace humanav::cli

namespace humanav::cli {

// Runs every registered check on `program` (the solver-backed ones only when `solver` is given);
// diagnostics go to the session. Returns the number of errors the checks added.
std::size_t runAllChecks(ir::Program& program, Session& session, passes::SolverContext* solver);

}  // namespace humanav::cli
