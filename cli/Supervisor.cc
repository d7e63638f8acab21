#include "cli/Supervisor.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>

#include "ir/Diagnostic.h"
#include "solver/Solver.h"

// AddressSanitizer reserves terabytes of address space at start-up: RLIMIT_AS cannot be applied.
#if defined(__SANITIZE_ADDRESS__)
#define HUMANAV_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HUMANAV_ASAN 1
#endif
#endif
#ifndef HUMANAV_ASAN
#define HUMANAV_ASAN 0
#endif

namespace humanav::cli {

bool memoryLimitAvailable() { return !HUMANAV_ASAN; }

namespace {

using Clock = std::chrono::steady_clock;

// The supervisor waits this much past the time limit before it kills: the in-process search limit
// (the same budget) ends a long search first, so that its models are printed.
constexpr double kGraceSeconds = 0.5;
// After forwarding SIGINT/SIGTERM: how long the child may take to stop its work and start printing
// what it has (the printing itself, in an OutputSection, is never cut; a second signal ends it).
constexpr double kInterruptGraceSeconds = 2;

// --- the child's side (also the in-process state without isolation) ----------------------------

struct WorkState {
  int progress_fd = -1;  // the child's end of the progress socket; -1 without isolation
  double time_limit = 0;
  std::uint64_t memory_mib = 0;
  Clock::time_point unit_start = Clock::now();
};
WorkState g_work;

volatile sig_atomic_t g_interrupt_signal = 0;
volatile sig_atomic_t g_interrupt_mode = static_cast<sig_atomic_t>(InterruptMode::Exit);
std::atomic<int> g_output_depth{0};

// One message to the supervisor. MSG_NOSIGNAL: a vanished parent is no reason to die of SIGPIPE
// (PR_SET_PDEATHSIG ends the child then anyway). Async-signal-safe.
void sendRaw(const char* data, std::size_t size) {
  if (g_work.progress_fd < 0) return;
  while (size > 0) {
    ssize_t sent = ::send(g_work.progress_fd, data, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return;
    data += sent;
    size -= static_cast<std::size_t>(sent);
  }
}

// Message fields are single-line and short: tabs, newlines and control bytes become spaces.
std::string field(std::string_view text, std::size_t limit = 240) {
  std::string out;
  for (char c : text.substr(0, limit)) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
  if (text.size() > limit) out += "...";
  return out;
}

void send(const std::string& line) { sendRaw(line.data(), line.size()); }

void childInterruptHandler(int signal) {
  if (g_interrupt_signal != 0) return;  // the terminal's Ctrl-C and the parent's forward are one request
  g_interrupt_signal = signal;
  if (g_interrupt_mode == static_cast<sig_atomic_t>(InterruptMode::Search)) {
    solver::interruptSearch();
    return;
  }
  if (g_output_depth.load() > 0) return;  // the OutputSection exits when it closes
  ::_exit(kExitInterrupted);
}

// SIGFPE in libclingo must end the child by that signal, so that the parent names it; a sanitizer
// runtime would otherwise catch it, print its own report and exit 1. Returning re-executes the
// faulting instruction with the default action.
void childFatalSignal(int signal) { ::signal(signal, SIG_DFL); }

void childOutOfMemory() {
  sendRaw("M\n", 2);
  ::_exit(kExitErrors);
}

// --- the parent's side ---------------------------------------------------------------------------

int g_signal_pipe[2] = {-1, -1};

void parentSignalHandler(int signal) {
  const int saved = errno;
  const char byte = static_cast<char>(signal);
  [[maybe_unused]] ssize_t written = ::write(g_signal_pipe[1], &byte, 1);
  errno = saved;
}

// A signal that the shell had us ignore (SIGINT of a background job, nohup) stays ignored.
void installHandler(int signal, void (*handler)(int)) {
  struct sigaction old {};
  if (::sigaction(signal, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: the parent's poll/wait4 return EINTR and look at the pipe
  ::sigaction(signal, &action, nullptr);
}

struct Event {
  std::string file;
  std::uint32_t line = 0;
  std::string text;
};

struct Watch {
  bool limits_known = false;
  double time_limit = 0;
  std::uint64_t memory_mib = 0;
  bool json = false;
  bool idle = false;
  bool printing = false;  // inside an OutputSection: never killed, so that no document is cut
  Clock::time_point unit_start = Clock::now();
  std::string phrase = "reading and checking the input";
  std::string where;
  std::optional<Event> event;
  bool out_of_memory = false;
  int interrupt_signal = 0;
  Clock::time_point interrupt_deadline;
  enum class Kill : std::uint8_t { None, Timeout, Interrupt, SecondInterrupt } killed = Kill::None;
  std::string buffer;  // an incomplete message line
};

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    std::size_t tab = line.find('\t', begin);
    parts.push_back(line.substr(begin, tab == std::string::npos ? std::string::npos : tab - begin));
    if (tab == std::string::npos) return parts;
    begin = tab + 1;
  }
}

Clock::duration interruptGrace() {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kInterruptGraceSeconds));
}

void handleMessage(Watch& watch, const std::string& line) {
  std::vector<std::string> parts = splitTabs(line);
  const std::string& tag = parts[0];
  if (tag == "L" && parts.size() == 4) {
    watch.limits_known = true;
    watch.time_limit = std::strtod(parts[1].c_str(), nullptr);
    watch.memory_mib = std::strtoull(parts[2].c_str(), nullptr, 10);
    watch.json = parts[3] == "1";
    watch.unit_start = Clock::now();
  } else if (tag == "P" && parts.size() == 3) {
    watch.phrase = parts[1];
    watch.where = parts[2];
  } else if (tag == "E" && parts.size() == 4) {
    watch.event = Event{parts[1], static_cast<std::uint32_t>(std::strtoul(parts[2].c_str(), nullptr, 10)), parts[3]};
    watch.phrase = "replanning after this event";
    watch.where.clear();
    watch.idle = false;
    watch.unit_start = Clock::now();
  } else if (tag == "U" && parts.size() == 3) {
    watch.phrase = parts[1];
    watch.where = parts[2];
    watch.idle = false;
    watch.unit_start = Clock::now();
  } else if (tag == "I") {
    watch.idle = true;
  } else if (tag == "M") {
    watch.out_of_memory = true;
  } else if (tag == "O") {
    watch.printing = true;
  } else if (tag == "o") {
    watch.printing = false;
    // The output is complete and flushed; the child is only exiting now: a fresh grace for that.
    if (watch.interrupt_signal != 0) watch.interrupt_deadline = Clock::now() + interruptGrace();
  }
}

// Milliseconds until the next deadline, or -1 (none).
int pollTimeout(const Watch& watch) {
  if (watch.killed != Watch::Kill::None) return -1;  // only the child's exit is awaited
  if (watch.printing) return -1;                     // output in progress: complete or absent, never half
  std::optional<Clock::time_point> deadline;
  if (watch.limits_known && watch.time_limit > 0 && !watch.idle && watch.interrupt_signal == 0)
    deadline = watch.unit_start + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(watch.time_limit + kGraceSeconds));
  if (watch.interrupt_signal != 0) deadline = watch.interrupt_deadline;
  if (!deadline) return -1;
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 1 << 30));
}

