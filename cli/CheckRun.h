// What `check`, `fix` and `gate` share: the check flags and one run of the checks over files.
//
//   addCheckFlags(args);                                 // --to --kb --horizon --scenario --passes ...
//   auto flags = readCheckFlags(args, context.err);      // nullopt: usage error written
//   Session session(context, *input);
//   CheckRun run = runChecks(session, *flags, args.positional());
//   session.finish();
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cli/Session.h"
#include "kb/Scenario.h"
#include "passes/Knowledge.h"
#include "passes/PassManager.h"

namespace humanav::cli {

struct CheckFlags {
  std::optional<Dialect> target;       // --to
  std::string kb;                      // --kb: "" (none), "builtin" or a file
  int horizon = 0;                     // --horizon (0: not given)
  std::vector<std::string> scenarios;  // --scenario FILE...
  passes::PassManagerOptions passes;   // --passes, --disable-pass, --time-passes
  bool list_passes = false;            // --list-passes
  // Seconds per solve of the solver-backed checks (0: none; not given: passes::SolverAnalysisOptions'
  // default). The language server's child gives 0: the server ends the whole run at its own limit,
  // and a solve without a limit runs in the calling thread (no hand-over to clingo's per model).
  std::optional<double> solver_time_limit;
};

// Declares --to, --kb, --horizon, --scenario, --passes, --disable-pass, --time-passes, --list-passes.
void addCheckFlags(ArgParser& args);
// Reads them back; writes a usage error to `err` (unknown dialect, bad horizon) and returns nullopt.
std::optional<CheckFlags> readCheckFlags(const ArgParser& args, std::ostream& err);
// `--list-passes`: one line per check, its ids and summary.
void listPasses(std::ostream& out);

struct CheckRun {
  bool usage_failed = false;  // unknown check names (reported on `err`): exit 2
  bool io_failed = false;     // an input or the KB could not be read: exit 2
  ir::Program program;        // the statements, when a check needed them or `keep_program`
  std::optional<passes::Knowledge> knowledge;
  std::vector<kb::Scenario> scenarios;
  std::vector<passes::PassTiming> timings;  // with --time-passes
};

// Reads and parses `paths`, runs the selected checks (statements stream through them unless a
// check needs the whole program or `keep_program` is set), and leaves the diagnostics in `session`.
CheckRun runChecks(Session& session, const CheckFlags& flags, const std::vector<std::string>& paths,
                   bool keep_program = false);
// The same over buffers already in the session's sources (the language server's open documents).
// Without `solver_checks` the checks that need the solver (a grounding of the KB with the program)
// are left out: the static checks alone, what an editor shows while the user types.
CheckRun runChecksOnBuffers(Session& session, const CheckFlags& flags, const std::vector<FileId>& files,
                            bool keep_program, bool solver_checks);
// The --time-passes table (like clang's -ftime-report), to standard error.
void printTimings(const std::vector<passes::PassTiming>& timings, std::ostream& err);

}  // namespace humanav::cli
