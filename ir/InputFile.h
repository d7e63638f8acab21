// Reading untrusted input files: only regular files (a directory, a FIFO, a device or a socket is
// refused before a byte is read, so /dev/zero cannot fill memory and a FIFO without a writer cannot
// hang), and never more than a size limit (read in chunks; the read stops at the limit, it does
// not read everything first). Standard input is read the same way, up to the same limit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace humanav {

// The default input-size limit (per file), 64 MiB; the CLI's --max-input-size changes it.
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{64} << 20;
// The limit that readInputFile and readInputStream apply when given none (set once by the CLI).
std::size_t defaultMaxInputBytes();
void setDefaultMaxInputBytes(std::size_t bytes);

enum class ReadStatus : std::uint8_t { Ok, IoError, TooLarge };

struct ReadResult {
  ReadStatus status = ReadStatus::Ok;
  std::string text;     // the content (Ok only)
  std::string message;  // what went wrong, e.g. "'x' is a directory, not a file"
  bool ok() const { return status == ReadStatus::Ok; }
};

// Reads PATH (not '-'). `what` names the file in messages ("the scenario"); max_bytes 0 = the default.
ReadResult readInputFile(const std::string& path, std::string_view what = {}, std::size_t max_bytes = 0);
// Reads a stream to its end, up to the limit.
ReadResult readInputStream(std::istream& in, std::string_view name, std::size_t max_bytes = 0);

// "64 MiB", "1.5 KiB", "100 bytes".
std::string formatBytes(std::size_t bytes);
// "64M", "1G", "4096", "512k" (binary multiples); false when not a positive size.
bool parseByteSize(std::string_view text, std::size_t& bytes);

}  // namespace humanav