std::string limitText(double seconds) { return fmt::format("{:g} s", seconds); }

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGFPE: return "SIGFPE";
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGABRT: return "SIGABRT";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    default: return fmt::format("signal {}", signal);
  }
}

// Prints one diagnostic of the supervisor in the command's diagnostic format. A drive event is
// placed at its own file and line (its text is the buffer's only non-empty line).
void reportDiagnostic(const Watch& watch, DiagId id, const std::string& message, const std::vector<std::string>& notes,
                      std::ostream& err) {
  SourceManager sources;
  DiagnosticEngine engine(sources);
  std::unique_ptr<DiagnosticConsumer> consumer;
  if (watch.json)
    consumer = std::make_unique<JsonDiagnosticConsumer>(err);
  else
    consumer = std::make_unique<TextDiagnosticConsumer>(err);
  engine.addConsumer(consumer.get());
  SourceRange range;
  std::vector<std::string> all_notes = notes;
  if (watch.event && watch.event->line >= 1 && watch.event->line <= 100000) {
    std::string text(watch.event->line - 1, '\n');
    const auto begin = static_cast<std::uint32_t>(text.size());
    text += watch.event->text;
    FileId file = sources.addBuffer(watch.event->file, text);
    range = SourceRange{file, begin, static_cast<std::uint32_t>(text.size())};
  } else if (watch.event) {
    all_notes.push_back(fmt::format("the event is line {} of {}", watch.event->line, watch.event->file));
  }
  Diagnostic& diagnostic = engine.report(id, range, message);
  diagnostic.severity = Severity::Error;
  for (const auto& note : all_notes) diagnostic.note(note);
  engine.finish();
}

