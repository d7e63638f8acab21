// Flags and input loading shared by `plan`, `verify` and `drive` (defined in cmd_plan.cc).
#pragma once

#include <optional>
#include <string>

#include "cli/Session.h"
#include "planner/Problem.h"

namespace humanav::cli {

// --constraints, --scenario, --horizon, --traffic, --kb, --format, the input flags and the limit
// flags (--time-limit, --memory-limit, --no-isolation: cli/Supervisor.h).
void addPlannerFlags(ArgParser& args, const std::string& default_horizon);
// Reads the limit flags and starts the supervised work (false: a usage error was written).
bool startPlannerWork(const ArgParser& args, const InputOptions& input, std::ostream& err);
// The --constraints files, comma-separated (for the supervisor's messages).
std::string constraintFiles(const ArgParser& args);

// Reads the constraints, scenario and KB into a Problem. `status` receives the exit code on failure
// (usage: bad flag values or unreadable files; errors: diagnostics).
std::optional<planner::Problem> loadPlannerProblem(const ArgParser& args, Session& session, int& status,
                                                   std::optional<int> horizon_override = std::nullopt);

// The horizon flag as a number (nullopt when malformed).
std::optional<int> horizonFlag(const ArgParser& args);

}  // namespace humanav::cli
