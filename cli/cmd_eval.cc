// `humanav eval SUITE --responses DIR | --llm URL --model NAME...`: the paper's experiment (its
// Tables II-IV) as a command. For each instruction of the suite and each model (a subdirectory of
// DIR holding one recorded reply per instruction id, or a model asked through the repair loop,
// llm/ModelReplies.h), llm::evaluate assesses the reply as written and after humanav's repairs; the
// table (markdown, CSV or JSON) and a summary per model follow.
//
// Every assessment runs in a worker process (fork, before anything in this process has touched the
// solver): libclingo 5.4.1 cannot interrupt its grounder and a few inputs crash it, so a worker that
// exceeds --time-limit on one reply is killed and that row says "timed-out", a worker that dies says
// "crashed", and the other rows go on. --jobs workers run at once. Workers receive a row index on a
// pipe and answer with one line of JSON: {"row": llm::evalRowToJson, "reply": the text assessed (a
// model's, for --save-responses), "transcript": the row's transcript lines}; a model's row also sends
// "!wait" before each request and "!work" after each reply, and the parent does not run the row's
// --time-limit in between (the client's own timeouts bound the waiting, as in translate --llm).
//
// With --llm, each worker asks the model itself: a row is a conversation of up to --rounds requests,
// each needing the solver's assessment of the previous reply, and the solver stays out of the parent
// (a crash or a grounding that does not end takes only one worker down). So --jobs rows' requests
// run at once, each worker with its own client, which honours 429's Retry-After and backs off on its
// own. libcurl and fork: the parent initialises libcurl (curl_global_init, not thread-safe) while it
// has one thread, before the first fork, and never performs a transfer itself; every request in a
// worker creates and cleans up its own easy handle, so no handle, connection or resolver thread is
// ever shared across a fork. The parent writes the transcript and the saved replies from the rows'
// lines, so that workers never write the same file.
//
// Why one file of about 900 lines: the pool, the row protocol and the tables changed together with
// --llm; a split into EvalPool/EvalReport was made on the file before --llm and has to be redone on
// this one (issue 8).
#ifdef HUMANAV_HAVE_PLANNER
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
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "cli/Args.h"
#include "cli/Command.h"
#include "cli/OutputFile.h"
#include "cli/Supervisor.h"
#include "cli/TranslateLlm.h"
#include "ir/InputFile.h"
#include "llm/Eval.h"
#include "llm/Http.h"
#include "llm/ModelReplies.h"