std::string during(const Watch& watch) { return watch.where.empty() ? watch.phrase : watch.phrase + " " + watch.where; }

int reportOutcome(const Watch& watch, int status, CommandContext& context) {
  std::ostream& err = context.err;
  if (watch.interrupt_signal != 0) {
    if (watch.killed == Watch::Kill::SecondInterrupt)
      err << "humanav: interrupted twice; stopped while it printed its result, so the output is incomplete\n";
    else if (watch.killed == Watch::Kill::Interrupt)
      err << "humanav: interrupted by " << signalName(watch.interrupt_signal) << " while " << during(watch)
          << "; stopped without a result (clingo's grounder cannot be interrupted)\n";
    else if (WIFEXITED(status) && WEXITSTATUS(status) == kExitInterrupted)
      err << "humanav: interrupted by " << signalName(watch.interrupt_signal) << "\n";
    else if (WIFSIGNALED(status) && WTERMSIG(status) == watch.interrupt_signal)
      err << "humanav: interrupted by " << signalName(watch.interrupt_signal) << " before the command could answer\n";
    else if (WIFEXITED(status))
      return WEXITSTATUS(status);  // it had finished anyway
    return kExitInterrupted;
  }
  if (watch.killed == Watch::Kill::Timeout) {
    const bool drive_event = watch.event.has_value();
    reportDiagnostic(watch, DiagId::SolverTimeout,
                     fmt::format("{} took longer than --time-limit {}{}; stopped", during(watch),
                                 limitText(watch.time_limit), drive_event ? " (the limit of each event)" : ""),
                     {"raise it with --time-limit SECONDS, or 0 for none; clingo cannot interrupt its grounder, so "
                      "humanav stops the whole solver process at the limit"},
                     err);
    return kExitErrors;
  }
  if (watch.out_of_memory) {
    reportDiagnostic(
        watch, DiagId::LimitExceeded,
        fmt::format("{} needed more memory than --memory-limit {} MiB; stopped", during(watch), watch.memory_mib),
        {"raise it with --memory-limit MiB, or 0 for none; grounding grows this large on ranges like 1..N "
         "with a huge N and on rules that join big domains (q(X,Y) :- p(X), p(Y))"},
        err);
    return kExitErrors;
  }
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    std::vector<std::string> notes = {"no result: the command did not finish"};
    if (watch.memory_mib > 0 && (signal == SIGSEGV || signal == SIGABRT || signal == SIGBUS))
      notes.push_back(fmt::format("--memory-limit {} MiB was in force; running out of memory can also end this way",
                                  watch.memory_mib));
    reportDiagnostic(watch, DiagId::SolverCrashed,
                     fmt::format("the solver stopped with {} while {}; {}", describeSignal(signal), during(watch),
                                 "this is a bug in libclingo 5.4.1 that humanav contains"),
                     notes, err);
    return kExitErrors;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : kExitErrors;
}

