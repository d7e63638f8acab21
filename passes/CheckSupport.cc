#include "passes/CheckSupport.h"

#include <fmt/format.h>

#include "ir/Sort.h"

namespace humanav::passes {

SourceRange predicateNameRange(const SourceManager& sources, SourceRange atom, Symbol name) {
  if (!atom.valid()) return atom;
  std::string_view text = sources.text(atom);
  std::size_t at = text.find(name.str());
  if (at == std::string_view::npos) return atom;
  SourceRange r = atom;
  r.begin = atom.begin + static_cast<std::uint32_t>(at);
  r.end = r.begin + static_cast<std::uint32_t>(name.str().size());
  return r;
}

std::string where(const SourceManager& sources, SourceRange range) {
  if (!range.valid()) return "?";
  PresumedLocation at = sources.presumedBegin(range);
  return fmt::format("{}:{}:{}", at.file, at.line, at.column);
}

std::string describeKbPredicate(const ir::PredicateSignature& signature) {
  return fmt::format("'{}' is a knowledge-base {}: {}", signature.typed(), ir::predicateRoleName(signature.role),
                     signature.doc);
}

std::optional<SourceRange> separatorBetween(const SourceManager& sources, SourceRange left, SourceRange right,
                                            char separator) {
  if (!left.valid() || !right.valid() || left.file != right.file || right.begin < left.end) return std::nullopt;
  std::string_view gap = sources.text(SourceRange{left.file, left.end, right.begin});
  for (std::size_t i = 0; i < gap.size(); ++i) {
    if (gap[i] == '%') {  // a comment runs to the end of its line
      while (i < gap.size() && gap[i] != '\n') ++i;
      continue;
    }
    if (gap[i] == separator) {
      auto at = left.end + static_cast<std::uint32_t>(i);
      return SourceRange{left.file, at, at + 1};
    }
  }
  return std::nullopt;
}

}  // namespace humanav::passes
