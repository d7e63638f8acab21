#include "cli/LspText.h"

#include <algorithm>
#include <cctype>

namespace humanav::cli::lsp {

const Json& member(const Json& object, const char* name) {
  if (!object.is_object() || !object.contains(name)) throw ParamsError(std::string("missing '") + name + "'");
  return object[name];
}

std::string stringMember(const Json& object, const char* name) {
  const Json& value = member(object, name);
  if (!value.is_string()) throw ParamsError(std::string("'") + name + "' is not a string");
  return value.get<std::string>();
}

std::int64_t intMember(const Json& object, const char* name) {
  const Json& value = member(object, name);
  if (!value.is_number_integer()) throw ParamsError(std::string("'") + name + "' is not an integer");
  return value.get<std::int64_t>();
}

namespace {

// The bytes of the UTF-8 sequence that starts with `byte` (1 for a stray continuation byte).
std::size_t sequenceLength(unsigned char byte) {
  return byte < 0x80 ? 1 : byte >> 5 == 6 ? 2 : byte >> 4 == 14 ? 3 : byte >> 3 == 30 ? 4 : 1;
}

}  // namespace

LineIndex::LineIndex(const std::string& text) : text_(text) {
  starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts_.push_back(i + 1);
}

std::size_t LineIndex::line(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  return static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), offset) - starts_.begin());
}

Json LineIndex::position(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  std::size_t line = this->line(offset) - 1;
  std::size_t units = 0;
  for (std::size_t i = starts_[line]; i < offset;) {
    std::size_t length = sequenceLength(static_cast<unsigned char>(text_[i]));
    units += length == 4 ? 2 : 1;
    i += length;
  }
  return {{"line", line}, {"character", units}};
}

std::size_t LineIndex::offset(const Json& position) const {
  std::int64_t line = intMember(position, "line"), character = intMember(position, "character");
  if (line < 0 || character < 0) throw ParamsError("a negative position");
  if (static_cast<std::size_t>(line) >= starts_.size()) return text_.size();
  std::size_t at = starts_[static_cast<std::size_t>(line)];
  std::size_t end = static_cast<std::size_t>(line) + 1 < starts_.size()
                        ? starts_[static_cast<std::size_t>(line) + 1] - 1
                        : text_.size();
  std::int64_t units = 0;
  while (at < end && units < character) {
    std::size_t length = sequenceLength(static_cast<unsigned char>(text_[at]));
    units += length == 4 ? 2 : 1;
    at += length;
  }
  return std::min(at, end);
}

std::string uriToPath(const std::string& uri) {
  std::string path = uri.starts_with("file://") ? uri.substr(7) : uri;
  std::string decoded;
  auto hex = [](char c) {
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '%' && i + 2 < path.size() && hex(path[i + 1]) >= 0 && hex(path[i + 2]) >= 0) {
      decoded += static_cast<char>(hex(path[i + 1]) * 16 + hex(path[i + 2]));
      i += 2;
    } else {
      decoded += path[i];
    }
  }
  return decoded;
}

std::string pathToUri(const std::string& path) {
  std::string uri = "file://";
  for (char c : path) {
    auto byte = static_cast<unsigned char>(c);
    if (std::isalnum(byte) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      uri += c;
    } else {
      static constexpr char kHex[] = "0123456789ABCDEF";
      uri += '%';
      uri += kHex[byte >> 4];
      uri += kHex[byte & 15];
    }
  }
  return uri;
}

std::string oneLine(std::string_view text, std::size_t limit) {
  std::string line;
  bool space = false;
  for (char c : text) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !line.empty();
      continue;
    }
    if (space) line += ' ';
    space = false;
    line += c;
    if (line.size() >= limit) {
      line += "...";
      break;
    }
  }
  return line;
}

bool spelledIn(const SourceManager& sources, const SourceRange& range, FileId file, std::size_t& begin,
               std::size_t& end) {
  if (!range.valid()) return false;
  SourceRange spelled = sources.spelling(range);
  if (spelled.file != file) return false;
  begin = spelled.begin;
  end = std::max(spelled.begin, spelled.end);
  return true;
}

}  // namespace humanav::cli::lsp
