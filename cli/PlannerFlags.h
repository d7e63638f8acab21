// Flags and input loading shared by `plan`, `verify` and `drive` (defined in cmd_plan.cc).
#pragma once

#include <optional>
#include <string>

#include "cli/Session.h"
#include "planner/Problem.h"

namespace humanav::cli {

// --constraints, --scenario, --horizon, --traffic, --kb, --format and the input flags.
void addPlannerFlags(ArgParser& args, const std::string& default_horizon);

// Reads the constraints, scenario and KB into a Problem. `status` receives the exit code on failure
// (usage: bad flag values or unreadable files; errors: diagnostics).
// `extra` (the constraints of --instruction) is added to the constraint files.
std::optional<planner::Problem> loadPlannerProblem(const ArgParser& args, Session& session, int& status,
                                                   std::optional<int> horizon_override = std::nullopt,
                                                   const ir::Program* extra = nullptr);

// The horizon flag as a number (nullopt when malformed).
std::optional<int> horizonFlag(const ArgParser& args);

}  // namespace humanav::cli
