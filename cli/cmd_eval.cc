// `humanav eval SUITE --responses DIR`: the paper's experiment (its Tables II-IV) as a command. For
// each instruction of the suite and each model (a subdirectory of DIR holding one recorded reply per
// instruction id), llm::evaluate assesses the reply as written and after humanav's repairs; the
// table (markdown, CSV or JSON) and a summary per model follow.
//
// Every assessment runs in a worker process (fork, before anything in this process has touched the
// solver): libclingo 5.4.1 cannot interrupt its grounder and a few inputs crash it, so a worker that
// exceeds --time-limit on one reply is killed and that row says "timed-out", a worker that dies says
// "crashed", and the other rows go on. --jobs workers run at once. Workers receive a row index on a
// pipe and answer with the row as one line of JSON (llm::evalRowToJson).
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
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "cli/Args.h"
#include "cli/Command.h"
#include "cli/OutputFile.h"
#include "cli/Supervisor.h"
#include "ir/InputFile.h"
#include "llm/Eval.h"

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
};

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
  Json row;
  try {
    row = llm::evalRowToJson(llm::evaluate(*task.entry, task.model, source, options));
  } catch (const std::bad_alloc&) {
    llm::EvalRow failed;
    failed.id = task.entry->id;
    failed.model = task.model;
    failed.instruction = task.entry->instruction;
    failed.expected = task.entry->expected;
    failed.file = source.locate(task.model, *task.entry);
    failed.status = "crashed";
    failed.message = "out of memory (--memory-limit)";
    row = llm::evalRowToJson(failed);
  }
  return row.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

