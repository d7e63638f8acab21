// The humanav executable: dispatches to the registered subcommands. The only place that exits.
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <streambuf>
#include <string>
#include <vector>

#include "cli/Command.h"
#include "cli/Supervisor.h"

namespace {

// Standard output that remembers why a write failed, so that a closed pipe (`| head -1`, EPIPE)
// ends quietly and a full disk is an error, instead of SIGPIPE killing the process (exit 141).
class StdoutBuffer : public std::streambuf {
 public:
  StdoutBuffer() { setp(buffer_, buffer_ + sizeof buffer_); }
  ~StdoutBuffer() override { drain(); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* at = pbase();
    while (at < pptr() && error_ == 0) {
      ssize_t wrote = ::write(STDOUT_FILENO, at, static_cast<std::size_t>(pptr() - at));
      if (wrote < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        break;
      }
      at += wrote;
    }
    setp(buffer_, buffer_ + sizeof buffer_);  // after an error the rest is dropped
    return error_ == 0;
  }
  char buffer_[1 << 16];
  int error_ = 0;
};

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
  // A reader that goes away (`humanav plan ... | head -1`) must not kill the process: writes then
  // fail with EPIPE, which ends the output quietly (docs/cli.md, "Exit status").
  std::signal(SIGPIPE, SIG_IGN);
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
  // Standard output goes through StdoutBuffer, also for code that writes to std::cout (the
  // supervisor flushes std::cout before it ends a child).
  StdoutBuffer stdout_buffer;
  std::streambuf* original_stdout = std::cout.rdbuf(&stdout_buffer);
  humanav::cli::CommandContext context{std::cin, std::cout, std::cerr};
  // Commands that ground or solve run in a supervised child process (cli/Supervisor.h).
  int code = humanav::cli::runCommand(*command, std::vector<std::string>(args.begin() + 1, args.end()), context);
  std::cout.flush();
  std::cout.rdbuf(original_stdout);
  if (int error = stdout_buffer.error(); error != 0 && error != EPIPE) {
    std::cerr << "humanav: cannot write standard output: " << std::strerror(error) << "\n";
    return humanav::cli::kExitUsage;
  }
  return code;
}
