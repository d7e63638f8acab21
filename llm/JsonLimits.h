// Untrusted JSON (server bodies, transcripts) is measured before it is parsed: nlohmann's parser is
// iterative, but a document nested 100 000 deep is still no chat completion, and refusing it early
// keeps every later walk over the tree shallow.
#pragma once

#include <cstddef>
#include <string_view>

namespace humanav::llm {

inline constexpr std::size_t kMaxJsonDepth = 64;

// The deepest nesting of arrays and objects in `text` (brackets inside strings do not count); it
// stops counting once `limit` is passed and returns limit + 1.
std::size_t jsonDepth(std::string_view text, std::size_t limit = kMaxJsonDepth);

}  // namespace humanav::llm
