#include "ir/Source.h"

#include <algorithm>
#include <stdexcept>

namespace humanav {

std::string_view originName(Origin origin) {
  switch (origin) {
    case Origin::User: return "user";
    case Origin::LlmReply: return "llm-reply";
    case Origin::KnowledgeBase: return "knowledge-base";
    case Origin::Scenario: return "scenario";
    case Origin::Synthesised: return "synthesised";
  }
  return "unknown";
}

SourceRange SourceRange::join(const SourceRange& a, const SourceRange& b) {
  if (!a.valid()) return b;
  if (!b.valid() || a.file != b.file) return a;
  return {a.file, std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

SourceManager::SourceManager() { buffers_.push_back(std::make_unique<Buffer>()); }  // id 0 = invalid

FileId SourceManager::addBuffer(std::string name, std::string text, Origin origin) {
  auto buffer = std::make_unique<Buffer>();
  buffer->name = std::move(name);
  buffer->text = std::move(text);
  buffer->origin = origin;
  buffers_.push_back(std::move(buffer));
  return static_cast<FileId>(buffers_.size() - 1);
}

FileId SourceManager::addExtracted(FileId parent, std::string name, std::string text, std::vector<Segment> segments) {
  FileId id = addBuffer(std::move(name), std::move(text), buffer(parent).origin);
  buffers_[id]->parent = parent;
  buffers_[id]->segments = std::move(segments);
  return id;
}

const Buffer& SourceManager::buffer(FileId id) const {
  if (id >= buffers_.size()) throw std::out_of_range("SourceManager: invalid FileId");
  return *buffers_[id];
}

std::string_view SourceManager::text(const SourceRange& range) const {
  if (!range.valid()) return {};
  std::string_view all = buffer(range.file).text;
  std::uint32_t begin = std::min<std::uint32_t>(range.begin, all.size());
  std::uint32_t end = std::clamp<std::uint32_t>(range.end, begin, all.size());
  return all.substr(begin, end - begin);
}

const std::vector<std::uint32_t>& SourceManager::lineStarts(FileId file) const {
  Buffer& b = *buffers_.at(file);
  if (b.line_starts.empty()) {
    b.line_starts.push_back(0);
    // A line ends at LF, CRLF or a lone CR (old Mac files; also what a terminal does with it).
    for (std::uint32_t i = 0; i < b.text.size(); ++i) {
      char c = b.text[i];
      if (c == '\n' || (c == '\r' && (i + 1 == b.text.size() || b.text[i + 1] != '\n'))) b.line_starts.push_back(i + 1);
    }
  }
  return b.line_starts;
}

std::uint32_t SourceManager::lineOf(FileId file, std::uint32_t offset) const {
  const auto& starts = lineStarts(file);
  auto it = std::upper_bound(starts.begin(), starts.end(), offset);
  return static_cast<std::uint32_t>(it - starts.begin());
}

std::uint32_t SourceManager::lineStart(FileId file, std::uint32_t line) const {
  const auto& starts = lineStarts(file);
  if (line == 0 || line > starts.size()) return static_cast<std::uint32_t>(buffer(file).text.size());
  return starts[line - 1];
}

// Maps an offset of an extracted buffer to its parent, through the segment that holds it. An
// offset between segments (a newline the extractor inserted) maps to the end of the previous one.
static std::uint32_t toParentOffset(const Buffer& b, std::uint32_t offset) {
  const Segment* best = nullptr;
  for (const Segment& s : b.segments) {
    if (s.offset <= offset)
      best = &s;
    else
      break;
  }
  if (!best) return b.segments.empty() ? 0 : b.segments.front().parent_offset;
  std::uint32_t delta = std::min(offset - best->offset, best->length);
  return best->parent_offset + delta;
}

PresumedLocation SourceManager::presumed(FileId file, std::uint32_t offset) const {
  if (file == kInvalidFile || file >= buffers_.size()) return {};
  while (buffer(file).parent != kInvalidFile) {
    offset = toParentOffset(buffer(file), offset);
    file = buffer(file).parent;
  }
  const Buffer& b = buffer(file);
  offset = std::min<std::uint32_t>(offset, b.text.size());
  std::uint32_t line = lineOf(file, offset);
  std::uint32_t start = lineStart(file, line);
  // A byte-order mark is not a column.
  if (line == 1 && std::string_view(b.text).starts_with(kByteOrderMark)) start = std::min<std::uint32_t>(3, offset);
  return {b.name, line, codePointColumns(std::string_view(b.text).substr(start, offset - start)) + 1};
}

std::uint32_t utf8SequenceLength(std::string_view text, std::size_t at) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  unsigned char lead = byte(at);
  std::size_t length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xe ? 3 : (lead >> 3) == 0x1e ? 4 : 0;
  if (length <= 1 || at + length > text.size()) return 1;
  for (std::size_t i = 1; i < length; ++i)
    if ((byte(at + i) & 0xc0) != 0x80) return 1;
  return static_cast<std::uint32_t>(length);
}

std::uint32_t codePointColumns(std::string_view text) {
  std::uint32_t columns = 0;
  for (std::size_t i = 0; i < text.size(); i += utf8SequenceLength(text, i)) ++columns;
  return columns;
}

PresumedLocation SourceManager::presumedEnd(const SourceRange& range) const {
  // The end is exclusive: the last character is at end-1.
  std::uint32_t last = range.end > range.begin ? range.end - 1 : range.begin;
  return presumed(range.file, last);
}

SourceRange SourceManager::spelling(const SourceRange& range) const {
  SourceRange r = range;
  while (r.valid() && buffer(r.file).parent != kInvalidFile) {
    const Buffer& b = buffer(r.file);
    r = {b.parent, toParentOffset(b, r.begin), toParentOffset(b, r.end)};
  }
  return r;
}

std::string_view SourceManager::lineText(FileId file, std::uint32_t line) const {
  std::string_view all = buffer(file).text;
  std::uint32_t begin = lineStart(file, line);
  if (begin >= all.size()) return {};
  if (line == 1 && all.starts_with(kByteOrderMark)) begin = 3;
  // The next line's start bounds this one (a scan here would be quadratic on a 50 MB line).
  std::size_t end = lineStart(file, line + 1);
  while (end > begin && (all[end - 1] == '\n' || all[end - 1] == '\r')) --end;
  return all.substr(begin, end - begin);
}

}  // namespace humanav
