// The worker pool of `humanav eval`. Every assessment runs in a worker process (fork, before
// anything in this process has touched the solver): libclingo 5.4.1 cannot interrupt its grounder
// and a few inputs crash it, so a worker that exceeds --time-limit on one reply is killed and that
// row says "timed-out", a worker that dies says "crashed", and the other rows go on. --jobs workers
// run at once. Workers receive a row index on a pipe and answer with the row as one line of JSON
// (llm::evalRowToJson).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/Supervisor.h"
#include "llm/Eval.h"

namespace humanav::cli {

// One row of the table: an instruction of the suite and the model whose reply is assessed.
struct EvalTask {
  const llm::SuiteEntry* entry;
  std::string model;
};

// The progress bar on standard error (drawn only when enabled: when it is a terminal).
class EvalProgress {
 public:
  EvalProgress(std::ostream& err, bool enabled, std::size_t total) : err_(err), enabled_(enabled), total_(total) {}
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

// Runs every task in up to `jobs` workers; rows in task order. nullopt, with the reason in
// `*error`, when no worker can be started or restarted, or every worker ended before the last row.
std::optional<std::vector<nlohmann::ordered_json>> runEvalPool(const std::vector<EvalTask>& tasks,
                                                               const llm::ReplySource& source,
                                                               const llm::AssessOptions& options,
                                                               const ResourceLimits& limits, std::size_t jobs,
                                                               EvalProgress& progress, std::string* error);

// In this process, one row after another (--no-isolation: for debuggers).
std::vector<nlohmann::ordered_json> runEvalInProcess(const std::vector<EvalTask>& tasks, const llm::ReplySource& source,
                                                     const llm::AssessOptions& options, EvalProgress& progress);

}  // namespace humanav::cli
