// The humanav executable: dispatches to the registered subcommands. The only place that exits.
#include <iostream>
#include <string>
#include <vector>

#include "cli/Command.h"
#include "cli/Supervisor.h"

namespace {

void printTopLevelHelp(std::ostream& out) {
  out << "usage: humanav COMMAND [options] [FILE...]\n\n"
         "humanav compiles driving rules written in Answer Set Programming (DLV, DLV2/ASP-Core-2,\n"
         "clingo): it checks them, translates between dialects, solves them with the embedded clingo\n"
         "and plans maneuvers against the driving knowledge base. Files may be raw LLM replies.\n\n"
         "commands:\n";
  for (const auto& command : humanav::cli::commands()) {
    out << "  " << command.name;
    if (command.name.size() < 10) out << std::string(10 - command.name.size(), ' ');
    out << "  " << command.summary << "\n";
  }
  out << "\n  --help       show this help; 'humanav COMMAND --help' describes a command\n"
         "  --version    print the version\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printTopLevelHelp(std::cerr);
    return humanav::cli::kExitUsage;
  }
  const std::string& name = args.front();
  if (name == "--help" || name == "-h" || name == "help") {
    printTopLevelHelp(std::cout);
    return humanav::cli::kExitOk;
  }
  if (name == "--version") {
    std::cout << "humanav " << HUMANAV_VERSION << " (embedded clingo 5.4.1)\n";
    return humanav::cli::kExitOk;
  }
  const humanav::cli::Command* command = humanav::cli::findCommand(name);
  if (!command) {
    std::cerr << "humanav: unknown command '" << name << "'\n"
              << "Try 'humanav --help' for the list of commands.\n";
    return humanav::cli::kExitUsage;
  }
  humanav::cli::CommandContext context{std::cin, std::cout, std::cerr};
  // Commands that ground or solve run in a supervised child process (cli/Supervisor.h).
  int code = humanav::cli::runCommand(*command, std::vector<std::string>(args.begin() + 1, args.end()), context);
  std::cout.flush();
  return code;
}
