#include "llm/Transcript.h"

#include <algorithm>
#include <array>

#include "ir/JsonDepth.h"
#include "ir/ProgramText.h"

namespace humanav::llm {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr std::size_t kTooLargeKeptBytes = 1024;
constexpr std::string_view kBase64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

OrderedJson optionalString(const std::string& text) { return text.empty() ? OrderedJson(nullptr) : OrderedJson(text); }

// The first bytes of a string for a message.
std::string excerpt(const std::string& text) { return "'" + ir::programtext::displayValue(text, 60) + "'"; }

}  // namespace

std::string redact(std::string_view text, std::string_view secret) {
  if (secret.empty()) return std::string(text);
  std::string out;
  std::size_t at = 0;
  for (std::size_t hit; (hit = text.find(secret, at)) != std::string_view::npos; at = hit + secret.size())
    out.append(text.substr(at, hit - at)).append("[redacted]");
  out.append(text.substr(at));
  return out;
}

bool isValidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t n = utf8SequenceLength(text, i);
    if (n == 1 && static_cast<unsigned char>(text[i]) >= 0x80) return false;
    i += n;
  }
  return true;
}

std::string base64Encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t chunk = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 2]);
    out += kBase64[(chunk >> 18) & 63];
    out += kBase64[(chunk >> 12) & 63];
    out += i + 1 < bytes.size() ? kBase64[(chunk >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kBase64[chunk & 63] : '=';
  }
  return out;
}

std::optional<std::string> base64Decode(std::string_view text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t chunk = 0;
    int padding = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      char c = text[i + k];
      std::uint32_t value = 0;
      if (c == '=' && i + 4 == text.size() && k >= 2) {
        ++padding;
      } else {
        if (padding) return std::nullopt;
        std::size_t pos = kBase64.find(c);
        if (pos == std::string_view::npos) return std::nullopt;
        value = static_cast<std::uint32_t>(pos);
      }
      chunk = (chunk << 6) | value;
    }
    out += static_cast<char>((chunk >> 16) & 0xFF);
    if (padding < 2) out += static_cast<char>((chunk >> 8) & 0xFF);
    if (padding < 1) out += static_cast<char>(chunk & 0xFF);
  }
  return out;
}

TranscriptWriter::TranscriptWriter(std::ostream& out, std::string secret) : out_(out), secret_(std::move(secret)) {}

void TranscriptWriter::line(const OrderedJson& record) {
  std::string text = record.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
  // Belt and braces: the key never reaches the file, even inside an escaped string.
  out_ << redact(text, secret_) << '\n';
  out_.flush();
}

void TranscriptWriter::session(const OrderedJson& fields) {
  OrderedJson record;
  record["type"] = "session";
  record["format"] = kTranscriptFormat;
  for (const auto& [key, value] : fields.items()) record[key] = value;
  line(record);
}

void TranscriptWriter::exchange(int round, int attempt, const HttpRequest& request, const HttpResponse& response) {
  OrderedJson record;
  record["type"] = "exchange";
  record["round"] = round;
  record["attempt"] = attempt;
  OrderedJson req;
  req["url"] = redactUrl(request.url);
  OrderedJson body = OrderedJson::parse(redact(request.body, secret_), nullptr, false);
  req["body"] = body.is_discarded() ? OrderedJson(redact(request.body, secret_)) : body;
  record["request"] = std::move(req);
  OrderedJson res;
  res["status"] = response.status;
  res["error"] = response.error == TransportError::None ? OrderedJson(nullptr)
                                                        : OrderedJson(std::string(transportErrorName(response.error)));
  res["detail"] = optionalString(redact(response.detail, secret_));
  res["retry_after"] = response.retry_after_seconds ? OrderedJson(*response.retry_after_seconds) : OrderedJson(nullptr);
  res["content_type"] = optionalString(response.content_type);
  std::string body_text = redact(response.body, secret_);
  // A body refused for its size is kept only as far as it tells what it was (a replay refuses it
  // again from "error"); the transcript stays small.
  if (response.error == TransportError::TooLarge && body_text.size() > kTooLargeKeptBytes) {
    body_text.resize(kTooLargeKeptBytes);
    while (!body_text.empty() && !isValidUtf8(body_text)) body_text.pop_back();
    res["body_cut"] = true;
  }
  if (isValidUtf8(body_text))
    res["body"] = body_text;
  else
    res["body_base64"] = base64Encode(body_text);
  record["response"] = std::move(res);
  line(record);
}

void TranscriptWriter::result(const OrderedJson& fields) {
  OrderedJson record;
  record["type"] = "result";
  for (const auto& [key, value] : fields.items()) record[key] = value;
  line(record);
}

