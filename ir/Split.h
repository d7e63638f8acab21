// Splitting text at one character with absl::StrSplit's meaning, on std::string_view: every piece,
// empty ones included ("a,,b," is "a", "", "b", ""; "" is one empty piece), each a view into the
// text. Debian's Abseil is built with its own absl::string_view (not an alias of std::string_view),
// so absl::StrSplit can neither take nor give std::string_view; this converts at the boundary.
#pragma once

#include <string_view>
#include <vector>

namespace humanav::ir {

std::vector<std::string_view> split(std::string_view text, char delimiter);
// The same without the empty pieces ("a,,b," is "a", "b").
std::vector<std::string_view> splitSkipEmpty(std::string_view text, char delimiter);

}  // namespace humanav::ir
