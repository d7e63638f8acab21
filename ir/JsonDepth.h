// How deep untrusted JSON nests, measured before it is parsed. nlohmann's parser is iterative, but a
// scenario line, a transcript record or a server body nested 100 000 deep is none of those, and
// refusing it early keeps every later walk over the tree shallow. One scan for every reader of
// untrusted JSON (kb/ScenarioJson.cc, llm/ChatClient.cc, llm/Transcript.cc).
#pragma once

#include <cstddef>
#include <string_view>

namespace humanav::ir {

// The depth the readers of untrusted JSON accept (a scenario report, a chat completion and a
// transcript record are all a few levels deep).
inline constexpr std::size_t kMaxJsonDepth = 64;

// The deepest nesting of arrays and objects in `text`; brackets inside strings (with their escapes)
// do not count. It stops once `limit` is passed and returns limit + 1, with the offset of the
// bracket that passed it in `*passed_at` (when given). It also stops at a closing bracket that
// closes nothing: the text is no JSON from there on and a parser fails at or before that bracket,
// so what follows cannot nest it deeper.
std::size_t jsonDepth(std::string_view text, std::size_t limit = kMaxJsonDepth, std::size_t* passed_at = nullptr);

}  // namespace humanav::ir
