// A scripted HTTP server on 127.0.0.1 for the client tests: real sockets, a port the kernel picks,
// one handler per connection in order (the last one answers every further connection). Nothing
// here reaches beyond the loopback. Replies it sends are written for the tests.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace humanav::llm::testing {

struct ReceivedRequest {
  std::string head;  // request line and headers
  std::string body;
  bool hasHeader(const std::string& text) const { return head.find(text) != std::string::npos; }
};

class Connection {
 public:
  Connection(int fd, const std::atomic<bool>& stopping) : fd_(fd), stopping_(stopping) {}
  // Writes everything; false when the peer went away (or the server stops).
  bool send(std::string_view bytes) {
    while (!bytes.empty()) {
      if (stopping_) return false;
      ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
      if (n <= 0) return false;
      bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
  }
  bool respond(int status, std::string_view body, const std::string& extra_headers = "",
               const std::string& content_type = "application/json") {
    std::string head = "HTTP/1.1 " + std::to_string(status) + " Test\r\nContent-Type: " + content_type +
                       "\r\nContent-Length: " + std::to_string(body.size()) + "\r\nConnection: close\r\n" +
                       extra_headers + "\r\n";
    return send(head) && send(body);
  }
  // Sleeps in small steps so that the server can stop.
  void wait(double seconds) {
    auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!stopping_ && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  int fd() const { return fd_; }

 private:
  int fd_;
  const std::atomic<bool>& stopping_;
};

using Handler = std::function<void(Connection&, const ReceivedRequest&)>;

// The JSON of a chat completion whose message content is `content`.
inline std::string completion(const std::string& content, const std::string& finish_reason = "stop") {
  nlohmann::json j;
  j["id"] = "written-for-tests";
  j["object"] = "chat.completion";
  j["model"] = "test-model";
  j["choices"] = nlohmann::json::array(
      {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}, {"finish_reason", finish_reason}}});
  return j.dump();
}

inline Handler reply(int status, std::string body, std::string extra_headers = "") {
  return [status, body = std::move(body), extra_headers = std::move(extra_headers)](
             Connection& c, const ReceivedRequest&) { c.respond(status, body, extra_headers); };
}

class TestServer {
 public:
  explicit TestServer(std::vector<Handler> script) : script_(std::move(script)) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;  // the kernel picks a free port
    if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listen_fd_, 16) != 0)
      throw std::system_error(errno, std::generic_category(), "TestServer: cannot listen on 127.0.0.1");
    socklen_t length = sizeof address;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this] { serve(); });
  }
  ~TestServer() {
    stopping_ = true;
    thread_.join();
    ::close(listen_fd_);
  }
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  int port() const { return port_; }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  std::vector<ReceivedRequest> requests() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_;
  }
  std::size_t connections() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_.size();
  }

 private:
  static bool readRequest(int fd, ReceivedRequest& request, const std::atomic<bool>& stopping) {
    std::string data;
    char chunk[65536];
    std::size_t header_end = std::string::npos;
    std::size_t length = 0;
    while (!stopping) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
      if (n <= 0) return false;
      data.append(chunk, static_cast<std::size_t>(n));
      if (header_end == std::string::npos) {
        header_end = data.find("\r\n\r\n");
        if (header_end == std::string::npos) continue;
        std::string head = data.substr(0, header_end);
        std::string lower = head;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        std::size_t at = lower.find("content-length:");
        if (at != std::string::npos) length = std::stoul(head.substr(at + 15));
        request.head = head;
      }
      if (data.size() >= header_end + 4 + length) {
        request.body = data.substr(header_end + 4, length);
        return true;
      }
    }
    return false;
  }

  void serve() {
    std::size_t index = 0;
    while (!stopping_) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) continue;
      ReceivedRequest request;
      if (readRequest(fd, request, stopping_)) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          requests_.push_back(request);
        }
        Connection connection(fd, stopping_);
        const Handler& handler = script_[std::min(index, script_.size() - 1)];
        ++index;
        handler(connection, request);
      }
      ::shutdown(fd, SHUT_RDWR);
      ::close(fd);
    }
  }

  std::vector<Handler> script_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  std::vector<ReceivedRequest> requests_;
};

// A port on 127.0.0.1 where nothing listens (bound, then closed: the kernel does not hand it out
// again at once).
inline int closedPort() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0)
    throw std::system_error(errno, std::generic_category(), "closedPort: cannot bind on 127.0.0.1");
  socklen_t length = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

}  // namespace humanav::llm::testing
