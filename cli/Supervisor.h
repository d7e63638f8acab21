// Resource limits that hold during grounding, and no death by signal (issue 6).
//
// clingo 5.4.1 cannot interrupt its grounder, and a few inputs crash it (SIGFPE on INT_MIN / -1 in
// arithmetic on variables). So every command that grounds or solves runs in a child process that
// this supervisor watches:
//
//   parent (the user-facing process)             child (runs the command as usual)
//   ---------------------------------            -----------------------------------------------
//   fork() in runCommand() ──────────────────►   parses its flags, startSupervisedWork(limits):
//                                                setrlimit(RLIMIT_AS), sends the limits
//   waits on the progress pipe with a timer  ◄── phase / event / idle messages (one line each)
//   SIGINT/SIGTERM: forwards them            ──► solve: interrupts clingo, prints what it found
//                                                others: exits at once (never mid-output)
//   timer expired: SIGKILL, [solver-timeout]
//   child out of memory: [limit-exceeded]    ◄── "M" from the new-handler, then _exit
//   child died by a signal: [solver-crashed]
//
// The library stays pure: only cli/ forks, and only the parent decides the exit status. With
// HUMANAV_NO_ISOLATION=1 in the environment, or --no-isolation, the command runs in-process as
// before (for debuggers): the in-process search limit still applies, nothing else does.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/Args.h"
#include "cli/Command.h"

namespace humanav::cli {

inline constexpr double kDefaultTimeLimitSeconds = 60;
inline constexpr std::uint64_t kDefaultMemoryLimitMiB = 4096;
// Below this the process cannot even map its own libraries and threads (measured: about 110 MiB
// of address space before any input is read); smaller values are a usage error.
inline constexpr std::uint64_t kMinimumMemoryLimitMiB = 256;
// The status of a command stopped by SIGINT or SIGTERM (clingo's own "interrupted" bit is 1, which
// humanav uses for errors).
inline constexpr int kExitInterrupted = 3;

struct ResourceLimits {
  double time_seconds = kDefaultTimeLimitSeconds;     // 0 = none; per event for `drive`
  std::uint64_t memory_mib = kDefaultMemoryLimitMiB;  // 0 = none
};

// False in an AddressSanitizer build, where RLIMIT_AS cannot be applied (--memory-limit is then
// accepted and ignored; its --help says so).
bool memoryLimitAvailable();

// --time-limit SECONDS, --memory-limit MiB and --no-isolation, for every command that solves.
// `time_help` says what the time limit covers for the command.
void addLimitFlags(ArgParser& args, const std::string& time_help);
// Reads them back; a usage error (written to `err`) gives nullopt.
std::optional<ResourceLimits> readLimitFlags(const ArgParser& args, std::ostream& err);

// --- in the command (the child, or the only process without isolation) ---------------------------

// Starts the work under `limits`: sets the memory limit, tells the supervisor the time limit and the
// diagnostic format (`json`), starts the clock of the first unit of work. Call once, after the flags
// are parsed and before anything is read. Without isolation only the clock starts.
void startSupervisedWork(const ResourceLimits& limits, bool json_diagnostics);
// What the command is doing now, as a phrase for the supervisor's messages ("grounding and
// solving", "verifying the constraints"); `where` names the inputs ("ID1.dl").
void reportPhase(std::string_view phrase, std::string_view where = {});
// `drive`: a new event starts (the time limit starts again); `file`/`line`/`text` locate it.
void reportEvent(std::string_view file, std::uint32_t line, std::string_view text);
// `drive`: waiting for the next event on standard input (no time limit while idle). Also
// `translate --llm` while it waits for the model (the client has its own timeouts).
void reportIdle();
// A new unit of work starts (the time limit starts again), e.g. checking the reply of a round.
void restartTimeLimit(std::string_view phrase, std::string_view where = {});
// Seconds left of the time limit for the current unit of work (for the in-process search limit),
// never below a millisecond; 0 when there is no limit.
double remainingSeconds();

// A unit of work that ended without its result (runContained).
struct ContainedFailure {
  enum class Kind : std::uint8_t { Crashed, TimedOut, OutOfMemory, Failed };
  Kind kind = Kind::Failed;
  std::string message;  // "the solver stopped with SIGFPE (...) while checking ..."
};

// Runs `work` in a forked child of the command (the grandchild of the supervisor), under the time
// limit of the current unit of work (restartTimeLimit starts it) and the memory limit in force, and
// returns what it returned; or the failure, `during` naming what was done ("checking and verifying
// the reply of round 1"). The supervisor's own timer does not run meanwhile (the command survives a
// crash, a grounding without end, an allocation beyond --memory-limit). Without isolation `work`
// runs in this process. `work` must not print (its output would be lost).
struct ContainedResult {
  std::optional<std::string> value;
  ContainedFailure failure;
};
ContainedResult runContained(const std::function<std::string()>& work, std::string_view during);

// How SIGINT/SIGTERM end the command (the child's handler; see the header comment).
enum class InterruptMode : std::uint8_t {
  Exit,    // exit with kExitInterrupted at once, or at the end of the current OutputSection
  Search,  // interrupt the solver's search; the command prints what it found and checks interrupted()
};
void setInterruptMode(InterruptMode mode);
// The signal that interrupted the command (SIGINT, SIGTERM), or 0.
int interruptedBy();

// While one exists, an interrupt does not end the process: it ends when the outermost section
// closes (after flushing standard output), so output lines and files are never cut in half.
class OutputSection {
 public:
  OutputSection();
  ~OutputSection();
  OutputSection(const OutputSection&) = delete;
  OutputSection& operator=(const OutputSection&) = delete;
};

// --- in main ------------------------------------------------------------------------------------

// Runs the command: in a supervised child when `command.supervised` and isolation is on, else
// in-process. Returns the exit status.
int runCommand(const Command& command, const std::vector<std::string>& args, CommandContext& context);

// In a forked child that runs the solver (the supervised command, an `eval` worker): SIGFPE ends the
// process by that signal, so that the parent can name it. A sanitizer runtime would otherwise catch
// it, print its own report and exit 1, and the parent would see only "exited with status 1".
void letFatalSignalsKill();

// "SIGFPE (arithmetic exception)" and what most likely caused it (for the diagnostic and its tests).
std::string describeSignal(int signal);

}  // namespace humanav::cli
