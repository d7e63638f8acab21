#include "cli/OutputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace humanav::cli {
namespace {

std::string writeError(const std::string& path, int error) {
  return "cannot write '" + path + "': " + std::strerror(error);
}

// The file a write to `path` lands in: symlinks followed (a dangling one: its target path).
std::string resolveTarget(const std::string& path) {
  std::string current = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current;
    char buffer[PATH_MAX];
    ssize_t length = ::readlink(current.c_str(), buffer, sizeof buffer - 1);
    if (length < 0) return current;
    std::string target(buffer, static_cast<std::size_t>(length));
    if (target.empty() || target[0] != '/') {
      std::size_t slash = current.rfind('/');
      if (slash != std::string::npos) target = current.substr(0, slash + 1) + target;
    }
    current = target;
  }
  return current;
}

std::string directoryOf(const std::string& path) {
  std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    ssize_t wrote = ::write(fd, text.data() + done, text.size() - done);
    if (wrote < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(wrote);
  }
  return true;
}

}  // namespace

namespace {

// The same file: one inode when both exist, else the same path once links and dots are resolved.
bool sameFile(const std::string& a, const std::string& b) {
  struct stat a_info {};
  struct stat b_info {};
  bool a_exists = ::stat(a.c_str(), &a_info) == 0;
  bool b_exists = ::stat(b.c_str(), &b_info) == 0;
  if (a_exists && b_exists) return a_info.st_dev == b_info.st_dev && a_info.st_ino == b_info.st_ino;
  if (a_exists != b_exists) return false;
  std::error_code ec;
  auto canonical_a = std::filesystem::weakly_canonical(resolveTarget(a), ec);
  if (ec) return false;
  auto canonical_b = std::filesystem::weakly_canonical(resolveTarget(b), ec);
  return !ec && canonical_a == canonical_b;
}

// `path` (which need not exist) lies below the directory `dir`.
bool insideDirectory(const std::string& path, const std::string& dir) {
  std::error_code ec;
  auto canonical_dir = std::filesystem::canonical(dir, ec);
  if (ec) return false;
  auto canonical_path = std::filesystem::weakly_canonical(resolveTarget(path), ec);
  if (ec) return false;
  auto [dir_end, path_at] =
      std::mismatch(canonical_dir.begin(), canonical_dir.end(), canonical_path.begin(), canonical_path.end());
  return dir_end == canonical_dir.end() && path_at != canonical_path.end();
}

// An output that is written into as it is (standard output, a device, a pipe) replaces nothing.
bool replacesAFile(const std::string& path) {
  if (path.empty() || path == "-") return false;
  struct stat info {};
  return ::stat(path.c_str(), &info) != 0 || S_ISREG(info.st_mode) || S_ISDIR(info.st_mode);
}

}  // namespace

std::optional<std::string> clobberProblem(const ArgParser& args, std::initializer_list<std::string_view> outputs,
                                          std::initializer_list<std::string_view> inputs, bool positionals_are_files) {
  struct Named {
    std::string flag;
    std::string path;
  };
  std::vector<Named> written;
  for (std::string_view flag : outputs)
    for (const auto& path : args.values(flag))
      if (replacesAFile(path)) written.push_back({std::string(flag), path});
  std::vector<Named> read;
  for (std::string_view flag : inputs)
    for (const auto& path : args.values(flag))
      if (!path.empty() && path != "-") read.push_back({std::string(flag), path});
  if (positionals_are_files)
    for (const auto& path : args.positional())
      if (path != "-") read.push_back({"the input", path});
  for (std::size_t i = 0; i < written.size(); ++i) {
    const Named& out = written[i];
    for (std::size_t j = i + 1; j < written.size(); ++j)
      if (sameFile(out.path, written[j].path))
        return out.flag + " and " + written[j].flag + " name the same file '" + out.path +
               "'; one would overwrite the other: write them to two files";
    for (const Named& in : read) {
      struct stat info {};
      bool directory = ::stat(in.path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
      std::string what = in.flag == "the input" ? "the input '" + in.path + "'" : in.flag + " '" + in.path + "'";
      if (directory && insideDirectory(out.path, in.path))
        return out.flag + " '" + out.path + "' lies inside " + what +
               ", which this command reads; write it outside that directory";
      if (!directory && sameFile(out.path, in.path))
        return out.flag + " '" + out.path + "' is " + what + " (the same file" +
               (out.path == in.path ? "" : ", through a link") + "), which this command reads; write to another file";
    }
  }
  return std::nullopt;
}

std::optional<std::string> writeFileAtomically(const std::string& path, const std::string& text) {
  std::string target = resolveTarget(path);
  struct stat old_info {};
  bool exists = ::stat(target.c_str(), &old_info) == 0;
  if (exists && S_ISDIR(old_info.st_mode)) return "cannot write '" + path + "': it is a directory";
  if (exists && !S_ISREG(old_info.st_mode)) {
    // A device or a pipe (-o /dev/null, -o /dev/stderr) cannot be replaced: write into it.
    int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return writeError(path, errno);
    bool wrote = writeAll(fd, text);
    int error = errno;
    if (::close(fd) != 0 && wrote) {
      wrote = false;
      error = errno;
    }
    return wrote ? std::nullopt : std::optional<std::string>(writeError(path, error));
  }
  std::string temp_name = directoryOf(target) + "/.humanav-XXXXXX";
  int fd = ::mkstemp(temp_name.data());
  if (fd < 0) return "cannot write '" + path + "' (no temporary file next to it): " + std::strerror(errno);
  auto fail = [&](int error) {
    ::close(fd);
    ::unlink(temp_name.c_str());
    return writeError(path, error);
  };
  // The new file gets the old one's permissions, or the usual ones for a new file.
  mode_t mode = 0666;
  if (exists) {
    mode = old_info.st_mode & 07777;
  } else {
    mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  if (::fchmod(fd, mode) != 0) return fail(errno);
  if (!writeAll(fd, text)) return fail(errno);
  if (::fsync(fd) != 0) return fail(errno);
  if (::close(fd) != 0) {
    int error = errno;
    ::unlink(temp_name.c_str());
    return writeError(path, error);
  }
  if (::rename(temp_name.c_str(), target.c_str()) != 0) {
    int error = errno;
    ::unlink(temp_name.c_str());
    return writeError(path, error);
  }
  // Make the rename itself durable.
  int dir = ::open(directoryOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return std::nullopt;
}

}  // namespace humanav::cli
