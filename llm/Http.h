// One HTTP POST over libcurl, and the seam (Transport) that lets the chat client run from a
// transcript instead of the network. Nothing here prints, logs or keeps the bearer key: it goes
// into one request header and nowhere else (not into errors, not into the transcript).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace humanav::llm {

// The largest response body read by default (a chat completion is a few KiB; a larger body stops
// at this cap and is refused as [llm-reply-too-large]).
inline constexpr std::size_t kDefaultMaxResponseBytes = std::size_t{4} << 20;

struct HttpRequest {
  std::string url;     // absolute http:// or https:// URL
  std::string body;    // the JSON document
  std::string bearer;  // the API key, or empty for a server that needs none; never logged
  double connect_timeout_seconds = 10;
  double total_timeout_seconds = 120;
  std::size_t max_response_bytes = kDefaultMaxResponseBytes;
  // Send `bearer` over plain http:// to a host that is not loopback (the key crosses the network
  // unencrypted); false: such a request is refused before a connection is made.
  bool allow_plaintext_key = false;
};

// What failed below HTTP (no status line, or a body that could not be read to its end).
enum class TransportError : std::uint8_t {
  None,
  BadUrl,             // not http(s), or not a URL curl can use
  CouldNotResolve,    // the host name does not resolve
  ConnectionRefused,  // nothing listens there (or a firewall rejects)
  ConnectTimeout,     // no connection within the connect timeout
  Timeout,            // connected, but the whole exchange took longer than the total timeout
  ConnectionDropped,  // the server closed or reset the connection before the reply was complete
  TooLarge,           // the body passed max_response_bytes (reading stopped there)
  Tls,                // TLS handshake or certificate failure
  NotHttp,            // the server's reply is not HTTP (an SSH banner, HTTP/0.9, bad framing or encoding)
  KeyInClear,         // refused before connecting: the key would go unencrypted to a host that is not loopback
  Other,
};
std::string_view transportErrorName(TransportError error);  // "connection-refused", ...
std::optional<TransportError> parseTransportError(std::string_view name);

struct HttpResponse {
  TransportError error = TransportError::None;
  std::string detail;                         // libcurl's description of a transport error (never holds the key)
  long status = 0;                            // the HTTP status, 0 when none was received
  std::string body;                           // at most max_response_bytes
  std::optional<double> retry_after_seconds;  // the Retry-After header (delta-seconds or an HTTP date)
  std::string content_type;
  // The transport reported its own diagnostic (a replay that ran out or whose request differs):
  // the caller stops without retrying and without a diagnostic of its own.
  bool aborted = false;
};

// Sends one request and returns what came back. Implementations: CurlTransport (the network) and
// the replay of a transcript (llm/Transcript.h).
class Transport {
 public:
  virtual ~Transport() = default;
  virtual HttpResponse post(const HttpRequest& request) = 0;
};

class CurlTransport : public Transport {
 public:
  HttpResponse post(const HttpRequest& request) override;
};

// libcurl's global initialisation (curl_global_init), once per process; post() does it too. It is
// not thread-safe: call it while the process has one thread, and before fork() when the children
// will use the network (they inherit it; each post() has its own handle, so no connection is ever
// shared across a fork).
void initNetwork();

// The scheme check done before any request: "" when `url` is an http:// or https:// URL with a
// host, else why not (for [llm-bad-url]).
std::string checkBaseUrl(std::string_view url);
// `url` without a user:password@ part (what messages and transcripts show).
std::string redactUrl(std::string_view url);
// True when the URL's host is a loopback address (127.0.0.0/8 in dotted decimal, ::1 or an
// IPv4-mapped 127.x address in brackets) or localhost, which libcurl resolves to loopback itself
// without asking DNS. Such a request never goes via a proxy.
bool isLoopbackUrl(std::string_view url);
// "" when a request that carries an API key may go to `url`: https://, or http:// to a loopback
// host; else why not (for [llm-plaintext-key]). Other spellings of a loopback address (127.1,
// 0x7f.0.0.1, a trailing dot) count as not loopback: refusing them costs a retyped URL, while
// accepting a spelling that some resolver reads otherwise would send the key into the network.
std::string plaintextKeyProblem(std::string_view url);
// Parses a Retry-After value: delta-seconds, or an HTTP date (seconds from `now`, at least 0).
std::optional<double> parseRetryAfter(std::string_view value, std::int64_t now_unix_seconds);

}  // namespace humanav::llm
