// The worker pool of `humanav eval`: every row (an instruction and a model) is assessed in a
// worker process, so that a reply that crashes libclingo or grounds without end costs one row.
//
// Workers are forked before anything in this process has touched the solver. Each receives a row
// index on a pipe and answers with one line of JSON: {"row": llm::evalRowToJson, "reply": the text
// assessed (a model's, for --save-responses), "transcript": the row's transcript lines}. A row that
// asks a model also sends "!wait" before each request and "!work" after each reply
// (reportModelWait), and the parent does not run the row's --time-limit in between: the client's
// own timeouts bound the waiting, as in translate --llm. A worker that exceeds --time-limit is
// killed and its row says "timed-out"; one that dies says "crashed"; the other rows go on.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/Supervisor.h"
#include "llm/Eval.h"

namespace humanav::cli {

// One row of the table: an instruction of the suite, and the model whose reply is assessed.
struct EvalTask {
  const llm::SuiteEntry* entry;
  std::string model;
};

// What the parent does with each row's line as it arrives (in the order rows finish).
using EvalRowSink = std::function<void(std::size_t index, const nlohmann::ordered_json& line)>;

// A progress bar on standard error (when it is a terminal): rows done of all.
class EvalProgress {
 public:
  EvalProgress(std::ostream& err, bool enabled, std::size_t total) : err_(err), enabled_(enabled), total_(total) {}
  void update(std::size_t done, std::string_view last);
  void done();

 private:
  std::ostream& err_;
  bool enabled_;
  std::size_t total_;
};

// Runs every task in up to `jobs` worker processes; the rows in task order, or nullopt with *error
// when no worker could be started.
std::optional<std::vector<nlohmann::ordered_json>> runEvalPool(const std::vector<EvalTask>& tasks,
                                                               const llm::ReplySource& source,
                                                               const llm::AssessOptions& options,
                                                               const ResourceLimits& limits, std::size_t jobs,
                                                               EvalProgress& progress, const EvalRowSink& sink,
                                                               std::string* error);

// In this process, one row after another (--no-isolation: for debuggers).
std::vector<nlohmann::ordered_json> runEvalInProcess(const std::vector<EvalTask>& tasks, const llm::ReplySource& source,
                                                     const llm::AssessOptions& options, EvalProgress& progress,
                                                     const EvalRowSink& sink);

// In a worker: tells the parent that the row now waits for a model (true) or checks its reply
// (false). Does nothing in the parent. The shape of llm::ModelRepliesOptions::on_network.
void reportModelWait(bool waiting);

}  // namespace humanav::cli
