// The worker pool of `humanav eval` (the protocol is described in EvalPool.h).
//
// libcurl and fork: the parent initialises libcurl (curl_global_init, not thread-safe) while it has
// one thread, before the first fork, and never performs a transfer itself; every request in a
// worker creates and cleans up its own easy handle, so no handle, connection or resolver thread is
// ever shared across a fork. The parent writes the transcript and the saved replies from the rows'
// lines (the sink), so that workers never write the same file.
#ifdef HUMANAV_HAVE_PLANNER
#include "cli/EvalPool.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>

namespace humanav::cli {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

struct Worker {
  pid_t pid = -1;
  int tasks = -1;    // parent writes row indexes here
  int results = -1;  // and reads rows here
  std::string buffer;
  std::optional<std::size_t> busy;  // the row it works on
  Clock::time_point started;
  bool waiting = false;  // for the model's reply: --time-limit does not run
};

// In a worker: where its results go (for the "!wait" / "!work" lines); -1 in the parent.
int g_worker_results = -1;

bool writeAll(int fd, std::string_view text) {
  while (!text.empty()) {
    ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// A row that no assessment delivered (the worker died, timed out or ran out of memory).
Json failedRow(const EvalTask& task, const llm::ReplySource& source, std::string status, std::string message) {
  llm::EvalRow row = llm::rowHeader(*task.entry, task.model, source.locate(task.model, *task.entry));
  row.status = std::move(status);
  row.message = std::move(message);
  return llm::evalRowToJson(row);
}

std::string evaluateToLine(const EvalTask& task, const llm::ReplySource& source, const llm::AssessOptions& options) {
  Json line;
  try {
    llm::EvalRow row = llm::evaluate(*task.entry, task.model, source, options);
    line["row"] = llm::evalRowToJson(row);
    if (!row.reply.empty()) line["reply"] = row.reply;
    if (!row.transcript.empty()) line["transcript"] = row.transcript;
  } catch (const std::bad_alloc&) {
    line = Json::object();
    line["row"] = failedRow(task, source, "crashed", "out of memory (--memory-limit)");
  }
  return line.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

// The worker's life: read an index, write its row, until the task pipe closes.
[[noreturn]] void workerMain(int tasks, int results, const std::vector<EvalTask>& all, const llm::ReplySource& source,
                             const llm::AssessOptions& options, const ResourceLimits& limits) {
  ::signal(SIGPIPE, SIG_IGN);
  g_worker_results = results;
  letFatalSignalsKill();  // a reply that crashes libclingo is reported as SIGFPE, sanitizers or not
  // A worker never outlives the parent (killed, or stopped by a signal the worker did not get): a
  // grounding that does not end would otherwise go on with nobody to kill it.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() == 1) ::_exit(0);
  if (limits.memory_mib > 0 && memoryLimitAvailable()) {
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(limits.memory_mib) << 20;
    ::setrlimit(RLIMIT_AS, &limit);
  }
  std::string pending;
  char chunk[256];
  while (true) {
    std::size_t newline = pending.find('\n');
    if (newline == std::string::npos) {
      ssize_t n = ::read(tasks, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ::_exit(0);
      pending.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    std::size_t index = std::strtoull(pending.substr(0, newline).c_str(), nullptr, 10);
    pending.erase(0, newline + 1);
    if (index >= all.size()) ::_exit(3);
    if (!writeAll(results, evaluateToLine(all[index], source, options))) ::_exit(4);
  }
}

std::optional<Worker> startWorker(const std::vector<EvalTask>& all, const llm::ReplySource& source,
                                  const llm::AssessOptions& options, const ResourceLimits& limits,
                                  const std::vector<Worker>& others, std::string* error) {
  int down[2], up[2];
  if (::pipe2(down, O_CLOEXEC) != 0) {
    *error = std::strerror(errno);
    return std::nullopt;
  }
  if (::pipe2(up, O_CLOEXEC) != 0) {
    *error = std::strerror(errno);
    ::close(down[0]);
    ::close(down[1]);
    return std::nullopt;
  }
  std::cout.flush();
  std::cerr.flush();
  pid_t pid = ::fork();
  if (pid < 0) {
    *error = std::strerror(errno);
    for (int fd : {down[0], down[1], up[0], up[1]}) ::close(fd);
    return std::nullopt;
  }
  if (pid == 0) {
    ::close(down[1]);
    ::close(up[0]);
    for (const Worker& w : others) {  // a worker holds only its own pipes
      if (w.tasks >= 0) ::close(w.tasks);
      if (w.results >= 0) ::close(w.results);
    }
    workerMain(down[0], up[1], all, source, options, limits);
  }
  ::close(down[0]);
  ::close(up[1]);
  Worker worker;
  worker.pid = pid;
  worker.tasks = down[1];
  worker.results = up[0];
  return worker;
}

void stopWorker(Worker& worker, bool kill) {
  if (worker.tasks >= 0) ::close(worker.tasks);
  if (kill && worker.pid > 0) ::kill(worker.pid, SIGKILL);
  if (worker.results >= 0) ::close(worker.results);
  if (worker.pid > 0) {
    int status = 0;
    while (::waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  worker = Worker{};
}

}  // namespace

void reportModelWait(bool waiting) {
  if (g_worker_results >= 0) (void)writeAll(g_worker_results, waiting ? "!wait\n" : "!work\n");
}

void EvalProgress::update(std::size_t done, std::string_view last) {
  if (!enabled_) return;
  constexpr int kWidth = 30;
  int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
  std::string shown(last.substr(0, 40));
  err_ << "\r\033[K[" << std::string(static_cast<std::size_t>(filled), '#')
       << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << done << "/" << total_ << " replies"
       << (shown.empty() ? "" : "  " + shown) << std::flush;
}

void EvalProgress::done() {
  if (enabled_) err_ << "\r\033[K" << std::flush;
}

// Runs every task in up to `jobs` workers; rows in task order.
std::optional<std::vector<Json>> runEvalPool(const std::vector<EvalTask>& tasks, const llm::ReplySource& source,
                                             const llm::AssessOptions& options, const ResourceLimits& limits,
                                             std::size_t jobs, EvalProgress& progress, const EvalRowSink& sink,
                                             std::string* error) {
  std::vector<Json> rows(tasks.size());
  std::vector<bool> have(tasks.size(), false);
  std::vector<Worker> workers;
  std::size_t next = 0, done = 0;
  auto dispatch = [&](Worker& w) {
    if (next >= tasks.size()) return;
    w.busy = next;
    w.started = Clock::now();
    // A worker that died cannot take it: its end of file then ends the row as "crashed".
    (void)writeAll(w.tasks, std::to_string(next) + "\n");
    ++next;
  };
  auto finishRow = [&](std::size_t index, Json row) {
    if (have[index]) return;
    have[index] = true;
    rows[index] = std::move(row);
    ++done;
    progress.update(done, tasks[index].model + "/" + tasks[index].entry->id);
  };
  for (std::size_t i = 0; i < std::min(jobs, tasks.size()); ++i) {
    auto w = startWorker(tasks, source, options, limits, workers, error);
    if (!w) break;
    workers.push_back(std::move(*w));
  }
  if (workers.empty() && !tasks.empty()) {
    *error = "cannot start a worker process: " + *error;
    return std::nullopt;
  }
  for (auto& w : workers) dispatch(w);
  while (done < tasks.size()) {
    std::vector<pollfd> fds;
    fds.reserve(workers.size());
    for (auto& w : workers) fds.push_back({w.results, POLLIN, 0});
    int ready = ::poll(fds.data(), fds.size(), 100);
    if (ready < 0 && errno != EINTR) {
      *error = std::string("poll: ") + std::strerror(errno);
      break;
    }
    for (std::size_t k = 0; k < workers.size(); ++k) {
      Worker& w = workers[k];
      bool restart = false;
      std::optional<std::size_t> lost;
      std::string failure_status, failure_message;
      if (ready > 0 && (fds[k].revents & (POLLIN | POLLHUP | POLLERR))) {
        char chunk[65536];
        ssize_t n = ::read(w.results, chunk, sizeof chunk);
        if (n > 0) {
          w.buffer.append(chunk, static_cast<std::size_t>(n));
          std::size_t newline;
          while ((newline = w.buffer.find('\n')) != std::string::npos) {
            std::string text = w.buffer.substr(0, newline);
            w.buffer.erase(0, newline + 1);
            if (text == "!wait" || text == "!work") {  // the model is waited for, or its reply is checked
              w.waiting = text == "!wait";
              w.started = Clock::now();
              continue;
            }
            Json line = Json::parse(text, nullptr, false);
            if (w.busy) {
              std::size_t index = *w.busy;
              w.busy.reset();
              w.waiting = false;
              if (line.is_discarded() || !line.is_object() || !line.contains("row")) {
                finishRow(index, failedRow(tasks[index], source, "crashed", "the worker sent a malformed row"));
              } else {
                sink(index, line);
                finishRow(index, std::move(line["row"]));
              }
              dispatch(w);
            }
          }
        } else if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) {
          // The worker is gone: what ended it becomes the row's message.
          int status = 0;
          pid_t pid = w.pid;
          ::close(w.tasks);
          ::close(w.results);
          while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
          }
          lost = w.busy;
          w.pid = -1;
          w.tasks = w.results = -1;
          failure_status = "crashed";
          failure_message = WIFSIGNALED(status) ? "the worker died of " + describeSignal(WTERMSIG(status))
                            : WIFEXITED(status) ? "the worker exited with status " + std::to_string(WEXITSTATUS(status))
                                                : "the worker ended";
          restart = true;
        }
      }
      if (!restart && w.busy && !w.waiting && limits.time_seconds > 0 &&
          std::chrono::duration<double>(Clock::now() - w.started).count() > limits.time_seconds) {
        lost = w.busy;
        stopWorker(w, /*kill=*/true);
        failure_status = "timed-out";
        failure_message =
            fmt::format("no verdict within --time-limit {:g} s; the worker was stopped", limits.time_seconds);
        restart = true;
      }
      if (restart) {
        w = Worker{};
        if (lost) finishRow(*lost, failedRow(tasks[*lost], source, failure_status, failure_message));
        if (next < tasks.size()) {
          auto fresh = startWorker(tasks, source, options, limits, workers, error);
          if (!fresh) {
            *error = "cannot restart a worker process: " + *error;
            for (auto& other : workers) stopWorker(other, true);
            return std::nullopt;
          }
          w = std::move(*fresh);
          dispatch(w);
        }
      }
    }
    // Workers that have nothing left to do and are not needed.
    workers.erase(std::remove_if(workers.begin(), workers.end(), [](const Worker& w) { return w.pid < 0; }),
                  workers.end());
    if (workers.empty() && done < tasks.size()) {
      *error = "every worker process ended before the last row";
      return std::nullopt;
    }
  }
  for (auto& w : workers) stopWorker(w, false);
  progress.done();
  return rows;
}

// In this process, one row after another (--no-isolation: for debuggers).
std::vector<Json> runEvalInProcess(const std::vector<EvalTask>& tasks, const llm::ReplySource& source,
                                   const llm::AssessOptions& options, EvalProgress& progress, const EvalRowSink& sink) {
  std::vector<Json> rows;
  for (const EvalTask& task : tasks) {
    Json line = Json::parse(evaluateToLine(task, source, options));
    sink(rows.size(), line);
    rows.push_back(std::move(line["row"]));
    progress.update(rows.size(), task.model + "/" + task.entry->id);
  }
  progress.done();
  return rows;
}

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