std::optional<ReplayTransport> ReplayTransport::load(FileId file, SourceManager& sources,
                                                     DiagnosticEngine& diagnostics) {
  auto replays = parse(file, sources, diagnostics, /*split=*/false);
  if (!replays) return std::nullopt;
  return std::move(replays->front());
}

std::optional<std::vector<ReplayTransport>> ReplayTransport::loadSessions(FileId file, SourceManager& sources,
                                                                          DiagnosticEngine& diagnostics) {
  return parse(file, sources, diagnostics, /*split=*/true);
}

std::optional<std::vector<ReplayTransport>> ReplayTransport::parse(FileId file, SourceManager& sources,
                                                                   DiagnosticEngine& diagnostics, bool split) {
  std::vector<ReplayTransport> replays;
  replays.push_back(ReplayTransport(file, diagnostics));
  std::string_view text = sources.text(file);
  bool ok = true;
  std::uint32_t line_number = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    std::string_view line = text.substr(begin, end - begin);
    SourceRange range{file, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)};
    begin = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    auto bad = [&](const std::string& why) {
      diagnostics.report(DiagId::LlmTranscriptInvalid, range, "not a transcript record: " + why)
          .note("a transcript is what `humanav translate --llm ... --transcript FILE` wrote: one JSON object a line");
      ok = false;
    };
    if (ir::jsonDepth(line) > ir::kMaxJsonDepth) {
      bad("JSON nested deeper than " + std::to_string(ir::kMaxJsonDepth) + " levels");
      continue;
    }
    Json record = Json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.is_object()) {
      bad("the line is not a JSON object");
      continue;
    }
    std::string type = record.contains("type") && record["type"].is_string() ? record["type"].get<std::string>() : "";
    if (type == "session") {
      if (record.contains("format") && record["format"] != kTranscriptFormat) {
        bad("transcript format " + record["format"].dump() + ", expected " + std::to_string(kTranscriptFormat));
        continue;
      }
      if (split && (!replays.back().session_.is_null() || !replays.back().exchanges_.empty()))
        replays.push_back(ReplayTransport(file, diagnostics));
      replays.back().session_ = record;
      continue;
    }
    if (type == "result") continue;
    if (type != "exchange") {
      bad(type.empty() ? "no \"type\"" : "unknown type " + excerpt(type) + " (session, exchange or result)");
      continue;
    }
    RecordedExchange exchange;
    exchange.line = line_number;
    exchange.range = range;
    const Json& request = record.contains("request") ? record["request"] : Json();
    const Json& response = record.contains("response") ? record["response"] : Json();
    if (!request.is_object() || !request.contains("body") || !response.is_object() || !response.contains("status") ||
        !response["status"].is_number_integer()) {
      bad("an exchange needs \"request\" with \"body\" and \"response\" with an integer \"status\"");
      continue;
    }
    // "round" and "attempt" count from 1; a string, a fraction or 10^100 is no count.
    std::string problem;
    auto count = [&](const char* key) {
      if (!record.contains(key)) return 0;
      const Json& v = record[key];
      if (v.is_number_unsigned() && v.get<std::uint64_t>() >= 1 && v.get<std::uint64_t>() <= 1000000)
        return static_cast<int>(v.get<std::uint64_t>());
      if (v.is_number_integer() && v.get<std::int64_t>() >= 1 && v.get<std::int64_t>() <= 1000000)
        return static_cast<int>(v.get<std::int64_t>());
      if (problem.empty())
        problem = std::string("\"") + key + "\" must be a whole number from 1 to 1000000, not " + excerpt(v.dump());
      return 0;
    };
    exchange.round = count("round");
    exchange.attempt = count("attempt");
    const Json& status = response["status"];
    const bool status_ok =
        (status.is_number_unsigned() && status.get<std::uint64_t>() <= 599) ||
        (status.is_number_integer() && status.get<std::int64_t>() >= 0 && status.get<std::int64_t>() <= 599);
    if (problem.empty() && (!status_ok || (status.get<std::int64_t>() > 0 && status.get<std::int64_t>() < 100)))
      problem = "\"status\" must be an HTTP status from 100 to 599, or 0 (no reply), not " + excerpt(status.dump());
    if (problem.empty() && response.contains("body") && !response["body"].is_string() && !response["body"].is_null())
      problem = "\"body\" must be a string (the body as received), not " + std::string(response["body"].type_name());
    if (problem.empty() && response.contains("body_base64") && !response["body_base64"].is_string())
      problem = "\"body_base64\" must be a string";
    if (!problem.empty()) {
      bad(problem);
      continue;
    }
    exchange.request_body = request["body"];
    HttpResponse& r = exchange.response;
    r.status = static_cast<long>(status.get<std::int64_t>());
    if (response.contains("error") && response["error"].is_string()) {
      auto error = parseTransportError(response["error"].get<std::string>());
      if (!error) {
        bad("unknown transport error " + excerpt(response["error"].get<std::string>()));
        continue;
      }
      r.error = *error;
    }
    if (response.contains("detail") && response["detail"].is_string()) r.detail = response["detail"].get<std::string>();
    if (response.contains("retry_after") && response["retry_after"].is_number())
      r.retry_after_seconds = response["retry_after"].get<double>();
    if (response.contains("content_type") && response["content_type"].is_string())
      r.content_type = response["content_type"].get<std::string>();
    if (response.contains("body_base64") && response["body_base64"].is_string()) {
      auto bytes = base64Decode(response["body_base64"].get<std::string>());
      if (!bytes) {
        bad("\"body_base64\" is not base64");
        continue;
      }
      r.body = std::move(*bytes);
    } else if (response.contains("body") && response["body"].is_string()) {
      r.body = response["body"].get<std::string>();
    }
    replays.back().exchanges_.push_back(std::move(exchange));
  }
  if (!ok) return std::nullopt;
  if (split && replays.front().session_.is_null() && replays.front().exchanges_.empty()) replays.erase(replays.begin());
  return replays;
}