int supervise(pid_t child, int progress_fd, CommandContext& context) {
  Watch watch;
  bool open = true;
  int status = 0;
  for (;;) {
    if (open) {
      pollfd fds[2] = {{progress_fd, POLLIN, 0}, {g_signal_pipe[0], POLLIN, 0}};
      int ready = ::poll(fds, 2, pollTimeout(watch));
      if (ready < 0 && errno != EINTR) break;
      if (ready > 0 && (fds[0].revents & (POLLIN | POLLHUP | POLLERR))) {
        char chunk[4096];
        ssize_t got = ::recv(progress_fd, chunk, sizeof chunk, 0);
        if (got <= 0 && !(got < 0 && errno == EINTR)) {
          open = false;  // the child is exiting
        } else if (got > 0) {
          watch.buffer.append(chunk, static_cast<std::size_t>(got));
          for (std::size_t newline; (newline = watch.buffer.find('\n')) != std::string::npos;) {
            handleMessage(watch, watch.buffer.substr(0, newline));
            watch.buffer.erase(0, newline + 1);
          }
        }
      }
      if (ready > 0 && (fds[1].revents & POLLIN)) {
        unsigned char signal = 0;  // a signal number, written as one byte by the handler
        while (::read(g_signal_pipe[0], &signal, 1) == 1) {
          if (watch.interrupt_signal != 0) {
            // A second request while the output is written (say, to a pipe nobody reads): at once.
            if (watch.printing && watch.killed == Watch::Kill::None) {
              watch.killed = Watch::Kill::SecondInterrupt;
              ::kill(child, SIGKILL);
            }
            continue;
          }
          watch.interrupt_signal = signal;
          watch.interrupt_deadline = Clock::now() + interruptGrace();
          ::kill(child, signal);
        }
      }
      if (ready == 0 && watch.killed == Watch::Kill::None) {
        watch.killed = watch.interrupt_signal != 0 ? Watch::Kill::Interrupt : Watch::Kill::Timeout;
        ::kill(child, SIGKILL);
      }
      if (open) continue;
    }
    pid_t done = ::waitpid(child, &status, 0);
    if (done == child) break;
    if (done < 0 && errno != EINTR) {
      status = kExitErrors << 8;
      break;
    }
  }
  ::close(progress_fd);
  return reportOutcome(watch, status, context);
}

bool isolationDisabled(const std::vector<std::string>& args) {
  const char* env = std::getenv("HUMANAV_NO_ISOLATION");
  if (env && *env && std::string_view(env) != "0") return true;
  for (const auto& arg : args) {
    if (arg == "--") break;
    if (arg == "--no-isolation") return true;
  }
  return false;
}

}  // namespace

std::string describeSignal(int signal) {
  switch (signal) {
    case SIGFPE:
      return "SIGFPE (arithmetic exception), most likely an integer overflow or INT_MIN / -1 (also \\) in "
             "arithmetic on variables";
    case SIGSEGV: return "SIGSEGV (invalid memory access), most likely a stack overflow on deeply nested input";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGABRT: return "SIGABRT (abort), an internal check failed or memory ran out where it could not be reported";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGKILL: return "SIGKILL (killed from outside, e.g. by the kernel's out-of-memory killer)";
    default: return signalName(signal) + " (" + ::strsignal(signal) + ")";
  }
}

void addLimitFlags(ArgParser& args, const std::string& time_help) {
  args.option("--time-limit", "SECONDS", time_help + "; 0 = none", fmt::format("{:g}", kDefaultTimeLimitSeconds));
  args.option("--memory-limit", "MiB",
              memoryLimitAvailable()
                  ? "stop when the solver needs more memory than MiB (address space); 0 = none"
                  : "not applied in this build (AddressSanitizer reserves the address space); accepted for scripts",
              std::to_string(kDefaultMemoryLimitMiB));
  args.flag("--no-isolation",
            "run in this process, without the supervising parent (for debuggers; no memory limit, and grounding is "
            "not covered by --time-limit)");
}

