// What every part of `humanav lsp` (cli/LspServer.h) shares about the protocol's text: params
// read as hostile JSON (ParamsError becomes InvalidParams), positions in UTF-16 code units, and
// file URIs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Source.h"

namespace humanav::cli::lsp {

using Json = nlohmann::json;

// A request whose params are not what the method needs: answered with InvalidParams.
struct ParamsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const Json& member(const Json& object, const char* name);
std::string stringMember(const Json& object, const char* name);
std::int64_t intMember(const Json& object, const char* name);

// Line starts of a text, and conversions between byte offsets and LSP positions (UTF-16 units).
// Keeps a reference to the text: it must outlive the index.
class LineIndex {
 public:
  explicit LineIndex(const std::string& text);
  Json position(std::size_t offset) const;
  Json range(std::size_t begin, std::size_t end) const { return {{"start", position(begin)}, {"end", position(end)}}; }
  // The byte offset of an LSP position (clamped to its line; a line past the end is the text's end).
  std::size_t offset(const Json& position) const;
  // The 1-based line of a byte offset.
  std::size_t line(std::size_t offset) const;

 private:
  const std::string& text_;
  std::vector<std::size_t> starts_;
};

std::string uriToPath(const std::string& uri);
std::string pathToUri(const std::string& path);

// The byte offsets [begin, end) in `file` where `range` is spelled (through the source map); false
// when the range is invalid or spelled in another file.
bool spelledIn(const SourceManager& sources, const SourceRange& range, FileId file, std::size_t& begin,
               std::size_t& end);

// `text` on one line (runs of white space as one space), cut after `limit` bytes with "...".
std::string oneLine(std::string_view text, std::size_t limit);

}  // namespace humanav::cli::lsp