HttpResponse ReplayTransport::post(const HttpRequest& request) {
  HttpResponse failed;
  failed.error = TransportError::Other;
  failed.aborted = true;
  if (next_ >= exchanges_.size()) {
    SourceRange end{file_, 0, 0};
    diagnostics_
        ->report(
            DiagId::LlmReplayExhausted, end,
            "the transcript holds " + std::to_string(exchanges_.size()) + " exchange(s) and this run asks for one more")
        .note(
            "a replay answers exactly the requests that were recorded; record again with --transcript, or give "
            "--rounds as when it was recorded");
    return failed;
  }
  const RecordedExchange& recorded = exchanges_[next_];
  Json actual = Json::parse(request.body, nullptr, false);
  std::string difference = describeRequestDifference(recorded.request_body, actual);
  if (!difference.empty()) {
    diagnostics_
        ->report(DiagId::LlmReplayMismatch, recorded.range,
                 "the request differs from the one recorded here (round " + std::to_string(recorded.round) +
                     ", attempt " + std::to_string(recorded.attempt) + "): " + difference)
        .note(
            "the replay answers only the requests it recorded: same instruction, --model, --to, prompt version and "
            "rounds");
    return failed;
  }
  ++next_;
  return recorded.response;
}

std::string describeRequestDifference(const Json& recorded, const Json& actual) {
  if (recorded == actual) return "";
  if (!recorded.is_object() || !actual.is_object()) return "the recorded request body is not a JSON object";
  for (const char* key : {"model", "temperature", "stream"}) {
    Json a = recorded.contains(key) ? recorded[key] : Json();
    Json b = actual.contains(key) ? actual[key] : Json();
    if (a != b) return std::string("\"") + key + "\" was " + a.dump() + ", now " + b.dump();
  }
  const Json empty = Json::array();
  const Json& ma = recorded.contains("messages") ? recorded["messages"] : empty;
  const Json& mb = actual.contains("messages") ? actual["messages"] : empty;
  if (!ma.is_array() || !mb.is_array()) return "the recorded \"messages\" is not an array";
  std::size_t n = std::min(ma.size(), mb.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (ma[i] == mb[i]) continue;
    std::string role = mb[i].is_object() && mb[i].contains("role") && mb[i]["role"].is_string()
                           ? mb[i]["role"].get<std::string>()
                           : "?";
    std::string a = ma[i].is_object() && ma[i].contains("content") && ma[i]["content"].is_string()
                        ? ma[i]["content"].get<std::string>()
                        : ma[i].dump();
    std::string b = mb[i].is_object() && mb[i].contains("content") && mb[i]["content"].is_string()
                        ? mb[i]["content"].get<std::string>()
                        : mb[i].dump();
    std::size_t at = 0;
    while (at < a.size() && at < b.size() && a[at] == b[at]) ++at;
    std::size_t from = at > 20 ? at - 20 : 0;
    return "message " + std::to_string(i + 1) + " (" + role + ") differs at character " + std::to_string(at + 1) +
           ": recorded " + excerpt(a.substr(from, 60)) + ", now " + excerpt(b.substr(from, 60));
  }
  if (ma.size() != mb.size())
    return "the recorded request has " + std::to_string(ma.size()) + " message(s), this one " +
           std::to_string(mb.size());
  return "the request bodies differ";
}

}  // namespace humanav::llm
