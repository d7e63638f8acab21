#include "ir/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <istream>

namespace humanav {
namespace {

std::atomic<std::size_t> g_max_input_bytes{kDefaultMaxInputBytes};
constexpr std::size_t kChunk = std::size_t{64} * 1024;

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }
std::string subject(std::string_view what, std::string_view name) {
  return what.empty() ? quoted(name) : std::string(what) + " " + quoted(name);
}

ReadResult failure(ReadStatus status, std::string message) {
  ReadResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

ReadResult tooLarge(std::string_view what, std::string_view name, std::size_t limit) {
  return failure(ReadStatus::TooLarge, subject(what, name) + " is larger than the input-size limit of " +
                                           formatBytes(limit) + " (raise it with --max-input-size)");
}

std::string_view kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO or pipe (read it through standard input, '-')";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::size_t defaultMaxInputBytes() { return g_max_input_bytes.load(); }
void setDefaultMaxInputBytes(std::size_t bytes) { g_max_input_bytes.store(bytes ? bytes : kDefaultMaxInputBytes); }

ReadResult readInputFile(const std::string& path, std::string_view what, std::size_t max_bytes) {
  if (max_bytes == 0) max_bytes = defaultMaxInputBytes();
  // O_NONBLOCK: opening a FIFO without a writer must not block; it is refused below anyway.
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0)
    return failure(ReadStatus::IoError, "cannot read " + subject(what, path) + ": " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0)
    return failure(ReadStatus::IoError, "cannot read " + subject(what, path) + ": " + std::strerror(errno));
  if (!S_ISREG(info.st_mode))
    return failure(ReadStatus::IoError,
                   "cannot read " + subject(what, path) + ": it is " + std::string(kindOf(info.st_mode)));
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) return tooLarge(what, path, max_bytes);
  // Back to blocking reads (a regular file ignores the flag, but be explicit).
  int flags = ::fcntl(fd.get(), F_GETFL);
  if (flags >= 0) ::fcntl(fd.get(), F_SETFL, flags & ~O_NONBLOCK);

  ReadResult result;
  result.text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[kChunk];
  while (true) {
    ssize_t got = ::read(fd.get(), buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      return failure(ReadStatus::IoError, "cannot read " + subject(what, path) + ": " + std::strerror(errno));
    }
    if (got == 0) break;
    // The file may grow while it is read: stop at the limit, not at its end.
    if (result.text.size() + static_cast<std::size_t>(got) > max_bytes) return tooLarge(what, path, max_bytes);
    result.text.append(buffer, static_cast<std::size_t>(got));
  }
  return result;
}

ReadResult readInputStream(std::istream& in, std::string_view name, std::size_t max_bytes) {
  if (max_bytes == 0) max_bytes = defaultMaxInputBytes();
  ReadResult result;
  char buffer[kChunk];
  while (in) {
    in.read(buffer, sizeof buffer);
    std::size_t got = static_cast<std::size_t>(in.gcount());
    if (result.text.size() + got > max_bytes) return tooLarge("", name, max_bytes);
    result.text.append(buffer, got);
  }
  if (in.bad()) return failure(ReadStatus::IoError, "cannot read " + quoted(name) + ": " + std::strerror(errno));
  return result;
}

std::string formatBytes(std::size_t bytes) {
  constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB"};
  if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  double value = static_cast<double>(bytes);
  int unit = -1;
  while (value >= 1024 && unit < 3) {
    value /= 1024;
    ++unit;
  }
  char text[32];
  if (value == static_cast<double>(static_cast<std::size_t>(value)))
    std::snprintf(text, sizeof text, "%zu %s", static_cast<std::size_t>(value), kUnits[unit]);
  else
    std::snprintf(text, sizeof text, "%.1f %s", value, kUnits[unit]);
  return text;
}

bool parseByteSize(std::string_view text, std::size_t& bytes) {
  if (text.empty()) return false;
  std::size_t value = 0;
  std::size_t i = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
    if (value > (SIZE_MAX - 9) / 10) return false;
    value = value * 10 + static_cast<std::size_t>(text[i] - '0');
  }
  if (i == 0) return false;
  int shift = 0;
  if (i < text.size()) {
    switch (text[i]) {
      case 'k':
      case 'K': shift = 10; break;
      case 'm':
      case 'M': shift = 20; break;
      case 'g':
      case 'G': shift = 30; break;
      default: return false;
    }
    ++i;
    if (i < text.size() && (text[i] == 'i' || text[i] == 'I')) ++i;
    if (i < text.size() && (text[i] == 'b' || text[i] == 'B')) ++i;
    if (i != text.size()) return false;
  }
  if (value == 0 || value > (SIZE_MAX >> shift)) return false;
  bytes = value << shift;
  return true;
}

}  // namespace humanav
