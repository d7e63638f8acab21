// Transcripts of the LLM path: every request and reply as JSON lines (`translate --transcript FILE`),
// and their replay without a network (`--replay FILE`). docs/cli.md shows the format.
//
//   {"type":"session","format":1,"prompt":"v1","model":...,"url":...,"instruction":...,"dialect":...}
//   {"type":"exchange","round":1,"attempt":1,"request":{"url":...,"body":{...}},
//    "response":{"status":200,"error":null,"detail":null,"retry_after":null,"content_type":...,"body":"..."}}
//   {"type":"result", ...the JSON result of translate...}
//
// `eval --llm ... --transcript FILE` writes the same records, one session (naming the row's
// instruction: "id") per row, each followed by that row's exchanges and result (loadSessions).
//
// The API key is never written: it travels in a request header, which is not recorded, and any
// occurrence of it in a body (a server that echoes it) is replaced by "[redacted]". A body that is
// not valid UTF-8 is kept byte for byte as "body_base64".
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "llm/Http.h"

namespace humanav::llm {

inline constexpr int kTranscriptFormat = 1;

// `text` with every occurrence of `secret` replaced by "[redacted]" (nothing when secret is empty).
std::string redact(std::string_view text, std::string_view secret);
bool isValidUtf8(std::string_view text);
std::string base64Encode(std::string_view bytes);
std::optional<std::string> base64Decode(std::string_view text);

class TranscriptWriter {
 public:
  // `secret` (the API key) is redacted from everything written.
  TranscriptWriter(std::ostream& out, std::string secret);
  void session(const nlohmann::ordered_json& fields);
  void exchange(int round, int attempt, const HttpRequest& request, const HttpResponse& response);
  void result(const nlohmann::ordered_json& fields);
  bool good() const { return out_.good(); }

 private:
  void line(const nlohmann::ordered_json& record);
  std::ostream& out_;
  std::string secret_;
};

// One recorded exchange.
struct RecordedExchange {
  std::uint32_t line = 0;  // in the transcript
  SourceRange range;       // the whole line
  int round = 0;
  int attempt = 0;
  nlohmann::json request_body;
  HttpResponse response;
};

// Replays the exchanges of a transcript in order: post() compares the request's body with the
// recorded one ([llm-replay-mismatch] when they differ; the URL is not compared, so a transcript
// recorded against one server replays under any --llm) and returns the recorded response;
// [llm-replay-exhausted] when the run asks for more than was recorded.
class ReplayTransport : public Transport {
 public:
  // Reads the transcript buffer `file`; a line that is not a transcript record is reported
  // ([llm-transcript-invalid], at its line) and gives nullopt.
  static std::optional<ReplayTransport> load(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics);
  // The same, split at each session record: one replay per session (eval's transcript holds one
  // session per row). Exchanges before the first session record are a replay without a session.
  static std::optional<std::vector<ReplayTransport>> loadSessions(FileId file, SourceManager& sources,
                                                                  DiagnosticEngine& diagnostics);
  HttpResponse post(const HttpRequest& request) override;
  // Where [llm-replay-mismatch] and [llm-replay-exhausted] go from now on (the engine must read the
  // same SourceManager as the one the transcript was loaded into).
  void reportTo(DiagnosticEngine& diagnostics) { diagnostics_ = &diagnostics; }
  // The session record's fields (empty when the transcript has none).
  const nlohmann::json& session() const { return session_; }
  std::size_t remaining() const { return exchanges_.size() - next_; }
  std::size_t size() const { return exchanges_.size(); }

 private:
  ReplayTransport(FileId file, DiagnosticEngine& diagnostics) : file_(file), diagnostics_(&diagnostics) {}
  static std::optional<std::vector<ReplayTransport>> parse(FileId file, SourceManager& sources,
                                                           DiagnosticEngine& diagnostics, bool split);
  FileId file_;
  DiagnosticEngine* diagnostics_;
  nlohmann::json session_;
  std::vector<RecordedExchange> exchanges_;
  std::size_t next_ = 0;
};

// Where two request bodies first differ, in words ("message 3 (user): the recorded one starts
// '...', this one '...'"); empty when they are equal.
std::string describeRequestDifference(const nlohmann::json& recorded, const nlohmann::json& actual);

}  // namespace humanav::llm
