// The second source of eval's replies: models asked through the chat client (llm/ChatClient.h) with
// the repair loop (llm/RepairLoop.h), exactly as `translate --llm` asks one (llm/Ask.h: the same
// prompt, key, timeouts, retries and rounds) — live over the network, or replayed from a transcript
// that `eval --llm ... --transcript FILE` wrote. A row is the last round's reply, assessed as written
// and after humanav's repairs, with the number of rounds; a row whose request failed (no connection,
// a bad key, 5xx after the retries, a truncated body, an empty reply, a replay that has no answer) is
// "llm-error" with the diagnostic's message and id.
//
// The transcript of an eval run is translate's format with one session record per row, which also
// names the row's instruction id: {"type":"session", ..., "model":M, ..., "id":"ID1"}, then the
// row's exchanges and its result record.
//
// Each row builds its own client, transport and diagnostics: rows may run in different processes
// (eval's workers). Nothing is printed.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ir/Source.h"
#include "llm/Ask.h"
#include "llm/Eval.h"
#include "llm/Transcript.h"

namespace humanav::llm {

struct ModelRepliesOptions {
  AskSettings client;   // the base URL and the timeouts (the model is each row's)
  std::string api_key;  // live runs only; never written
  int rounds = kDefaultRounds;
  Dialect target = Dialect::Dlv;  // the dialect asked for: Dlv or Clingo
  bool keep_transcript = false;   // fill EvalRow::transcript
  std::string version;            // humanav's, for the transcript's session records
  // Called with true before each request and with false after each reply (eval's workers tell the
  // parent, which does not run the row's time limit while the model is waited for). May be empty.
  std::function<void(bool waiting)> on_network;
};

class ModelReplies : public ReplySource {
 public:
  // Asks `models` over the network (libcurl).
  ModelReplies(std::vector<std::string> models, ModelRepliesOptions options);
  // Answers from the transcript `text` (named `name` in messages) with no network. `models` empty:
  // those the transcript recorded. nullopt, with `error` set (the diagnostics as text, one a line),
  // when a line is not a transcript record or a session names no model or no instruction id.
  static std::optional<ModelReplies> replay(const std::string& name, std::string text, std::vector<std::string> models,
                                            ModelRepliesOptions options, std::string* error);

  std::vector<std::string> models() const override { return models_; }
  // The last reply of the row's conversation (LlmError when a request failed).
  ReplyText reply(const std::string& model, const SuiteEntry& entry) const override;
  // "llm:MODEL/ID" (live), "TRANSCRIPT:MODEL/ID" (a replay).
  std::string locate(const std::string& model, const SuiteEntry& entry) const override;
  EvalRow row(const SuiteEntry& entry, const std::string& model, const AssessOptions& options) const override;
  bool replaying() const { return replayed_ != nullptr; }

 private:
  struct Replayed {
    std::string name;
    SourceManager sources;  // holds the transcript: the replays' diagnostics point into it
    std::map<std::pair<std::string, std::string>, ReplayTransport> rows;  // (model, id)
  };
  std::vector<std::string> models_;
  ModelRepliesOptions options_;
  std::shared_ptr<Replayed> replayed_;
};

}  // namespace humanav::llm
