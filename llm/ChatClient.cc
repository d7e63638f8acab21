#include "llm/ChatClient.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "ir/InputFile.h"
#include "ir/JsonDepth.h"
#include "ir/ProgramText.h"

namespace humanav::llm {
namespace {

using Json = nlohmann::json;

std::string seconds(double s) {
  if (s < 1) return std::to_string(static_cast<int>(std::lround(s * 1000))) + " ms";
  double rounded = std::round(s * 10) / 10;
  std::string text = std::to_string(rounded);
  text.erase(text.find_last_not_of('0') + 1);
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text + " s";
}

std::string statusText(long status) {
  switch (status) {
    case 400: return "400 Bad Request";
    case 401: return "401 Unauthorized";
    case 403: return "403 Forbidden";
    case 404: return "404 Not Found";
    case 408: return "408 Request Timeout";
    case 413: return "413 Payload Too Large";
    case 422: return "422 Unprocessable Entity";
    case 429: return "429 Too Many Requests";
    case 500: return "500 Internal Server Error";
    case 502: return "502 Bad Gateway";
    case 503: return "503 Service Unavailable";
    case 504: return "504 Gateway Timeout";
    default: return std::to_string(status);
  }
}

bool retryableTransport(TransportError error) { return error == TransportError::ConnectionDropped; }

// The offset of the `\uXXXX` escape (XXXX a UTF-16 surrogate) that has no partner, the last one
// that starts before `stop` (nlohmann's 1-based byte of the error); nullopt when there is none.
std::optional<std::size_t> unpairedSurrogate(const std::string& body, std::size_t stop) {
  auto hex = [&](std::size_t at) -> std::optional<unsigned> {
    if (at + 6 > body.size() || body[at] != '\\' || body[at + 1] != 'u') return std::nullopt;
    unsigned value = 0;
    for (std::size_t i = at + 2; i < at + 6; ++i) {
      char c = body[i];
      unsigned digit = c >= '0' && c <= '9'   ? static_cast<unsigned>(c - '0')
                       : c >= 'a' && c <= 'f' ? static_cast<unsigned>(c - 'a' + 10)
                       : c >= 'A' && c <= 'F' ? static_cast<unsigned>(c - 'A' + 10)
                                              : 16u;
      if (digit == 16) return std::nullopt;
      value = value * 16 + digit;
    }
    return value;
  };
  std::optional<std::size_t> found;
  for (std::size_t at = 0; at < body.size() && at < stop; ++at) {
    if (body[at] != '\\') continue;
    auto value = hex(at);
    if (!value) {
      ++at;  // an escape such as \\ or \": its second character is not the start of another
      continue;
    }
    if (*value >= 0xD800 && *value <= 0xDBFF) {
      auto low = hex(at + 6);
      if (low && *low >= 0xDC00 && *low <= 0xDFFF) {
        at += 11;  // a pair
        continue;
      }
      found = at;
    } else if (*value >= 0xDC00 && *value <= 0xDFFF) {
      found = at;
    }
    at += 5;
  }
  return found;
}

}  // namespace

void reportPlaintextKey(DiagnosticEngine& diagnostics, const std::string& base_url, const std::string& why) {
  diagnostics
      .report(DiagId::LlmPlaintextKey, {},
              "--llm '" + ir::programtext::displayValue(redactUrl(base_url)) +
                  "' is refused: " + ir::programtext::displayValue(why, 300) + "; nothing was sent")
      .note(std::string("use https://, or a server on this machine (http://127.0.0.1:PORT/v1); ") + "without a key (" +
            kApiKeyVariable + " unset) nothing secret is sent; " +
            "--llm-allow-plaintext-key sends the key in clear anyway");
}

bool retryableStatus(long status) { return status == 429 || status == 408 || (status >= 500 && status <= 599); }

ChatClient::ChatClient(ClientOptions options, Transport& transport, TranscriptWriter* transcript)
    : options_(std::move(options)), transport_(transport), transcript_(transcript) {
  if (!options_.sleep) options_.sleep = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  if (!options_.random) {
    auto engine = std::make_shared<std::mt19937_64>(std::random_device{}());
    options_.random = [engine] { return std::uniform_real_distribution<double>(0, 1)(*engine); };
  }
  options_.max_attempts = std::max(1, options_.max_attempts);
}

std::string ChatClient::endpoint() const {
  // The path goes before a query (https://h/openai/deployments/d?api-version=2024-06-01).
  std::string base = options_.base_url, query;
  if (std::size_t mark = base.find('?'); mark != std::string::npos) {
    query = base.substr(mark);
    base.resize(mark);
  }
  while (!base.empty() && base.back() == '/') base.pop_back();
  constexpr std::string_view suffix = "/chat/completions";
  if (base.size() >= suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0)
    return base + query;
  return base + std::string(suffix) + query;
}

std::string ChatClient::requestBody(const std::vector<ChatMessage>& messages) const {
  nlohmann::ordered_json body;
  body["model"] = options_.model;
  body["temperature"] = options_.temperature;
  body["stream"] = false;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& m : messages) list.push_back({{"role", m.role}, {"content", m.content}});
  body["messages"] = std::move(list);
  return body.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

double ChatClient::backoffSeconds(int retry, std::optional<double> retry_after) const {
  double exponential = options_.backoff_base_seconds * std::pow(2.0, std::max(0, retry - 1));
  double delay = std::min(options_.backoff_cap_seconds, exponential) * (0.5 + 0.5 * options_.random());
  if (retry_after) delay = std::max(delay, *retry_after);
  return delay;
}

std::string ChatClient::serverMessage(const std::string& body) const {
  // An error body is often {"error": {"message": "..."}} (OpenAI and most others) or {"error": "..."}.
  std::string message;
  if (ir::jsonDepth(body) <= ir::kMaxJsonDepth) {
    Json j = Json::parse(body, nullptr, false);
    if (j.is_object() && j.contains("error")) {
      const Json& e = j["error"];
      if (e.is_string())
        message = e.get<std::string>();
      else if (e.is_object() && e.contains("message") && e["message"].is_string())
        message = e["message"].get<std::string>();
    } else if (j.is_object() && j.contains("message") && j["message"].is_string()) {
      message = j["message"].get<std::string>();
    }
  }
  if (message.empty() && !body.empty() && body.size() < 400 && isValidUtf8(body)) message = body;
  message = redact(redact(message, options_.api_key), options_.redact_key);
  if (message.empty()) return "";
  return "; the server says: '" + ir::programtext::displayValue(message, 200) + "'";
}

std::optional<ChatReply> ChatClient::complete(const std::vector<ChatMessage>& messages, int round,
                                              DiagnosticEngine& diagnostics) {
  attempts_.clear();
  std::string url = endpoint();
  std::string shown = redactUrl(url);
  if (std::string why = checkBaseUrl(options_.base_url); !why.empty()) {
    diagnostics
        .report(DiagId::LlmBadUrl, {},
                "--llm '" + ir::programtext::displayValue(redactUrl(options_.base_url)) + "' is not usable: " + why)
        .note("give the API's base URL, e.g. https://api.openai.com/v1 or http://127.0.0.1:11434/v1 (Ollama)");
    return std::nullopt;
  }
  if (!options_.api_key.empty() && !options_.allow_plaintext_key)
    if (std::string why = plaintextKeyProblem(url); !why.empty()) {
      reportPlaintextKey(diagnostics, options_.base_url, why);
      return std::nullopt;
    }
  HttpRequest request;
  request.url = url;
  request.allow_plaintext_key = options_.allow_plaintext_key;
  request.body = requestBody(messages);
  request.bearer = options_.api_key;
  request.connect_timeout_seconds = options_.connect_timeout_seconds;
  request.total_timeout_seconds = options_.request_timeout_seconds;
  request.max_response_bytes = options_.max_response_bytes;

  HttpResponse response;
  double waited = 0;
  for (int attempt = 1;; ++attempt) {
    response = transport_.post(request);
    attempts_.push_back({attempt, response.status,
                         response.error == TransportError::None ? "" : std::string(transportErrorName(response.error)),
                         waited});
    if (response.aborted) return std::nullopt;  // the replay reported why
    if (transcript_) transcript_->exchange(round, attempt, request, response);
    bool retry =
        response.error == TransportError::None ? retryableStatus(response.status) : retryableTransport(response.error);
    if (!retry || attempt >= options_.max_attempts) break;
    if (response.retry_after_seconds && *response.retry_after_seconds > options_.max_retry_after_seconds) {
      diagnostics
          .report(DiagId::LlmServerError, {},
                  "the LLM server at " + shown + " answered HTTP " + statusText(response.status) +
                      " and asks to retry after " + seconds(*response.retry_after_seconds) + ", longer than the " +
                      seconds(options_.max_retry_after_seconds) + " humanav waits" + serverMessage(response.body))
          .note("try again later, or use another model or endpoint");
      return std::nullopt;
    }
    waited = backoffSeconds(attempt, response.retry_after_seconds);
    options_.sleep(waited);
  }
  auto reply = interpret(response, diagnostics);
  if (reply) reply->attempts = attempts_;
  return reply;
}

std::optional<ChatReply> ChatClient::interpret(const HttpResponse& response, DiagnosticEngine& diagnostics) const {
  std::string shown = redactUrl(endpoint());
  std::string tries =
      attempts_.size() > 1 ? " (after " + std::to_string(attempts_.size()) + " attempts)" : std::string();
  std::string detail = redact(redact(response.detail, options_.api_key), options_.redact_key);
  switch (response.error) {
    case TransportError::None: break;
    case TransportError::BadUrl:
      diagnostics.report(DiagId::LlmBadUrl, {}, "cannot send a request to " + shown + ": " + detail);
      return std::nullopt;
    case TransportError::KeyInClear: reportPlaintextKey(diagnostics, options_.base_url, detail); return std::nullopt;
    case TransportError::NotHttp:
      diagnostics
          .report(DiagId::LlmBadResponse, {},
                  "the LLM server at " + shown + " did not answer in HTTP" + tries + ": " + detail)
          .note("is --llm the address of an HTTP server? The port may belong to another service (SSH, a database)");
      return std::nullopt;
    case TransportError::ConnectTimeout:
      diagnostics
          .report(DiagId::LlmTimeout, {},
                  "no connection to the LLM server at " + shown + " within " +
                      seconds(options_.connect_timeout_seconds) + tries + ": " + detail)
          .note("is the server up and the address right? --connect-timeout SECONDS waits longer");
      return std::nullopt;
    case TransportError::Timeout:
      diagnostics
          .report(DiagId::LlmTimeout, {},
                  "the LLM server at " + shown + " did not finish its reply within " +
                      seconds(options_.request_timeout_seconds) + tries + ": " + detail)
          .note("a large model can be slow: --request-timeout SECONDS waits longer");
      return std::nullopt;
    case TransportError::TooLarge:
      diagnostics
          .report(DiagId::LlmReplyTooLarge, {},
                  "the LLM server at " + shown + " sent more than " + formatBytes(options_.max_response_bytes) +
                      "; reading stopped there and the reply is refused")
          .note("a chat completion with a few constraints is a few KiB: this is not an answer to the prompt");
      return std::nullopt;
    case TransportError::CouldNotResolve:
    case TransportError::ConnectionRefused:
    case TransportError::ConnectionDropped:
    case TransportError::Tls:
    case TransportError::Other: {
      std::string what = response.error == TransportError::ConnectionRefused ? "refused the connection"
                         : response.error == TransportError::CouldNotResolve ? "could not be found"
                         : response.error == TransportError::ConnectionDropped
                             ? "closed the connection before its reply was complete"
                         : response.error == TransportError::Tls ? "failed the TLS handshake"
                                                                 : "could not be reached";
      diagnostics
          .report(DiagId::LlmConnectionFailed, {}, "the LLM server at " + shown + " " + what + tries + ": " + detail)
          .note(response.error == TransportError::ConnectionRefused
                    ? "nothing listens there: start the server (e.g. `ollama serve`) or correct --llm"
                    : "check --llm and the network");
      return std::nullopt;
    }
  }
  if (response.status == 401 || response.status == 403) {
    bool has_key = options_.key_sent.value_or(!options_.api_key.empty());
    diagnostics
        .report(DiagId::LlmAuthFailed, {},
                "the LLM server at " + shown + " refused the request with HTTP " + statusText(response.status) +
                    (has_key ? ": the API key is not accepted" : ": it wants an API key and none was sent") +
                    serverMessage(response.body))
        .note(std::string("set ") + kApiKeyVariable +
              " to a key for this server (it is read from the environment only" + " and never printed or recorded)");
    return std::nullopt;
  }
  if (response.status < 200 || response.status > 299) {
    Diagnostic& d = diagnostics.report(DiagId::LlmServerError, {},
                                       "the LLM server at " + shown + " answered HTTP " + statusText(response.status) +
                                           tries + serverMessage(response.body));
    if (response.status == 404) d.note("is the base URL right (it usually ends in /v1) and does --model exist there?");
    if (retryableStatus(response.status)) d.note("the server is overloaded or failing: try again later");
    return std::nullopt;
  }
  // A 2xx: the body must be a chat completion.
  auto bad = [&](const std::string& why) {
    std::string type = response.content_type.empty() ? "" : " (Content-Type: " + response.content_type + ")";
    diagnostics
        .report(DiagId::LlmBadResponse, {},
                "the LLM server at " + shown + " sent a body that is not a chat completion" + type + ": " + why)
        .note("is --llm the base URL of an OpenAI-compatible API (the one that serves /chat/completions)?");
    return std::nullopt;
  };
  if (response.body.empty()) return bad("the body is empty");
  if (ir::jsonDepth(response.body) > ir::kMaxJsonDepth)
    return bad("JSON nested deeper than " + std::to_string(ir::kMaxJsonDepth) + " levels");
  Json j;
  try {
    j = Json::parse(response.body);
  } catch (const Json::parse_error& e) {
    std::string message = e.what();
    if (e.byte >= response.body.size() || message.find("end of input") != std::string::npos)
      return bad("the JSON ends after " + std::to_string(response.body.size()) +
                 " bytes, before the document does (a truncated body)");
    if (message.find("UTF-8") != std::string::npos || message.find("utf-8") != std::string::npos)
      return bad("a string is not valid UTF-8 (at byte " + std::to_string(e.byte) + ")");
    if (message.find("surrogate") != std::string::npos) {
      // The parser stops after the escape that follows a lone `\ud800` (or at a lone `\udc00`):
      // point at the unpaired escape itself.
      if (auto at = unpairedSurrogate(response.body, e.byte))
        return bad("a string holds the unpaired UTF-16 surrogate '" + response.body.substr(*at, 6) + "' at byte " +
                   std::to_string(*at + 1) +
                   " (\\uD800-\\uDBFF must be followed by a \\uDC00-\\uDFFF escape; a lone one is no character)");
    }
    return bad("not JSON at byte " + std::to_string(e.byte) + " ('" +
               ir::programtext::displayValue(response.body.substr(e.byte > 0 ? e.byte - 1 : 0, 30), 30) + "')");
  }
  if (!j.is_object()) return bad("the JSON is not an object");
  if (j.contains("error") && !j["error"].is_null()) return bad("it reports an error" + serverMessage(response.body));
  if (!j.contains("choices") || !j["choices"].is_array()) return bad("it has no \"choices\" array");
  if (j["choices"].empty()) return bad("\"choices\" is empty");
  const Json& choice = j["choices"][0];
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object())
    return bad("choices[0] has no \"message\" object");
  const Json& message = choice["message"];
  ChatReply reply;
  if (choice.contains("finish_reason") && choice["finish_reason"].is_string())
    reply.finish_reason = choice["finish_reason"].get<std::string>();
  const Json content = message.contains("content") ? message["content"] : Json();
  if (content.is_string()) {
    reply.content = content.get<std::string>();
  } else if (content.is_array()) {
    // Content parts: [{"type": "text", "text": "..."}].
    for (const auto& part : content)
      if (part.is_object() && part.contains("text") && part["text"].is_string()) reply.content += part["text"];
  } else if (!content.is_null()) {
    return bad("choices[0].message.content is neither text nor a list of parts");
  }
  if (reply.content.find_first_not_of(" \t\r\n") == std::string::npos) {
    std::string why = reply.finish_reason.empty() ? "" : " (finish_reason: '" + reply.finish_reason + "')";
    Diagnostic& d = diagnostics.report(
        DiagId::LlmEmptyReply, {},
        "the model '" + ir::programtext::displayValue(options_.model) + "' at " + shown + " sent an empty reply" + why);
    if (reply.finish_reason == "length") d.note("the reply was cut at the model's token limit before any text");
    if (reply.finish_reason == "content_filter") d.note("the server's content filter removed the reply");
    return std::nullopt;
  }
  return reply;
}

}  // namespace humanav::llm
