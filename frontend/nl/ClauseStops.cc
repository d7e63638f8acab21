// The clause parser's stops (frontend/nl/ClauseRules.h): where the drive ends when it is not a
// junction ("stop in front of the pharmacy", "stop just past the post office", "stop halfway down the
// block", "park on the right"). A stop at a junction ("stop at the next light") is an anchor.
#include "frontend/nl/ClauseRules.h"

namespace humanav::frontend::instruction {

bool ClauseParser::stopPlace(Phrase& p) {
  accept("just");
  accept("right");
  if ((word("in") && word("front", 1) && word("of", 2)) || (word("next", 0) && word("to", 1)) || word("near") ||
      word("by") || word("outside") || word("opposite") || word("past") || word("beside") || word("after") ||
      word("behind")) {
    pos_ += word("in") ? 3 : word("next") ? 2 : 1;
    accept("the");
    accept("a");
    std::size_t first = pos_;
    std::string name = landmarkName(first);
    if (name.empty()) {
      if (!failed_) syntaxError(pos_, "expected the place to stop ('in front of the pharmacy')");
      return false;
    }
    p.stop_landmark = name;
    return true;
  }
  if (accept("halfway") || accept("half-way")) {
    while (peek().kind == Tok::Word) ++pos_;  // "halfway down the block"
    return true;
  }
  if (word("at") && word("the", 1) && word("end", 2) && word("of", 3) && word("the", 4) && word("block", 5)) {
    pos_ += 6;
    return true;
  }
  if (word("on") && (word("the", 1) || word("your", 1)) && (word("left", 2) || word("right", 2))) {
    pos_ += 3;
    return true;
  }
  if (word("in") && word("front", 1)) {
    pos_ += 2;
    return true;
  }
  return true;
}

}  // namespace humanav::frontend::instruction
