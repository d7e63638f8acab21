#include "ir/Split.h"

#include <absl/strings/str_split.h>

namespace humanav::ir {
namespace {

template <class Predicate>
std::vector<std::string_view> splitWith(std::string_view text, char delimiter, Predicate predicate) {
  std::vector<std::string_view> pieces;
  for (absl::string_view piece : absl::StrSplit(absl::string_view(text.data(), text.size()), delimiter, predicate))
    pieces.emplace_back(piece.data(), piece.size());
  return pieces;
}

}  // namespace

std::vector<std::string_view> split(std::string_view text, char delimiter) {
  return splitWith(text, delimiter, absl::AllowEmpty());
}

std::vector<std::string_view> splitSkipEmpty(std::string_view text, char delimiter) {
  return splitWith(text, delimiter, absl::SkipEmpty());
}

}  // namespace humanav::ir