std::optional<ResourceLimits> readLimitFlags(const ArgParser& args, std::ostream& err) {
  ResourceLimits limits;
  std::optional<double> seconds = parseSeconds(args.value("--time-limit"));
  if (!seconds || !std::isfinite(*seconds) || *seconds > 1e7) {
    args.usageError(err,
                    "--time-limit needs seconds from 0 (none) to 10000000, got '" + args.value("--time-limit") + "'");
    return std::nullopt;
  }
  limits.time_seconds = *seconds;
  std::optional<std::uint64_t> mib = parseCount(args.value("--memory-limit"));
  if (!mib || (*mib != 0 && (*mib < kMinimumMemoryLimitMiB || *mib > (std::uint64_t{1} << 30)))) {
    args.usageError(err, fmt::format("--memory-limit needs MiB between {} and 2^30 (0 = none), got '{}'",
                                     kMinimumMemoryLimitMiB, args.value("--memory-limit")));
    return std::nullopt;
  }
  limits.memory_mib = *mib;
  return limits;
}

void startSupervisedWork(const ResourceLimits& limits, bool json_diagnostics) {
  g_work.time_limit = limits.time_seconds;
  g_work.memory_mib = limits.memory_mib;
  g_work.unit_start = Clock::now();
  if (g_work.progress_fd < 0) return;
  if (limits.memory_mib > 0 && memoryLimitAvailable()) {
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(limits.memory_mib) << 20;
    ::setrlimit(RLIMIT_AS, &limit);
    std::set_new_handler(childOutOfMemory);
  }
  send(fmt::format("L\t{:g}\t{}\t{}\n", limits.time_seconds, limits.memory_mib, json_diagnostics ? 1 : 0));
}

void reportPhase(std::string_view phrase, std::string_view where) {
  send("P\t" + field(phrase) + "\t" + field(where) + "\n");
}

void reportEvent(std::string_view file, std::uint32_t line, std::string_view text) {
  g_work.unit_start = Clock::now();
  send("E\t" + field(file) + "\t" + std::to_string(line) + "\t" + field(text, 1000) + "\n");
}

void reportIdle() { send("I\n"); }

void restartTimeLimit(std::string_view phrase, std::string_view where) {
  g_work.unit_start = Clock::now();
  send("U\t" + field(phrase) + "\t" + field(where) + "\n");
}

double remainingSeconds() {
  if (g_work.time_limit <= 0) return 0;
  double used = std::chrono::duration<double>(Clock::now() - g_work.unit_start).count();
  return std::max(g_work.time_limit - used, 0.001);
}

namespace {

// The exit status of a contained unit of work whose allocation failed (--memory-limit).
constexpr int kContainedOutOfMemory = 86;

[[noreturn]] void containedOutOfMemory() { ::_exit(kContainedOutOfMemory); }

}  // namespace

