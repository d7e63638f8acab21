// Flags and input loading shared by `plan`, `verify` and `drive` (defined in cmd_plan.cc).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "cli/Session.h"
#include "ir/Ir.h"
#include "ir/Maneuver.h"
#include "planner/Problem.h"
#include "solver/Stats.h"

namespace humanav::cli {

// --constraints, --scenario, --horizon, --traffic, --kb, --format, --stats, the input flags and the
// limit flags (--time-limit, --memory-limit, --no-isolation: cli/Supervisor.h). `formats`: the
// values --format accepts (plan adds svg).
void addPlannerFlags(ArgParser& args, const std::string& default_horizon,
                     const std::vector<std::string>& formats = {"text", "json"},
                     const std::string& default_format = "text");
// Reads the limit flags and starts the supervised work (false: a usage error was written).
bool startPlannerWork(const ArgParser& args, const InputOptions& input, std::ostream& err);

// What plan and drive check alike before they load anything, in this order: --horizon (a number
// of junctions), -n (a number of models), the input flags, `check` (the command's own checks: an
// exit code when one fails, after writing why), the limit flags; then the supervised work starts.
// nullopt: `exit` holds the exit code (the usage error was written to `err`).
struct PlannerWork {
  InputOptions input;
  std::uint64_t models = 0;  // -n
};
std::optional<PlannerWork> startPlannerWork(const ArgParser& args, std::ostream& err, int& exit,
                                            const std::function<std::optional<int>()>& check = {});

// The session of a planner command, its --stats record and the loading of its problem.
struct PlannerRun {
  PlannerRun(const ArgParser& args, CommandContext& context, const InputOptions& input);
  Session session;
  solver::Stats stats;
  solver::Stats* timing = nullptr;  // &stats with --stats
  // loadPlannerProblem with this session and record; on failure the session is finished and
  // `status` holds the exit code.
  std::optional<planner::Problem> load(int& status, std::optional<int> horizon_override = std::nullopt,
                                       bool kb_ir = false, const ir::Program* extra = nullptr);

 private:
  const ArgParser& args_;
};
// --instruction TEXT of plan and drive: the instruction read by the built-in compiler and lowered
// to constraints (all of it, or nothing: a step the lowering cannot write refuses the instruction).
struct InstructionConstraints {
  ir::ManeuverSequence sequence;
  ir::Program program;
  std::optional<int> horizon;  // the junctions it needs, when --horizon is not given
};
// nullopt: the session is finished and `exit` holds the exit code (the reason was diagnosed, or
// written to `err` as "humanav COMMAND: ...").
std::optional<InstructionConstraints> instructionConstraints(const ArgParser& args, Session& session, std::ostream& err,
                                                             std::string_view command, int& exit);

// The --constraints files, comma-separated (for the supervisor's messages).
std::string constraintFiles(const ArgParser& args);

// Reads the constraints, scenario and KB into a Problem. `status` receives the exit code on failure
// (usage: bad flag values or unreadable files; errors: diagnostics). `stats` (with --stats) records
// every parse, emit, add, ground and solve. The built-in handbook is taken as compiled at build
// time unless `kb_ir` asks for its IR (explanations). `extra` (the constraints of --instruction) is
// added to the constraint files.
std::optional<planner::Problem> loadPlannerProblem(const ArgParser& args, Session& session, int& status,
                                                   std::optional<int> horizon_override = std::nullopt,
                                                   solver::Stats* stats = nullptr, bool kb_ir = false,
                                                   const ir::Program* extra = nullptr);

// --stats: one line per call ("parse  1.23 ms  ID1.dl") and the totals per phase, for standard error;
// or the same as JSON {"calls": [...], "total_ms": {...}}. `from`: the first call to include.
void printStats(const solver::Stats& stats, std::ostream& err, std::size_t from = 0);
nlohmann::ordered_json statsToJson(const solver::Stats& stats, std::size_t from = 0);

// The horizon flag as a number (nullopt when malformed).
std::optional<int> horizonFlag(const ArgParser& args);

}  // namespace humanav::cli
