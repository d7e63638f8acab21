// A client for the OpenAI-compatible chat-completions API (POST BASE_URL/chat/completions), the one
// API that OpenAI, xAI, Gemini's compatible endpoint, DeepSeek, Qwen (DashScope), Groq, Ollama,
// llama.cpp's server and vLLM all serve. Retries 429 (honouring Retry-After) and 5xx with
// exponential backoff and jitter; every failure is one diagnostic with an [llm-*] id. The API key
// goes into the Authorization header only: never into a diagnostic, the transcript or the result.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "llm/Http.h"
#include "llm/Transcript.h"

namespace humanav::llm {

// The environment variable that holds the API key (unset: no Authorization header, as a local
// Ollama or llama.cpp server wants).
inline constexpr const char* kApiKeyVariable = "HUMANAV_LLM_API_KEY";

struct ChatMessage {
  std::string role;  // "system", "user", "assistant"
  std::string content;
};

struct ClientOptions {
  std::string base_url;  // https://.../v1; "/chat/completions" is appended (unless it is there)
  std::string model;
  std::string api_key;  // never logged
  // A key that is not sent but is never shown either (a replay: the key of the environment, which
  // a recorded body may echo); redacted as api_key is.
  std::string redact_key;
  // Whether the requests carry a key, for the messages (a replay sends none but says what the
  // recorded run did); unset: whether api_key is empty.
  std::optional<bool> key_sent;
  // Send api_key over plain http:// to a host that is not loopback (--llm-allow-plaintext-key);
  // false: such a request is refused with [llm-plaintext-key] before a connection is made.
  bool allow_plaintext_key = false;
  double connect_timeout_seconds = 10;
  double request_timeout_seconds = 120;
  int max_attempts = 4;  // the first try and up to three retries
  double backoff_base_seconds = 1;
  double backoff_cap_seconds = 30;
  double max_retry_after_seconds = 60;  // a longer Retry-After is an error, not a wait
  std::size_t max_response_bytes = kDefaultMaxResponseBytes;
  double temperature = 0;
  // Waits between attempts (default: sleeps); a replay passes one that does not wait.
  std::function<void(double seconds)> sleep;
  // Uniform in [0, 1) for the jitter (default: a random device).
  std::function<double()> random;
};

// One attempt, as the result's "rounds" report it.
struct AttemptRecord {
  int attempt = 0;
  long status = 0;
  std::string error;          // transport error name, or empty
  double waited_seconds = 0;  // before this attempt
};

struct ChatReply {
  std::string content;
  std::string finish_reason;
  std::vector<AttemptRecord> attempts;
};

class ChatClient {
 public:
  // `transcript` may be null.
  ChatClient(ClientOptions options, Transport& transport, TranscriptWriter* transcript = nullptr);

  // Sends the conversation; the reply's text, or nullopt after reporting why not. `round` is
  // recorded in the transcript.
  std::optional<ChatReply> complete(const std::vector<ChatMessage>& messages, int round, DiagnosticEngine& diagnostics);

  std::string endpoint() const;                                             // BASE_URL/chat/completions
  std::string requestBody(const std::vector<ChatMessage>& messages) const;  // the JSON sent
  const ClientOptions& options() const { return options_; }
  // The attempts of the last complete() (also when it failed).
  const std::vector<AttemptRecord>& lastAttempts() const { return attempts_; }

  // The delay before retry `retry` (1 = the first retry): min(cap, base * 2^(retry-1)), scaled by a
  // jitter factor in [0.5, 1); a Retry-After the server sent wins when it is longer.
  double backoffSeconds(int retry, std::optional<double> retry_after) const;

 private:
  // Reports what a final response means; the reply when it is a good completion.
  std::optional<ChatReply> interpret(const HttpResponse& response, DiagnosticEngine& diagnostics) const;
  std::string serverMessage(const std::string& body) const;

  ClientOptions options_;
  Transport& transport_;
  TranscriptWriter* transcript_;
  std::vector<AttemptRecord> attempts_;
};

// True for the statuses worth retrying: 429 and 5xx (and 408).
bool retryableStatus(long status);

// Reports [llm-plaintext-key]: a key that would go unencrypted to `base_url` for the reason `why`
// (plaintextKeyProblem), with the ways out. The CLI reports it when it reads the flags, the client
// before each request.
void reportPlaintextKey(DiagnosticEngine& diagnostics, const std::string& base_url, const std::string& why);

}  // namespace humanav::llm
