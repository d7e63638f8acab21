#include "ir/JsonDepth.h"

namespace humanav::ir {

std::size_t jsonDepth(std::string_view text, std::size_t limit, std::size_t* passed_at) {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character, a quote say, does not end the string
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth;
      if (deepest > limit) {
        if (passed_at) *passed_at = i;
        return limit + 1;
      }
    } else if (c == ']' || c == '}') {
      if (depth == 0) break;
      --depth;
    }
  }
  return deepest;
}

}  // namespace humanav::ir
