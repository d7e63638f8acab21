// JSON-RPC 2.0 over a byte stream with the Language Server Protocol's framing: each message is a
// header block ("Content-Length: N", CR LF separated, an empty line) and N bytes of JSON. The
// reader never trusts the peer: header lines, the header block and the body have size limits, a
// stream that ends inside a message is reported as such, and nothing is allocated before the
// body's bytes have arrived.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace humanav::cli {

enum class ReadStatus : std::uint8_t {
  Message,    // `body` holds one message's bytes (not yet parsed as JSON)
  End,        // the stream ended between messages: the client is gone
  Truncated,  // the stream ended inside a header block or a body
  Malformed,  // a header block without a usable Content-Length, or over a limit: the stream cannot be resynchronised
};

class MessageReader {
 public:
  // Reads from file descriptor `fd`. `max_body` bounds Content-Length.
  explicit MessageReader(int fd, std::size_t max_body);
  ReadStatus read(std::string& body, std::string& error);
  // Whether a message (or part of one) can be read without waiting (the debounce asks this).
  bool pending(int wait_ms = 0);

 private:
  bool fill();  // false at the end of the stream or on a read error
  int fd_;
  std::size_t max_body_;
  std::string buffer_;
  std::size_t at_ = 0;
};

class MessageWriter {
 public:
  explicit MessageWriter(int fd) : fd_(fd) {}
  // False when the client no longer reads (EPIPE) or another write error: the server ends.
  bool write(const nlohmann::json& message);
  bool failed() const { return failed_; }

 private:
  int fd_;
  bool failed_ = false;
};

// JSON-RPC error codes used by the server.
inline constexpr int kParseError = -32700;
inline constexpr int kInvalidRequest = -32600;
inline constexpr int kMethodNotFound = -32601;
inline constexpr int kInvalidParams = -32602;
inline constexpr int kInternalError = -32603;
inline constexpr int kServerNotInitialized = -32002;
inline constexpr int kRequestFailed = -32803;

}  // namespace humanav::cli
