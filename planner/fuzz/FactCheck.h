// What the fuzz targets assert about program text built from untrusted input: a ground atom whose
// arguments are integers, constant names or clingo strings, with nothing after it. A failed check
// traps, so that libFuzzer keeps the input.
#pragma once

#include <cstdlib>
#include <string_view>

namespace humanav::fuzz {

inline bool isName(std::string_view s) {
  if (s.empty() || s[0] < 'a' || s[0] > 'z') return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

inline bool isArgument(std::string_view s) {
  if (s.empty()) return false;
  if (s.front() == '"') {
    if (s.size() < 2 || s.back() != '"') return false;
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
      if (s[i] == '\0' || s[i] == '\n' || s[i] == '"') return false;
      if (s[i] == '\\') {
        if (i + 2 >= s.size() || (s[i + 1] != '"' && s[i + 1] != '\\' && s[i + 1] != 'n')) return false;
        ++i;
      }
    }
    return true;
  }
  std::size_t start = s.front() == '-' ? 1 : 0;
  if (start < s.size() && s[start] >= '0' && s[start] <= '9') {
    for (std::size_t i = start; i < s.size(); ++i)
      if (s[i] < '0' || s[i] > '9') return false;
    return true;
  }
  return isName(s);
}

// `name(arg,...)`: splits at commas outside strings.
inline bool isGroundAtom(std::string_view text) {
  std::size_t open = text.find('(');
  if (open == std::string_view::npos) return isName(text);
  if (!isName(text.substr(0, open)) || text.back() != ')') return false;
  std::size_t start = open + 1;
  bool in_string = false;
  for (std::size_t i = open + 1; i + 1 <= text.size() - 1; ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == ',' || i == text.size() - 1) {
      if (!isArgument(text.substr(start, i - start))) return false;
      start = i + 1;
    }
  }
  return !in_string && isArgument(text.substr(start, text.size() - 1 - start));
}

inline void require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace humanav::fuzz
