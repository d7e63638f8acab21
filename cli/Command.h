// The CLI's subcommands register themselves here; main() dispatches. Only the CLI prints.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace humanav::cli {

struct CommandContext {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
};

// Exit codes shared by all subcommands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitErrors = 1;  // diagnostics with severity error, or a failed verdict
inline constexpr int kExitUsage = 2;   // bad flags, unreadable files
// kExitInterrupted (3, SIGINT/SIGTERM) is in cli/Supervisor.h.

struct Command {
  std::string name;
  std::string summary;  // one line for `humanav --help`
  std::function<int(const std::vector<std::string>& args, CommandContext& context)> run;
  // Grounds or solves: runs in a child process under the supervisor's time and memory limits
  // (cli/Supervisor.h), which turns a hang, a blow-up or a crash inside libclingo into a diagnostic.
  // Such a command calls addLimitFlags/readLimitFlags and startSupervisedWork.
  bool supervised = false;
};

// Static registration: `static const bool registered = registerCommand({...});` in each cmd_*.cc.
bool registerCommand(Command command);
const std::vector<Command>& commands();             // sorted by name
const Command* findCommand(std::string_view name);  // nullptr when unknown

}  // namespace humanav::cli