namespace humanav::cli {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

struct Task {
  const llm::SuiteEntry* entry;
  std::string model;
};

// ---------------------------------------------------------------- workers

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

std::string evaluateToLine(const Task& task, const llm::ReplySource& source, const llm::AssessOptions& options) {
  Json line;
  try {
    llm::EvalRow row = llm::evaluate(*task.entry, task.model, source, options);
    line["row"] = llm::evalRowToJson(row);
    if (!row.reply.empty()) line["reply"] = row.reply;
    if (!row.transcript.empty()) line["transcript"] = row.transcript;
  } catch (const std::bad_alloc&) {
    llm::EvalRow failed;
    failed.id = task.entry->id;
    failed.model = task.model;
    failed.instruction = task.entry->instruction;
    failed.expected = task.entry->expected;
    failed.file = source.locate(task.model, *task.entry);
    failed.status = "crashed";
    failed.message = "out of memory (--memory-limit)";
    line = Json::object();
    line["row"] = llm::evalRowToJson(failed);
  }
  return line.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

// What the parent does with each row's line as it arrives (in the order rows finish).
using RowSink = std::function<void(std::size_t index, const Json& line)>;

// The worker's life: read an index, write its row, until the task pipe closes.
[[noreturn]] void workerMain(int tasks, int results, const std::vector<Task>& all, const llm::ReplySource& source,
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

std::optional<Worker> startWorker(const std::vector<Task>& all, const llm::ReplySource& source,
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

// A row that no worker could deliver.
Json failedRow(const Task& task, const llm::ReplySource& source, std::string status, std::string message) {
  llm::EvalRow row = llm::rowHeader(*task.entry, task.model, source.locate(task.model, *task.entry));
  row.status = std::move(status);
  row.message = std::move(message);
  return llm::evalRowToJson(row);
}

// ---------------------------------------------------------------- progress

class Progress {
 public:
  Progress(std::ostream& err, bool enabled, std::size_t total) : err_(err), enabled_(enabled), total_(total) {}
  void update(std::size_t done, std::string_view last) {
    if (!enabled_) return;
    constexpr int kWidth = 30;
    int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string shown(last.substr(0, 40));
    err_ << "\r\033[K[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << done << "/" << total_ << " replies"
         << (shown.empty() ? "" : "  " + shown) << std::flush;
  }
  void done() {
    if (enabled_) err_ << "\r\033[K" << std::flush;
  }

 private:
  std::ostream& err_;
  bool enabled_;
  std::size_t total_;
};

// Runs every task in up to `jobs` workers; rows in task order.
std::optional<std::vector<Json>> runPool(const std::vector<Task>& tasks, const llm::ReplySource& source,
                                         const llm::AssessOptions& options, const ResourceLimits& limits,
                                         std::size_t jobs, Progress& progress, const RowSink& sink,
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
std::vector<Json> runInProcess(const std::vector<Task>& tasks, const llm::ReplySource& source,
                               const llm::AssessOptions& options, Progress& progress, const RowSink& sink) {
  std::vector<Json> rows;
  for (const Task& task : tasks) {
    Json line = Json::parse(evaluateToLine(task, source, options));
    sink(rows.size(), line);
    rows.push_back(std::move(line["row"]));
    progress.update(rows.size(), task.model + "/" + task.entry->id);
  }
  progress.done();
  return rows;
}

// ---------------------------------------------------------------- reports

struct ModelSummary {
  std::size_t replies = 0, assessed = 0, unavailable = 0;
  std::size_t syntax = 0, semantic = 0, syntax_repaired = 0, semantic_repaired = 0;
  std::size_t lines_correct = 0, correct_for_lines = 0;
};

std::map<std::string, ModelSummary> summarise(const std::vector<Json>& rows) {
  std::map<std::string, ModelSummary> by_model;
  for (const Json& row : rows) {
    ModelSummary& s = by_model[row["model"].get<std::string>()];
    ++s.replies;
    if (row["status"] != "assessed") {
      ++s.unavailable;
      continue;
    }
    ++s.assessed;
    const Json& before = row["before"];
    const Json& after = row["after"];
    s.syntax += before["syntax_valid"].get<bool>();
    s.semantic += before["semantic_correct"].get<bool>();
    s.syntax_repaired += after["syntax_valid"].get<bool>();
    s.semantic_repaired += after["semantic_correct"].get<bool>();
    if (before["semantic_correct"].get<bool>()) {
      ++s.correct_for_lines;
      s.lines_correct += before["lines"].get<std::size_t>();
    }
  }
  return by_model;
}

Json summaryJson(const std::map<std::string, ModelSummary>& by_model) {
  Json out = Json::array();
  for (const auto& [model, s] : by_model) {
    Json j;
    j["model"] = model;
    j["replies"] = s.replies;
    j["assessed"] = s.assessed;
    j["unavailable"] = s.unavailable;
    j["syntax_valid"] = s.syntax;
    j["semantic_correct"] = s.semantic;
    j["syntax_valid_repaired"] = s.syntax_repaired;
    j["semantic_correct_repaired"] = s.semantic_repaired;
    j["mean_lines_correct"] =
        s.correct_for_lines
            ? Json(std::round(10.0 * static_cast<double>(s.lines_correct) / static_cast<double>(s.correct_for_lines)) /
                   10.0)
            : Json(nullptr);
    out.push_back(j);
  }
  return out;
}

std::string mark(bool ok) { return ok ? "✓" : "✗"; }

// A markdown table cell: no line break, no unescaped bar.
std::string cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r' || c == '\t')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string diagnosticIds(const Json& stage) {
  std::string out;
  for (const auto& id : stage["diagnostics"]) out += (out.empty() ? "" : ", ") + id.get<std::string>();
  return out.empty() ? "—" : out;
}

// Like the paper: Lines only for a correct reply ("-" otherwise).
std::string linesCell(const Json& stage) {
  return stage["semantic_correct"].get<bool>() ? std::to_string(stage["lines"].get<std::size_t>()) : "-";
}

std::string verdictCell(const Json& stage) {
  bool ok = stage["semantic_correct"].get<bool>();
  if (ok) return mark(true);
  return stage["verdict"].is_null() ? mark(false) : mark(false) + " " + stage["verdict"].get<std::string>();
}

// Where the rows' replies came from, for the reports.
struct ReplyOrigin {
  std::string kind = "recorded";  // "recorded", "llm" or "replay"
  std::string where;              // DIR, the URL or the transcript
  int rounds = 0;                 // the repair loop's (llm, replay)
  std::string dialect;            // the dialect asked for (llm, replay)
  std::string transcript;         // --transcript FILE, or empty
};

std::string renderMarkdown(const llm::Suite& suite, const std::vector<Json>& rows, const std::string& suite_path,
                           const ReplyOrigin& origin) {
  std::ostringstream out;
  out << "# humanav eval: " << cell(suite_path);
  if (origin.kind == "recorded")
    out << ", replies from " << cell(origin.where) << "\n\n";
  else
    out << ", replies " << (origin.kind == "replay" ? "replayed from " : "of the models at ") << cell(origin.where)
        << " (prompt " << llm::kPromptVersion << ", " << origin.dialect << ", up to " << origin.rounds << " round"
        << (origin.rounds == 1 ? "" : "s") << ")\n\n";
  out << "Syntax: the reply's code parses without errors in the dialect it claims (--from, else its code "
         "fences). Semantic: `verify` (the solver) finds that the plans of the knowledge base, the scenario and "
         "the reply's constraints are exactly the realisations of the expected sequence. Lines: lines of ASP code "
         "of a correct reply, as the paper counts them. Repaired: the same after humanav's repairs (`fix --kb "
         "builtin`). "
      << (origin.kind == "recorded"
              ? "Rounds: 0 for recorded replies.\n"
              : "Rounds: the rounds of the repair loop the model's conversation took (1: its first reply was its "
                "last); the other columns are those of its last reply.\n");
  for (const auto& entry : suite.entries) {
    out << "\n## " << cell(entry.id) << ": " << cell(entry.instruction) << "\n\nexpected: `" << cell(entry.expected)
        << "`\n\n";
    out << "| Model | Syntax | Semantic | Lines | Syntax (repaired) | Semantic (repaired) | Lines (repaired) | Rounds "
           "| Diagnostics |\n";
    out << "|---|:-:|:-:|--:|:-:|:-:|--:|--:|---|\n";
    for (const Json& row : rows) {
      if (row["id"] != entry.id) continue;
      out << "| " << cell(row["model"].get<std::string>()) << " | ";
      if (row["status"] != "assessed") {
        out << "— | — | — | — | — | — | — | " << row["status"].get<std::string>() << ": "
            << cell(row["message"].is_string() ? row["message"].get<std::string>() : "") << " |\n";
        continue;
      }
      const Json& b = row["before"];
      const Json& a = row["after"];
      out << mark(b["syntax_valid"].get<bool>()) << " | " << verdictCell(b) << " | " << linesCell(b) << " | "
          << mark(a["syntax_valid"].get<bool>()) << " | " << verdictCell(a) << " | " << linesCell(a) << " | "
          << row["rounds"].get<int>() << " | " << cell(diagnosticIds(b)) << " |\n";
    }
  }
  out << "\n## Summary per model\n\n";
  out << "| Model | Replies | Unavailable | Syntax | Semantic | Syntax (repaired) | Semantic (repaired) | Mean lines "
         "(correct) |\n";
  out << "|---|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const Json& s : summaryJson(summarise(rows))) {
    auto frac = [&](const char* key) {
      return std::to_string(s[key].get<std::size_t>()) + "/" + std::to_string(s["replies"].get<std::size_t>());
    };
    out << "| " << cell(s["model"].get<std::string>()) << " | " << s["replies"].get<std::size_t>() << " | "
        << s["unavailable"].get<std::size_t>() << " | " << frac("syntax_valid") << " | " << frac("semantic_correct")
        << " | " << frac("syntax_valid_repaired") << " | " << frac("semantic_correct_repaired") << " | "
        << (s["mean_lines_correct"].is_null() ? std::string("-")
                                              : fmt::format("{:g}", s["mean_lines_correct"].get<double>()))
        << " |\n";
  }
  return out.str();
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string renderCsv(const std::vector<Json>& rows) {
  std::ostringstream out;
  out << "id,model,status,syntax,semantic,verdict,lines,syntax_repaired,semantic_repaired,verdict_repaired,"
         "lines_repaired,rounds,changes,diagnostics,diagnostics_repaired,file,message\r\n";
  auto flag = [](const Json& stage, const char* key) {
    return stage.is_null() ? std::string() : std::string(stage[key].get<bool>() ? "1" : "0");
  };
  auto text = [](const Json& stage, const char* key) {
    return stage.is_null() || stage[key].is_null() ? std::string()
           : stage[key].is_string()                ? stage[key].get<std::string>()
                                                   : stage[key].dump();
  };
  auto ids = [](const Json& stage) {
    std::string out;
    if (stage.is_null()) return out;
    for (const auto& id : stage["diagnostics"]) out += (out.empty() ? "" : " ") + id.get<std::string>();
    return out;
  };
  for (const Json& row : rows) {
    const Json& b = row["before"];
    const Json& a = row["after"];
    std::vector<std::string> fields = {row["id"].get<std::string>(),
                                       row["model"].get<std::string>(),
                                       row["status"].get<std::string>(),
                                       flag(b, "syntax_valid"),
                                       flag(b, "semantic_correct"),
                                       text(b, "verdict"),
                                       text(b, "lines"),
                                       flag(a, "syntax_valid"),
                                       flag(a, "semantic_correct"),
                                       text(a, "verdict"),
                                       text(a, "lines"),
                                       std::to_string(row["rounds"].get<int>()),
                                       std::to_string(row["changes"].size()),
                                       ids(b),
                                       ids(a),
                                       row["file"].get<std::string>(),
                                       row["message"].is_string() ? row["message"].get<std::string>() : ""};
    for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << csvField(fields[i]);
    out << "\r\n";
  }
  return out.str();
}

std::string renderJson(const llm::Suite& suite, const std::vector<Json>& rows, const std::vector<std::string>& models,
                       const std::string& suite_path, const ReplyOrigin& origin) {
  Json doc;
  doc["suite"] = suite_path;
  doc["responses"] = origin.kind == "recorded" ? Json(origin.where) : Json(nullptr);
  doc["source"] = origin.kind;
  if (origin.kind != "recorded")
    doc["llm"] = {{"url", origin.kind == "llm" ? Json(origin.where) : Json(nullptr)},
                  {"replay", origin.kind == "replay" ? Json(origin.where) : Json(nullptr)},
                  {"prompt", std::string(llm::kPromptVersion)},
                  {"dialect", origin.dialect},
                  {"rounds", origin.rounds},
                  {"transcript", origin.transcript.empty() ? Json(nullptr) : Json(origin.transcript)}};
  doc["models"] = models;
  doc["instructions"] = Json::array();
  for (const auto& e : suite.entries) {
    Json j;
    j["id"] = e.id;
    j["line"] = e.line;
    j["instruction"] = e.instruction;
    j["expected"] = e.expected;
    j["scenario"] = e.scenario.empty() ? Json(nullptr) : Json(e.scenario);
    doc["instructions"].push_back(j);
  }
  doc["rows"] = rows;
  doc["summary"] = summaryJson(summarise(rows));
  return doc.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

// --model NAME: a name the table and the request carry, and (sanitised) a directory name.
std::string modelNameProblem(const std::string& model) {
  if (model.empty()) return "--model needs a name, got ''";
  if (model.size() > 200) return "--model: a name of at most 200 bytes, got " + std::to_string(model.size());
  for (unsigned char c : model)
    if (c < 0x20 || c == 0x7F) return "--model: the name holds a control character";
  return "";
}

int runEval(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("eval",
                 "humanav eval SUITE --responses DIR [--format md|csv|json] [-o OUT] [--jobs N]\n"
                 "       humanav eval SUITE --llm URL --model NAME [--model NAME...] [--rounds N] [--transcript FILE]\n"
                 "                    [--save-responses DIR] [--format md|csv|json] [-o OUT] [--jobs N]\n"
                 "       humanav eval SUITE --replay FILE [--model NAME...] [--rounds N] [--save-responses DIR]",
                 "The paper's experiment (its Tables II-IV): for each instruction of SUITE and each model, is the\n"
                 "reply syntactically valid, does it mean the expected maneuvers (verify: the solver compares the\n"
                 "plans of the knowledge base and the constraints with the expected sequence), how many lines of\n"
                 "code; before and after humanav's repairs (fix --kb builtin), with the diagnostics found. A\n"
                 "summary per model follows.\n"
                 "SUITE: one instruction a line, '[id<TAB>]instruction<TAB>expected[<TAB>scenario]' (the format of\n"
                 "tests/data/instructions.tsv; a row without an id gets L<line>). DIR: DIR/<model>/<id>.md (or\n"
                 ".txt, .lp, .dl), one recorded reply per model and instruction; a missing reply is a row that\n"
                 "says so. Rounds are 0 for recorded replies.\n"
                 "With --llm URL --model NAME (repeatable: one model per --model) each model is asked every\n"
                 "instruction as translate --llm asks it (the same prompt, HUMANAV_LLM_API_KEY, timeouts, retries\n"
                 "and repair loop); the row is its last reply, Rounds the rounds it took. A request that fails is\n"
                 "a row 'llm-error' with the reason, and the other rows go on. --transcript FILE records every\n"
                 "request and reply (never the key); --replay FILE runs from it with no network;\n"
                 "--save-responses DIR writes each last reply as DIR/<model>/<id>.md, for --responses DIR.\n"
                 "Each reply is assessed in a worker process (--jobs at once; with --llm the workers also ask the\n"
                 "model); one that exceeds --time-limit or crashes is a row that says so. A progress bar is drawn\n"
                 "on standard error when it is a terminal.\n"
                 "Exit status: 0 the table was written (rows that failed say so in it), 2 usage or I/O error (an\n"
                 "unreadable or broken suite or transcript, DIR not a directory, OUT not writable).");
  args.option("--responses", "DIR", "the recorded replies: DIR/<model>/<instruction id>.md");
  args.option("--llm", "URL", "ask the models at this OpenAI-compatible base URL (https://.../v1) instead");
  args.repeated("--model", "NAME", "a model to ask (with --llm or --replay; once per model)");
  addLlmClientFlags(args, "write every request and reply to FILE (JSON lines, one session per row; never the key)",
                    "answer the requests from an eval transcript instead of the network");
  args.option("--save-responses", "DIR", "write each model's last reply as DIR/<model>/<id>.md (with --llm)");
  args.option("--format", "FORMAT", "md (the paper's tables), csv (one row per reply) or json", "md")
      .choices({"md", "csv", "json"});
  args.option("-o", "OUT", "write the table to OUT (default: standard output)").alias("--output");
  args.option("--jobs", "N", "worker processes (default: the number of cores)").alias("-j");
  args.option("--from", "DIALECT", "the dialect the replies are read as (recorded replies)", "auto")
      .choices({"auto", "dlv", "dlv2", "clingo", "core2"});
  args.option("--to", "DIALECT",
              "the dialect the repairs write (default: the one each reply was read as; with --llm: the one asked "
              "for, dlv or clingo, default dlv)")
      .choices({"dlv", "dlv2", "clingo", "core2"});
  args.option("--max-reply-size", "BYTES", "a larger reply is a row 'too-large', not read (suffixes K, M, G)", "1M");
  addLimitFlags(args, "seconds per reply (not counting the wait for a model's reply)");
  args.positionals("SUITE", "the instructions and their expected sequences", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.positional().size() != 1) return args.usageError(context.err, "eval takes exactly one SUITE");
  const bool asks = args.has("--llm") || args.has("--replay");
  if (asks && args.has("--responses"))
    return args.usageError(context.err,
                           "--responses DIR and --llm URL (or --replay FILE) are two sources of replies; give one");
  if (!asks) {
    for (const char* flag :
         {"--model", "--rounds", "--transcript", "--save-responses", "--connect-timeout", "--request-timeout"})
      if (args.has(flag))
        return args.usageError(context.err, std::string(flag) + " needs --llm URL (or --replay FILE)");
    if (!args.has("--responses"))
      return args.usageError(context.err,
                             "give the replies: --responses DIR (recorded) or --llm URL --model NAME (asked)");
  }
  std::vector<std::string> model_flags = args.values("--model");
  if (args.has("--llm") && model_flags.empty())
    return args.usageError(context.err, "--llm needs --model NAME (the model to ask; once per model)");
  for (std::size_t i = 0; i < model_flags.size(); ++i) {
    if (std::string problem = modelNameProblem(model_flags[i]); !problem.empty())
      return args.usageError(context.err, problem);
    if (std::find(model_flags.begin(), model_flags.begin() + static_cast<long>(i), model_flags[i]) !=
        model_flags.begin() + static_cast<long>(i))
      return args.usageError(context.err, "--model '" + model_flags[i] + "' is given twice");
  }
  if (asks && args.has("--from"))
    return args.usageError(context.err,
                           "--from does not apply to --llm: the dialect of a reply is inferred, and --to says which "
                           "one is asked for");
  if (asks && args.has("--to") && args.value("--to") != "dlv" && args.value("--to") != "clingo")
    return args.usageError(context.err, "--to with --llm is dlv or clingo (the dialects the prompt asks for)");
  std::optional<LlmClientFlags> client_flags;
  if (asks) {
    client_flags = readLlmClientFlags(args, context.err);
    if (!client_flags) return kExitUsage;
  }
  auto limits = readLimitFlags(args, context.err);
  if (!limits) return kExitUsage;
  std::size_t jobs = std::max<long>(1, ::sysconf(_SC_NPROCESSORS_ONLN));
  if (args.has("--jobs")) {
    auto n = parseCount(args.value("--jobs"));
    if (!n || *n < 1 || *n > 256)
      return args.usageError(context.err,
                             "--jobs needs a number of processes from 1 to 256, got '" + args.value("--jobs") + "'");
    jobs = static_cast<std::size_t>(*n);
  }
  std::size_t max_reply = 0;
  if (!parseByteSize(args.value("--max-reply-size"), max_reply))
    return args.usageError(context.err,
                           "--max-reply-size needs a size such as 1M, got '" + args.value("--max-reply-size") + "'");
  llm::AssessOptions options;
  options.dialect = *parseDialect(args.value("--from"));
  if (args.has("--to")) options.target = parseDialect(args.value("--to"));
  options.max_reply_bytes = max_reply;

  const std::string suite_path = args.positional().front();
  auto fail = [&](const std::string& message, const char* id = "io-error") {
    context.err << "humanav eval: error: " << message << " [" << id << "]\n";
    return kExitUsage;
  };
  if (args.has("--llm"))
    if (std::string why = llm::checkBaseUrl(args.value("--llm")); !why.empty())
      return fail("--llm '" + llm::redactUrl(args.value("--llm")) + "' is not usable: " + why, "llm-bad-url");
  ReadResult read = suite_path == "-" ? readInputStream(context.in, "<stdin>") : readInputFile(suite_path, "the suite");
  if (!read.ok()) return fail(read.message);
  llm::Suite suite = llm::parseSuite(read.text);
  if (!suite.errors.empty()) {
    for (const auto& e : suite.errors)
      context.err << suite_path << (e.line ? ":" + std::to_string(e.line) : std::string()) << ": error: " << e.message
                  << "\n";
    context.err << "humanav eval: the suite has " << suite.errors.size() << " broken line"
                << (suite.errors.size() == 1 ? "" : "s") << "; nothing was evaluated\n";
    return kExitUsage;
  }
  std::string error;
  std::optional<llm::RecordedReplies> recorded;
  std::optional<llm::ModelReplies> asked;
  ReplyOrigin origin;
  if (!asks) {
    const std::string dir = args.value("--responses");
    recorded = llm::RecordedReplies::open(dir, max_reply, &error);
    if (!recorded) return fail("--responses: " + error);
    if (recorded->models().empty())
      return fail("--responses: '" + dir + "' holds no model directory (DIR/<model>/<id>.md)");
    origin.where = dir;
  } else {
    llm::ModelRepliesOptions ask;
    if (args.has("--llm")) ask.client.base_url = args.value("--llm");
    ask.client.connect_timeout_seconds = client_flags->connect_timeout_seconds;
    ask.client.request_timeout_seconds = client_flags->request_timeout_seconds;
    ask.rounds = client_flags->rounds;
    ask.target = args.value("--to") == "clingo" ? Dialect::Clingo : Dialect::Dlv;
    ask.keep_transcript = args.has("--transcript");
    ask.version = HUMANAV_VERSION;
    ask.on_network = [](bool waiting) {
      if (g_worker_results >= 0) (void)writeAll(g_worker_results, waiting ? "!wait\n" : "!work\n");
    };
    origin.rounds = ask.rounds;
    origin.dialect = llm::targetName(ask.target);
    origin.transcript = args.has("--transcript") ? args.value("--transcript") : "";
    if (args.has("--replay")) {
      const std::string path = args.value("--replay");
      ReadResult transcript = readInputFile(path, "the transcript");
      if (!transcript.ok()) return fail(transcript.message);
      asked = llm::ModelReplies::replay(path, std::move(transcript.text), model_flags, std::move(ask), &error);
      if (!asked) {
        context.err << error << "\nhumanav eval: the transcript '" << path << "' cannot be replayed\n";
        return kExitUsage;
      }
      if (asked->models().empty()) return fail("--replay: '" + path + "' records no row");
      for (const auto& model : asked->models())  // the transcript's names, when no --model chose them
        if (std::string problem = modelNameProblem(model); !problem.empty())
          return fail("--replay: '" + path + "' records a model that cannot be one: " + problem);
      origin.kind = "replay";
      origin.where = path;
    } else {
      auto key = llm::apiKeyFromEnvironment();
      if (!key) return args.usageError(context.err, apiKeyRefused());
      ask.api_key = std::move(*key);
      asked.emplace(model_flags, std::move(ask));
      origin.kind = "llm";
      origin.where = llm::redactUrl(args.value("--llm"));
    }
  }
  const llm::ReplySource& source = recorded ? static_cast<const llm::ReplySource&>(*recorded) : *asked;
  std::vector<std::string> models = source.models();
  if (args.has("-o") && args.value("-o") != "-")
    if (auto same = outputIsInput(args.value("-o"), {suite_path})) return fail(*same);

  // --save-responses DIR: one directory per model, named so that it never leaves DIR.
  namespace fs = std::filesystem;
  std::map<std::string, fs::path> save_dirs;
  if (args.has("--save-responses")) {
    const fs::path dir = args.value("--save-responses");
    std::map<std::string, std::string> taken;  // directory name -> model
    for (const auto& model : models) {
      std::string name = llm::modelDirectoryName(model);
      if (name.empty()) return fail("--save-responses: the model name '" + model + "' cannot name a directory");
      if (auto other = taken.find(name); other != taken.end())
        return fail("--save-responses: the models '" + other->second + "' and '" + model +
                    "' would share the directory '" + name + "'");
      taken[name] = model;
      save_dirs[model] = dir / name;
    }
    for (const auto& [model, path] : save_dirs) {  // only once every name is known to be usable
      std::error_code ec;
      fs::create_directories(path, ec);
      if (ec || !fs::is_directory(path))
        return fail("--save-responses: cannot create '" + path.string() + "'" +
                    (ec ? ": " + ec.message() : std::string()));
    }
  }
  std::ofstream transcript_file;
  if (args.has("--transcript")) {
    std::vector<std::string> inputs = {suite_path};
    if (args.has("--replay")) inputs.push_back(args.value("--replay"));
    if (auto same = outputIsInput(args.value("--transcript"), inputs)) return fail("--transcript: " + *same);
    std::error_code ec;
    if (args.has("-o") && args.value("-o") != "-" &&
        fs::weakly_canonical(args.value("-o"), ec) == fs::weakly_canonical(args.value("--transcript"), ec))
      return fail("-o and --transcript name the same file '" + args.value("-o") + "'");
    transcript_file.open(args.value("--transcript"), std::ios::binary | std::ios::trunc);
    if (!transcript_file) return fail("cannot write the transcript '" + args.value("--transcript") + "'");
  }

  std::vector<Task> tasks;
  for (const auto& entry : suite.entries)
    for (const auto& model : models) tasks.push_back({&entry, model});
  std::vector<std::string> save_errors;
  RowSink sink = [&](std::size_t index, const Json& line) {
    if (transcript_file.is_open() && line.contains("transcript") && line["transcript"].is_string()) {
      transcript_file << line["transcript"].get<std::string>();
      transcript_file.flush();
    }
    const Task& task = tasks[index];
    auto dir = save_dirs.find(task.model);
    if (dir != save_dirs.end() && line.contains("reply") && line["reply"].is_string() &&
        line["row"]["status"] == "assessed")
      if (auto failed =
              writeFileAtomically((dir->second / (task.entry->id + ".md")).string(), line["reply"].get<std::string>()))
        save_errors.push_back(*failed);
  };
  bool terminal = &context.err == &std::cerr && ::isatty(STDERR_FILENO);
  Progress progress(context.err, terminal, tasks.size());
  std::vector<Json> rows;
  if (origin.kind == "llm") llm::initNetwork();  // before any fork, while this process has one thread
  if (args.has("--no-isolation") || std::getenv("HUMANAV_NO_ISOLATION")) {
    rows = runInProcess(tasks, source, options, progress, sink);
  } else {
    auto pooled = runPool(tasks, source, options, *limits, jobs, progress, sink, &error);
    if (!pooled) return fail(error);
    rows = std::move(*pooled);
  }
  std::string format = args.value("--format");
  std::string text = format == "csv"    ? renderCsv(rows)
                     : format == "json" ? renderJson(suite, rows, models, suite_path, origin)
                                        : renderMarkdown(suite, rows, suite_path, origin);
  if (args.has("-o") && args.value("-o") != "-") {
    if (auto failed = writeFileAtomically(args.value("-o"), text)) return fail(*failed);
  } else {
    context.out << text;
  }
  std::size_t llm_errors = static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [](const Json& row) { return row["status"] == "llm-error"; }));
  if (llm_errors > 0)
    context.err << "humanav eval: " << llm_errors << " of " << rows.size() << " row" << (rows.size() == 1 ? "" : "s")
                << " got no reply from the model (status llm-error; the table says why)\n";
  if (transcript_file.is_open() && !transcript_file)
    return fail("the transcript '" + args.value("--transcript") + "' could not be written");
  if (!save_errors.empty()) return fail("--save-responses: " + save_errors.front());
  return kExitOk;
}

const bool registered = registerCommand(
    {"eval", "the paper's experiment: assess LLM replies (recorded or asked) against a suite", runEval});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
