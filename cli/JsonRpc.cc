#include "cli/JsonRpc.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <optional>
#include <string_view>

namespace humanav::cli {

namespace {
constexpr std::size_t kMaxHeaderBlock = 8192;
constexpr std::size_t kReadChunk = 1 << 16;

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}
}  // namespace

MessageReader::MessageReader(int fd, std::size_t max_body) : fd_(fd), max_body_(max_body) {}

bool MessageReader::fill() {
  if (at_ > 0 && at_ == buffer_.size()) {
    buffer_.clear();
    at_ = 0;
  }
  char chunk[kReadChunk];
  for (;;) {
    ssize_t got = ::read(fd_, chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    buffer_.append(chunk, static_cast<std::size_t>(got));
    return true;
  }
}

bool MessageReader::pending(int wait_ms) {
  if (at_ < buffer_.size()) return true;
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, wait_ms) > 0;
}

ReadStatus MessageReader::read(std::string& body, std::string& error) {
  // The header block: up to the first empty line.
  std::size_t end;
  for (;;) {
    std::string_view rest(buffer_.data() + at_, buffer_.size() - at_);
    end = rest.find("\r\n\r\n");
    if (end != std::string_view::npos) break;
    if (rest.size() > kMaxHeaderBlock) {
      error = "a header block longer than " + std::to_string(kMaxHeaderBlock) + " bytes";
      return ReadStatus::Malformed;
    }
    bool empty = rest.empty();
    if (!fill()) {
      if (empty) return ReadStatus::End;
      error = "the input ended inside a header block";
      return ReadStatus::Truncated;
    }
  }
  std::string_view headers(buffer_.data() + at_, end);
  std::optional<std::size_t> length;
  while (!headers.empty()) {
    std::size_t line_end = headers.find("\r\n");
    std::string_view line = headers.substr(0, line_end);
    headers = line_end == std::string_view::npos ? std::string_view() : headers.substr(line_end + 2);
    std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) {
      error = "a header line without ':'";
      return ReadStatus::Malformed;
    }
    if (!equalsIgnoringCase(trim(line.substr(0, colon)), "Content-Length")) continue;  // Content-Type is ignored
    std::string_view value = trim(line.substr(colon + 1));
    std::size_t parsed = 0;
    auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), parsed);
    if (ec != std::errc() || ptr != value.data() + value.size() || value.empty()) {
      error = "Content-Length is not a number: '" + std::string(value.substr(0, 40)) + "'";
      return ReadStatus::Malformed;
    }
    length = parsed;
  }
  if (!length) {
    error = "a header block without Content-Length";
    return ReadStatus::Malformed;
  }
  if (*length > max_body_) {
    error =
        "Content-Length " + std::to_string(*length) + " is over the limit of " + std::to_string(max_body_) + " bytes";
    return ReadStatus::Malformed;
  }
  std::size_t body_start = at_ + end + 4;
  while (buffer_.size() - body_start < *length) {
    if (!fill()) {
      error = "the input ended after " + std::to_string(buffer_.size() - body_start) + " of the " +
              std::to_string(*length) + " bytes that Content-Length announced";
      return ReadStatus::Truncated;
    }
  }
  body.assign(buffer_, body_start, *length);
  at_ = body_start + *length;
  if (at_ == buffer_.size()) {
    buffer_.clear();
    at_ = 0;
  } else if (at_ > (std::size_t{1} << 20)) {
    buffer_.erase(0, at_);
    at_ = 0;
  }
  return ReadStatus::Message;
}

bool MessageWriter::write(const nlohmann::json& message) {
  if (failed_) return false;
  std::string body = message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  const char* at = out.data();
  std::size_t left = out.size();
  while (left > 0) {
    ssize_t wrote = ::write(fd_, at, left);
    if (wrote < 0) {
      if (errno == EINTR) continue;
      failed_ = true;
      return false;
    }
    at += wrote;
    left -= static_cast<std::size_t>(wrote);
  }
  return true;
}

}  // namespace humanav::cli
