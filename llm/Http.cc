#include "llm/Http.h"

#include <arpa/inet.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <ctime>
#include <mutex>

#include "llm/CurlLibrary.h"

namespace humanav::llm {
namespace {

constexpr std::array<std::pair<TransportError, std::string_view>, 12> kTransportNames = {{
    {TransportError::None, "none"},
    {TransportError::BadUrl, "bad-url"},
    {TransportError::CouldNotResolve, "could-not-resolve"},
    {TransportError::ConnectionRefused, "connection-refused"},
    {TransportError::ConnectTimeout, "connect-timeout"},
    {TransportError::Timeout, "timeout"},
    {TransportError::ConnectionDropped, "connection-dropped"},
    {TransportError::TooLarge, "too-large"},
    {TransportError::Tls, "tls"},
    {TransportError::NotHttp, "not-http"},
    {TransportError::KeyInClear, "key-in-clear"},
    {TransportError::Other, "other"},
}};

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

// The authority of an absolute URL ("user@host:port"), and where it starts.
std::string_view authorityOf(std::string_view url, std::size_t* start = nullptr) {
  std::size_t scheme_end = url.find("://");
  if (scheme_end == std::string_view::npos) return {};
  std::size_t begin = scheme_end + 3;
  std::size_t end = url.find_first_of("/?#", begin);
  if (end == std::string_view::npos) end = url.size();
  if (start) *start = begin;
  return url.substr(begin, end - begin);
}

struct Body {
  std::string* text;
  std::size_t cap;
  bool over = false;
};

std::size_t writeBody(char* data, std::size_t size, std::size_t count, void* user) {
  auto* body = static_cast<Body*>(user);
  std::size_t n = size * count;
  std::size_t room = body->cap - std::min(body->cap, body->text->size());
  if (n > room) {
    body->text->append(data, room);
    body->over = true;
    return 0;  // stops the transfer: CURLE_WRITE_ERROR
  }
  body->text->append(data, n);
  return n;
}

struct Headers {
  HttpResponse* response;
};

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

std::size_t readHeader(char* data, std::size_t size, std::size_t count, void* user) {
  auto* headers = static_cast<Headers*>(user);
  std::size_t n = size * count;
  std::string_view line(data, n);
  // A new status line (after a 100 Continue or a redirect) starts a new header block.
  if (line.rfind("HTTP/", 0) == 0) {
    headers->response->retry_after_seconds.reset();
    headers->response->content_type.clear();
    return n;
  }
  std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return n;
  std::string name = lower(trim(line.substr(0, colon)));
  std::string_view value = trim(line.substr(colon + 1));
  if (name == "retry-after")
    headers->response->retry_after_seconds = parseRetryAfter(value, static_cast<std::int64_t>(std::time(nullptr)));
  else if (name == "content-type")
    headers->response->content_type = std::string(value.substr(0, 200));
  return n;
}

TransportError classify(CURLcode code) {
  switch (code) {
    // checkBaseUrl allows only http and https, and redirects are not followed: what libcurl calls
    // an unsupported protocol after the request was sent is a reply that is no HTTP ("Received
    // HTTP/0.9 when not allowed": an SSH banner, a raw TCP service); see post().
    case CURLE_UNSUPPORTED_PROTOCOL:
    case CURLE_URL_MALFORMAT: return TransportError::BadUrl;
    case CURLE_WEIRD_SERVER_REPLY:
    case CURLE_BAD_CONTENT_ENCODING:
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM: return TransportError::NotHttp;
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_COULDNT_RESOLVE_PROXY: return TransportError::CouldNotResolve;
    case CURLE_COULDNT_CONNECT: return TransportError::ConnectionRefused;
    case CURLE_OPERATION_TIMEDOUT: return TransportError::Timeout;
    case CURLE_GOT_NOTHING:
    case CURLE_RECV_ERROR:
    case CURLE_SEND_ERROR:
    case CURLE_PARTIAL_FILE: return TransportError::ConnectionDropped;
    case CURLE_FILESIZE_EXCEEDED: return TransportError::TooLarge;
    case CURLE_SSL_CONNECT_ERROR:
    case CURLE_PEER_FAILED_VERIFICATION:
    case CURLE_SSL_CERTPROBLEM:
    case CURLE_SSL_CIPHER:
    case CURLE_SSL_CACERT_BADFILE: return TransportError::Tls;
    default: return TransportError::Other;
  }
}

// libcurl, loaded and initialised once per process; nullptr (and *why) when it cannot be loaded.
const CurlLibrary* globalInit(std::string* why = nullptr) {
  const CurlLibrary* curl = curlLibrary(why);
  static std::once_flag once;
  if (curl) std::call_once(once, [curl] { curl->global_init(CURL_GLOBAL_DEFAULT); });
  return curl;
}

}  // namespace

void initNetwork() { globalInit(); }

std::string_view transportErrorName(TransportError error) {
  for (const auto& [e, name] : kTransportNames)
    if (e == error) return name;
  return "other";
}

std::optional<TransportError> parseTransportError(std::string_view name) {
  for (const auto& [e, n] : kTransportNames)
    if (n == name) return e;
  return std::nullopt;
}

std::string checkBaseUrl(std::string_view url) {
  if (url.empty()) return "the URL is empty";
  for (unsigned char c : url)
    if (c <= 0x20 || c == 0x7F) return "the URL contains a space or a control character";
  std::size_t scheme_end = url.find("://");
  if (scheme_end == std::string_view::npos)
    return "it is not an absolute URL (expected http://HOST[:PORT]/PATH or https://...)";
  std::string scheme = lower(url.substr(0, scheme_end));
  if (scheme != "http" && scheme != "https")
    return "the scheme '" + scheme + "' is not http or https (the chat-completions API is HTTP)";
  std::string_view authority = authorityOf(url);
  std::size_t at = authority.rfind('@');
  std::string_view host = at == std::string_view::npos ? authority : authority.substr(at + 1);
  if (host.empty() || host.front() == ':') return "the URL names no host";
  std::string_view port;
  if (host.front() == '[') {  // an IPv6 address: [::1] or [::1]:PORT
    std::size_t close = host.find(']');
    if (close == std::string_view::npos) return "the IPv6 address has no closing ']' (write http://[::1]:8080/v1)";
    if (close == 1) return "the URL names no host (the brackets are empty)";
    std::string_view rest = host.substr(close + 1);
    if (!rest.empty() && rest.front() != ':') return "after the IPv6 address ']' comes ':PORT' or the path";
    if (!rest.empty()) port = rest.substr(1);  // empty: the scheme's port (RFC 3986)
  } else if (std::size_t colon = host.find(':'); colon != std::string_view::npos) {
    port = host.substr(colon + 1);  // empty: the scheme's port (RFC 3986)
  }
  if (!port.empty()) {
    if (port.size() > 5 || !std::all_of(port.begin(), port.end(), [](unsigned char c) { return std::isdigit(c); }))
      return "the port '" + std::string(port.substr(0, 20)) + "' is not a number from 1 to 65535";
    long number = std::strtol(std::string(port).c_str(), nullptr, 10);
    if (number < 1 || number > 65535) return "the port " + std::string(port) + " is not a number from 1 to 65535";
  }
  if (url.find('#') != std::string_view::npos) return "the URL has a fragment ('#'), which HTTP never sends";
  return "";
}

std::string redactUrl(std::string_view url) {
  std::size_t start = 0;
  std::string_view authority = authorityOf(url, &start);
  std::size_t at = authority.rfind('@');
  if (at == std::string_view::npos) return std::string(url);
  return std::string(url.substr(0, start)) + "[credentials]@" + std::string(url.substr(start + at + 1));
}

namespace {

// The host of an absolute URL, without user info, port and IPv6 brackets.
std::string_view hostOf(std::string_view url) {
  std::string_view authority = authorityOf(url);
  std::size_t at = authority.rfind('@');
  std::string_view host = at == std::string_view::npos ? authority : authority.substr(at + 1);
  if (!host.empty() && host.front() == '[') {
    std::size_t close = host.find(']');
    return host.substr(1, close == std::string_view::npos ? host.size() - 1 : close - 1);
  }
  if (std::size_t colon = host.rfind(':'); colon != std::string_view::npos) host = host.substr(0, colon);
  return host;
}

bool isLoopbackHost(std::string_view host) {
  std::string h = lower(host);
  if (h == "localhost") return true;
  // inet_pton reads only the four-part dotted decimal form (no 127.1, no octal, no hex).
  in_addr v4{};
  if (inet_pton(AF_INET, h.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, h.c_str(), &v6) != 1) return false;  // also a zone ("::1%lo") is no address
  if (IN6_IS_ADDR_LOOPBACK(&v6)) return true;
  return IN6_IS_ADDR_V4MAPPED(&v6) && v6.s6_addr[12] == 127;
}

}  // namespace

bool isLoopbackUrl(std::string_view url) { return isLoopbackHost(hostOf(url)); }

std::string plaintextKeyProblem(std::string_view url) {
  std::size_t scheme_end = url.find("://");
  if (scheme_end != std::string_view::npos && lower(url.substr(0, scheme_end)) == "https") return "";
  if (isLoopbackUrl(url)) return "";
  return "the URL is http://, not https://, and its host '" + std::string(hostOf(url).substr(0, 100)) +
         "' is not a loopback address, so the API key would cross the network unencrypted";
}

std::optional<double> parseRetryAfter(std::string_view value, std::int64_t now_unix_seconds) {
  value = trim(value);
  if (value.empty()) return std::nullopt;
  if (std::all_of(value.begin(), value.end(), [](unsigned char c) { return std::isdigit(c); })) {
    if (value.size() > 9) return 1e9;  // absurd, but a number: the caller's cap decides
    double seconds = 0;
    for (char c : value) seconds = seconds * 10 + (c - '0');
    return seconds;
  }
  // An HTTP-date: only a reply that came over libcurl carries one, so the library is loaded.
  const CurlLibrary* curl = globalInit();
  if (!curl) return std::nullopt;
  std::string date(value.substr(0, 100));
  time_t when = curl->getdate(date.c_str(), nullptr);
  if (when == -1) return std::nullopt;
  return std::max<double>(0, static_cast<double>(when - now_unix_seconds));
}

HttpResponse CurlTransport::post(const HttpRequest& request) {
  HttpResponse response;
  std::string unavailable;
  const CurlLibrary* lib = globalInit(&unavailable);
  if (!lib) {
    response.error = TransportError::Other;
    response.detail = "libcurl could not be loaded (" + unavailable + "); install the package libcurl4";
    return response;
  }
  if (std::string why = checkBaseUrl(request.url); !why.empty()) {
    response.error = TransportError::BadUrl;
    response.detail = why;
    return response;
  }
  if (!request.bearer.empty() && !request.allow_plaintext_key) {
    if (std::string why = plaintextKeyProblem(request.url); !why.empty()) {
      response.error = TransportError::KeyInClear;
      response.detail = why;
      return response;
    }
  }
  if (std::any_of(request.bearer.begin(), request.bearer.end(),
                  [](unsigned char c) { return c <= 0x20 || c == 0x7F; })) {
    response.error = TransportError::Other;
    response.detail = "the API key holds a space or a control character, so it was not sent";
    return response;
  }
  CURL* curl = lib->easy_init();
  if (!curl) {
    response.error = TransportError::Other;
    response.detail = "libcurl could not start a transfer";
    return response;
  }
  char error_buffer[CURL_ERROR_SIZE] = {0};
  Body body{&response.body, request.max_response_bytes};
  Headers headers{&response};
  curl_slist* header_list = nullptr;
  header_list = lib->slist_append(header_list, "Content-Type: application/json");
  header_list = lib->slist_append(header_list, "Accept: application/json");
  header_list = lib->slist_append(header_list, "Expect:");  // no 100-continue round trip
  std::string authorization;
  if (!request.bearer.empty()) {
    authorization = "Authorization: Bearer " + request.bearer;
    header_list = lib->slist_append(header_list, authorization.c_str());
  }
  auto millis = [](double seconds) { return static_cast<long>(std::max(1.0, std::ceil(seconds * 1000))); };
  lib->easy_setopt(curl, CURLOPT_URL, request.url.c_str());
  lib->easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
  lib->easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 0L);  // a redirect never carries the key elsewhere
  lib->easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  lib->easy_setopt(curl, CURLOPT_POST, 1L);
  lib->easy_setopt(curl, CURLOPT_POSTFIELDS, request.body.data());
  lib->easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(request.body.size()));
  lib->easy_setopt(curl, CURLOPT_HTTPHEADER, header_list);
  lib->easy_setopt(curl, CURLOPT_USERAGENT, "humanav");
  lib->easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, millis(request.connect_timeout_seconds));
  if (request.total_timeout_seconds > 0)
    lib->easy_setopt(curl, CURLOPT_TIMEOUT_MS, millis(request.total_timeout_seconds));
  lib->easy_setopt(curl, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(request.max_response_bytes));
  lib->easy_setopt(curl, CURLOPT_WRITEFUNCTION, writeBody);
  lib->easy_setopt(curl, CURLOPT_WRITEDATA, &body);
  lib->easy_setopt(curl, CURLOPT_HEADERFUNCTION, readHeader);
  lib->easy_setopt(curl, CURLOPT_HEADERDATA, &headers);
  lib->easy_setopt(curl, CURLOPT_ERRORBUFFER, error_buffer);
  if (isLoopbackUrl(request.url)) lib->easy_setopt(curl, CURLOPT_NOPROXY, "*");

  CURLcode code = lib->easy_perform(curl);
  long status = 0;
  lib->easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
  response.status = status;
  if (code != CURLE_OK) {
    response.error = body.over ? TransportError::TooLarge : classify(code);
    if (response.error == TransportError::Timeout && status == 0) {
      curl_off_t connected = 0;
      lib->easy_getinfo(curl, CURLINFO_CONNECT_TIME_T, &connected);
      if (connected <= 0) response.error = TransportError::ConnectTimeout;
    }
    response.detail = error_buffer[0] ? std::string(error_buffer) : std::string(lib->easy_strerror(code));
    while (!response.detail.empty() && response.detail.back() == '\n') response.detail.pop_back();
    // A reply that is not HTTP at all (HTTP/0.9 is refused by libcurl as a protocol it does not speak).
    if (response.error == TransportError::BadUrl && response.detail.find("HTTP/0.9") != std::string::npos)
      response.error = TransportError::NotHttp;
  }
  lib->slist_free_all(header_list);
  lib->easy_cleanup(curl);
  // The header string held the key; overwrite it before it is freed.
  std::fill(authorization.begin(), authorization.end(), '\0');
  return response;
}

}  // namespace humanav::llm
