// Source buffers, locations and the mapping of extracted code back to where it came from.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace humanav {

using FileId = std::uint32_t;
inline constexpr FileId kInvalidFile = 0;

// Where a buffer came from; carried by every IR node through its range.
enum class Origin : std::uint8_t { User, LlmReply, KnowledgeBase, Scenario, Synthesised };
std::string_view originName(Origin origin);

// A half-open byte range [begin, end) inside one buffer. Line and column are computed on demand.
struct SourceRange {
  FileId file = kInvalidFile;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  bool valid() const { return file != kInvalidFile; }
  static SourceRange join(const SourceRange& a, const SourceRange& b);
};

// A position as a person reads it: file name, 1-based line and 1-based column. Columns count
// Unicode code points (UTF-8; a byte that is not valid UTF-8 counts as one), so the caret after
// `é` is where an editor puts it; a byte-order mark at the start of a file is not counted. Lines end
// at LF, CRLF or a lone CR. (clingo counts bytes and breaks lines only at LF.) docs/cli.md says so.
struct PresumedLocation {
  std::string_view file;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  bool valid() const { return line != 0; }
};

// One slice of an extracted buffer that was copied verbatim from its parent buffer.
struct Segment {
  std::uint32_t offset = 0;         // in the extracted buffer
  std::uint32_t parent_offset = 0;  // in the parent buffer
  std::uint32_t length = 0;
};

struct Buffer {
  std::string name;
  std::string text;
  Origin origin = Origin::User;
  FileId parent = kInvalidFile;            // set for code cut out of another buffer (an LLM reply)
  std::vector<Segment> segments;           // how offsets map into the parent
  std::vector<std::uint32_t> line_starts;  // computed lazily
};

inline constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
// Bytes of the UTF-8 sequence starting at `at` (1 for ASCII and for a byte that starts no valid one).
std::uint32_t utf8SequenceLength(std::string_view text, std::size_t at);
// Code points in `text` (columns, as above).
std::uint32_t codePointColumns(std::string_view text);

// Owns every buffer. Diagnostics on extracted code are reported at the parent's line:column.
class SourceManager {
 public:
  SourceManager();
  FileId addBuffer(std::string name, std::string text, Origin origin = Origin::User);
  FileId addExtracted(FileId parent, std::string name, std::string text, std::vector<Segment> segments);

  const Buffer& buffer(FileId id) const;
  std::string_view text(FileId id) const { return buffer(id).text; }
  std::string_view text(const SourceRange& range) const;
  std::size_t size() const { return buffers_.size() - 1; }

  // Resolves a location, following extracted buffers back to the outermost parent.
  PresumedLocation presumed(FileId file, std::uint32_t offset) const;
  PresumedLocation presumedBegin(const SourceRange& range) const { return presumed(range.file, range.begin); }
  PresumedLocation presumedEnd(const SourceRange& range) const;
  // The range in the outermost buffer (used to print the caret line of the original reply).
  SourceRange spelling(const SourceRange& range) const;
  // The text of a line, without its line break (and without a byte-order mark on line 1).
  std::string_view lineText(FileId file, std::uint32_t line) const;
  // 1-based line number of an offset inside the buffer itself (no parent mapping).
  std::uint32_t lineOf(FileId file, std::uint32_t offset) const;
  std::uint32_t lineStart(FileId file, std::uint32_t line) const;

 private:
  const std::vector<std::uint32_t>& lineStarts(FileId file) const;
  std::vector<std::unique_ptr<Buffer>> buffers_;
};

}  // namespace humanav
