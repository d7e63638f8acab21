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
#include "passes/KbSetup.h"
#include "passes/Knowledge.h"
#include "passes/SolverAnalysis.h"
#include "planner/Problem.h"

namespace humanav::cli {

// --kb, --horizon, --scenario, --traffic (fix and gate). `kb_default` is shown in --help.
void addKbFlags(ArgParser& args, const std::string& kb_default);

// The horizon, the KB file, the request and the problems live in the library (passes/KbSetup.h).
using passes::horizonOf;
using passes::kbFileOf;
using passes::KbRequest;
using passes::KbSetup;

// --horizon as a number: 0 when not given, nullopt when malformed.
std::optional<int> kbHorizonFlag(const ArgParser& args);

// The facts of a loaded scenario, for a KbRequest.
std::vector<planner::SensorFact> sensorFacts(const kb::Scenario& scenario);

// Builds the problems; errors go to the session; nullopt when the KB or a problem does not load.
std::optional<KbSetup> loadKbSetup(Session& session, const ir::Program& program, const KbRequest& request);

// Reads --scenario files for a request; nullopt (and [io-error] or scenario diagnostics) on failure.
std::optional<KbRequest> kbRequestFromFlags(const ArgParser& args, Session& session, int horizon);

// Runs every check on `program` (with the knowledge and the solver context when given, the target
// dialect when given); diagnostics go to the session. Returns the number of errors the checks added.
std::size_t runAllChecks(ir::Program& program, Session& session, const passes::Knowledge* knowledge,
                         passes::SolverContext* solver, std::optional<Dialect> target, int horizon);

}  // namespace humanav::cli