// The worker's life: read an index, write its row, until the task pipe closes.
[[noreturn]] void workerMain(int tasks, int results, const std::vector<Task>& all, const llm::ReplySource& source,
                             const llm::AssessOptions& options, const ResourceLimits& limits) {
  ::signal(SIGPIPE, SIG_IGN);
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
  llm::EvalRow row;
  row.id = task.entry->id;
  row.model = task.model;
  row.instruction = task.entry->instruction;
  row.expected = task.entry->expected;
  row.file = source.locate(task.model, *task.entry);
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
                                         std::size_t jobs, Progress& progress, std::string* error) {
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
            Json row = Json::parse(w.buffer.substr(0, newline), nullptr, false);
            w.buffer.erase(0, newline + 1);
            if (w.busy) {
              std::size_t index = *w.busy;
              w.busy.reset();
              finishRow(index, row.is_discarded()
                                   ? failedRow(tasks[index], source, "crashed", "the worker sent a malformed row")
                                   : std::move(row));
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
      if (!restart && w.busy && limits.time_seconds > 0 &&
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
                               const llm::AssessOptions& options, Progress& progress) {
  std::vector<Json> rows;
  for (const Task& task : tasks) {
    rows.push_back(Json::parse(evaluateToLine(task, source, options)));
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
std::string cell(const std::string& text) {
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

std::string renderMarkdown(const llm::Suite& suite, const std::vector<Json>& rows, const std::string& suite_path,
                           const std::string& dir) {
  std::ostringstream out;
  out << "# humanav eval: " << cell(suite_path) << ", replies from " << cell(dir) << "\n\n";
  out << "Syntax: the reply's code parses without errors in the dialect it claims (--from, else its code "
         "fences). Semantic: `verify` (the solver) finds that the plans of the knowledge base, the scenario and "
         "the reply's constraints are exactly the realisations of the expected sequence. Lines: lines of ASP code "
         "of a correct reply, as the paper counts them. Repaired: the same after humanav's repairs (`fix --kb "
         "builtin`). Rounds: 0 for recorded replies.\n";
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
                       const std::string& suite_path, const std::string& dir) {
  Json doc;
  doc["suite"] = suite_path;
  doc["responses"] = dir;
  doc["source"] = "recorded";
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

int runEval(const std::vector<std::string>& argv, CommandContext& context) {
  ArgParser args("eval", "humanav eval SUITE --responses DIR [--format md|csv|json] [-o OUT] [--jobs N]",
                 "The paper's experiment (its Tables II-IV): for each instruction of SUITE and each model, is the\n"
                 "reply syntactically valid, does it mean the expected maneuvers (verify: the solver compares the\n"
                 "plans of the knowledge base and the constraints with the expected sequence), how many lines of\n"
                 "code; before and after humanav's repairs (fix --kb builtin), with the diagnostics found. A\n"
                 "summary per model follows.\n"
                 "SUITE: one instruction a line, '[id<TAB>]instruction<TAB>expected[<TAB>scenario]' (the format of\n"
                 "tests/data/instructions.tsv; a row without an id gets L<line>). DIR: DIR/<model>/<id>.md (or\n"
                 ".txt, .lp, .dl), one recorded reply per model and instruction; a missing reply is a row that\n"
                 "says so. Replies come only from --responses: asking a model (--llm URL --model NAME) is not\n"
                 "implemented for eval yet. Rounds are 0 for recorded replies.\n"
                 "Each reply is assessed in a worker process (--jobs at once); one that exceeds --time-limit or\n"
                 "crashes is a row that says so. A progress bar is drawn on standard error when it is a terminal.\n"
                 "Exit status: 0 the table was written, 2 usage or I/O error (an unreadable or broken suite, DIR not\n"
                 "a directory, OUT not writable).");
  args.option("--responses", "DIR", "the recorded replies: DIR/<model>/<instruction id>.md");
  args.option("--format", "FORMAT", "md (the paper's tables), csv (one row per reply) or json", "md")
      .choices({"md", "csv", "json"});
  args.option("-o", "OUT", "write the table to OUT (default: standard output)").alias("--output");
  args.option("--jobs", "N", "worker processes (default: the number of cores)").alias("-j");
  args.option("--from", "DIALECT", "the dialect the replies are read as", "auto")
      .choices({"auto", "dlv", "dlv2", "clingo", "core2"});
  args.option("--to", "DIALECT", "the dialect the repairs write (default: the one each reply was read as)")
      .choices({"dlv", "dlv2", "clingo", "core2"});
  args.option("--max-reply-size", "BYTES", "a larger reply is a row 'too-large', not read (suffixes K, M, G)", "1M");
  addLimitFlags(args, "seconds per reply");
  args.positionals("SUITE", "the instructions and their expected sequences", 1);
  if (ArgStatus status = args.parse(argv, context.err); status != ArgStatus::Ok)
    return args.exitCode(status, context.out);
  if (args.positional().size() != 1) return args.usageError(context.err, "eval takes exactly one SUITE");
  if (!args.has("--responses"))
    return args.usageError(context.err,
                           "--responses DIR is required (recorded replies; asking a model is not implemented yet)");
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
  const std::string dir = args.value("--responses");
  auto fail = [&](const std::string& message) {
    context.err << "humanav eval: error: " << message << " [io-error]\n";
    return kExitUsage;
  };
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
  auto replies = llm::RecordedReplies::open(dir, max_reply, &error);
  if (!replies) return fail("--responses: " + error);
  std::vector<std::string> models = replies->models();
  if (models.empty()) return fail("--responses: '" + dir + "' holds no model directory (DIR/<model>/<id>.md)");
  if (args.has("-o") && args.value("-o") != "-")
    if (auto same = outputIsInput(args.value("-o"), {suite_path})) return fail(*same);

  std::vector<Task> tasks;
  for (const auto& entry : suite.entries)
    for (const auto& model : models) tasks.push_back({&entry, model});
  bool terminal = &context.err == &std::cerr && ::isatty(STDERR_FILENO);
  Progress progress(context.err, terminal, tasks.size());
  std::vector<Json> rows;
  if (args.has("--no-isolation") || std::getenv("HUMANAV_NO_ISOLATION")) {
    rows = runInProcess(tasks, *replies, options, progress);
  } else {
    auto pooled = runPool(tasks, *replies, options, *limits, jobs, progress, &error);
    if (!pooled) return fail(error);
    rows = std::move(*pooled);
  }
  std::string format = args.value("--format");
  std::string text = format == "csv"    ? renderCsv(rows)
                     : format == "json" ? renderJson(suite, rows, models, suite_path, dir)
                                        : renderMarkdown(suite, rows, suite_path, dir);
  if (args.has("-o") && args.value("-o") != "-") {
    if (auto failed = writeFileAtomically(args.value("-o"), text)) return fail(*failed);
  } else {
    context.out << text;
  }
  return kExitOk;
}

const bool registered =
    registerCommand({"eval", "the paper's experiment: assess recorded LLM replies against a suite", runEval});

}  // namespace
}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
