// The reader's clause splitter (frontend/nl/): cuts the tokens into clauses at ',', ';', '.',
// "then", "and", "after that", "finally", "before <gerund>" ..., and classifies each clause as an
// action, a stop, an orientation at the start ("turn so that the river is behind you"), road
// following ("follow the road as it bends left") or a description ("you will see the bank").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "frontend/nl/Lexer.h"

namespace humanav::frontend::instruction {

enum class ClauseKind : std::uint8_t { Action, Orientation, RoadFollowing, Description, Arrival };
std::string_view clauseKindName(ClauseKind kind);

struct Clause {
  std::size_t begin = 0, end = 0;  // tokens [begin, end)
  ClauseKind kind = ClauseKind::Action;
  bool leaves_a_place = false;  // Orientation: "leave the car park", "pull out of the driveway"
  bool leaves_here = false;     // "turn right out of here": no place named, the turn may be at a junction
};

// The clauses of `tokens` (the last token is End), separators left out. Empty clauses are dropped.
std::vector<Clause> splitClauses(const std::vector<Token>& tokens);

// Words of a clause that would make skipping it unsafe: a maneuver ("turn", "left"), a count
// ("two", "2nd") or an anchor ("junction", "next", "light"), once the descriptive phrases "on your
// left", "on the corner", "behind you" are set aside. Returns the first such token, or `end`.
std::size_t firstUnsafeWord(const std::vector<Token>& tokens, std::size_t begin, std::size_t end);

}  // namespace humanav::frontend::instruction
