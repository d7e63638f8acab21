// Asking a model one instruction: what `translate --llm` and `eval --llm` share, so that both send
// the same prompt with the same client settings and run the same repair loop. The client's options
// from the flags and the environment (the key from HUMANAV_LLM_API_KEY, the timeouts, a replay's
// recorded settings), the conversation and the loop options for one instruction, and the fields of
// the transcript's session record.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ir/Dialect.h"
#include "ir/Maneuver.h"
#include "llm/ChatClient.h"
#include "llm/RepairLoop.h"

namespace humanav::llm {

// The client as the flags describe it.
struct AskSettings {
  std::string base_url;  // --llm; empty: the replayed transcript's URL, else http://replay.invalid/v1
  std::string model;     // --model
  double connect_timeout_seconds = 10;
  double request_timeout_seconds = 120;
  bool allow_plaintext_key = false;  // --llm-allow-plaintext-key (ClientOptions::allow_plaintext_key)
};

// The key in HUMANAV_LLM_API_KEY ("" when it is unset). nullopt when it holds a space or a control
// character: it goes into a header line, which such a byte could end and follow with headers of its
// own, so it is neither sent nor shown.
std::optional<std::string> apiKeyFromEnvironment();

// The client's options. `replay_session` (a --replay transcript's session record, or null) makes
// them a replay's: no key, no waits between attempts, the recorded URL and whether a key was sent.
ClientOptions askClientOptions(const AskSettings& settings, std::string api_key, const nlohmann::json* replay_session);

// One instruction to ask for, and the sequence its constraints must mean.
struct Question {
  std::string instruction;
  ir::ManeuverSequence expected;
  Dialect target = Dialect::Dlv;  // Dlv or Clingo: the dialect the prompt asks for
  int rounds = kDefaultRounds;
  std::string scenario;  // the facts the verification assumes (JSON lines or ASP facts); may be empty
  std::size_t max_reply_bytes = AssessOptions{}.max_reply_bytes;
};

// Junctions ahead: the expected sequence's length (at least 1).
int questionHorizon(const Question& question);
// The system and first user message (llm/Prompt.h, from the built-in knowledge base).
std::vector<ChatMessage> questionMessages(const Question& question);
// The repair loop's options for the question (the callbacks are left for the caller).
LoopOptions questionLoopOptions(const Question& question);

// The fields of a transcript's session record (TranscriptWriter::session); `version` is humanav's.
// `extra` fields (eval's row: "id") follow.
nlohmann::ordered_json sessionFields(const std::string& version, const ClientOptions& client, const Question& question,
                                     const nlohmann::ordered_json& extra = nlohmann::ordered_json::object());

// The dialect's name in transcripts and results ("dlv", "clingo").
std::string targetName(Dialect target);

}  // namespace humanav::llm