ContainedResult runContained(const std::function<std::string()>& work, std::string_view during) {
  ContainedResult result;
  if (g_work.progress_fd < 0) {  // no isolation: in this process, as before
    result.value = work();
    return result;
  }
  auto fail = [&](ContainedFailure::Kind kind, std::string message) {
    result.failure = {kind, std::move(message)};
    return result;
  };
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return fail(ContainedFailure::Kind::Failed,
                std::string("cannot start a process to check it: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return fail(ContainedFailure::Kind::Failed,
                std::string("cannot start a process to check it: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the command
    g_work.progress_fd = -1;             // the supervisor hears only the command, never this process
    std::set_new_handler(containedOutOfMemory);
    std::string text;
    try {
      text = work();
    } catch (const std::bad_alloc&) {
      ::_exit(kContainedOutOfMemory);
    } catch (...) {
      ::_exit(kExitErrors);
    }
    const char* data = text.data();
    std::size_t size = text.size();
    while (size > 0) {
      ssize_t n = ::write(fds[1], data, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ::_exit(kExitErrors);
      data += n;
      size -= static_cast<std::size_t>(n);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  reportIdle();  // this process watches the time limit now
  const double limit = g_work.time_limit;
  const auto deadline = g_work.unit_start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(limit + kGraceSeconds));
  std::string text;
  bool timed_out = false;
  for (;;) {
    int timeout = -1;
    if (limit > 0) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      timeout = static_cast<int>(std::clamp<long long>(left, 0, 1 << 30));
    }
    pollfd pfd{fds[0], POLLIN, 0};
    int ready = ::poll(&pfd, 1, timeout);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    char chunk[65536];
    ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string what(during);
  if (timed_out)
    return fail(ContainedFailure::Kind::TimedOut,
                fmt::format("{} took longer than --time-limit {}; stopped", what, limitText(limit)));
  if (WIFSIGNALED(status))
    return fail(ContainedFailure::Kind::Crashed,
                fmt::format("the solver stopped with {} while {}", describeSignal(WTERMSIG(status)), what));
  if (WIFEXITED(status) && WEXITSTATUS(status) == kContainedOutOfMemory)
    return fail(ContainedFailure::Kind::OutOfMemory,
                fmt::format("{} needed more memory than --memory-limit {} MiB; stopped", what, g_work.memory_mib));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return fail(ContainedFailure::Kind::Failed, fmt::format("{} ended with status {} and no result", what,
                                                            WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  result.value = std::move(text);
  return result;
}

void setInterruptMode(InterruptMode mode) { g_interrupt_mode = static_cast<sig_atomic_t>(mode); }

int interruptedBy() { return g_interrupt_signal; }

// The supervisor hears when the outermost section opens ("O") and closes ("o", after the flush): it
// kills neither for the time limit nor after an interrupt's grace while the output is written.
OutputSection::OutputSection() {
  if (g_output_depth.fetch_add(1) == 0) send("O\n");
}

OutputSection::~OutputSection() {
  if (g_output_depth.fetch_sub(1) != 1) return;
  std::cout.flush();
  std::cerr.flush();
  if (g_interrupt_signal != 0 && g_interrupt_mode == static_cast<sig_atomic_t>(InterruptMode::Exit))
    ::_exit(kExitInterrupted);
  send("o\n");
}

int runCommand(const Command& command, const std::vector<std::string>& args, CommandContext& context) {
  if (!command.supervised || isolationDisabled(args)) return command.run(args, context);

  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0 || ::pipe2(g_signal_pipe, O_CLOEXEC) != 0) {
    context.err << "humanav: cannot start the supervised solver process (" << std::strerror(errno)
                << "); run with --no-isolation to solve without limits on grounding\n";
    return kExitUsage;
  }
  // Signals wait until each side has its handlers.
  sigset_t interrupts, previous;
  sigemptyset(&interrupts);
  sigaddset(&interrupts, SIGINT);
  sigaddset(&interrupts, SIGTERM);
  ::sigprocmask(SIG_BLOCK, &interrupts, &previous);
  context.out.flush();
  context.err.flush();
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    context.err << "humanav: cannot start the supervised solver process (" << std::strerror(errno)
                << "); run with --no-isolation to solve without limits on grounding\n";
    return kExitUsage;
  }
  if (child == 0) {
    ::close(sockets[0]);
    ::close(g_signal_pipe[0]);
    ::close(g_signal_pipe[1]);
    g_work.progress_fd = sockets[1];
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the supervisor
    if (::getppid() != parent) ::_exit(kExitErrors);
    installHandler(SIGINT, childInterruptHandler);
    installHandler(SIGTERM, childInterruptHandler);
    letFatalSignalsKill();
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    return command.run(args, context);
  }
  ::close(sockets[1]);
  ::fcntl(g_signal_pipe[0], F_SETFL, O_NONBLOCK);
  ::fcntl(g_signal_pipe[1], F_SETFL, O_NONBLOCK);
  installHandler(SIGINT, parentSignalHandler);
  installHandler(SIGTERM, parentSignalHandler);
  ::signal(SIGPIPE, SIG_IGN);  // the parent only writes diagnostics; a closed stderr must not kill it
  ::sigprocmask(SIG_SETMASK, &previous, nullptr);
  return supervise(child, sockets[0], context);
}

void letFatalSignalsKill() { installHandler(SIGFPE, childFatalSignal); }

}  // namespace humanav::cli
