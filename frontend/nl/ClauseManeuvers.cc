// The clause parser's maneuvers (frontend/nl/ClauseRules.h): the maneuver words ("turn left", "hang a
// right", "take the second exit", "make a U-turn"), their ellipsis ("then a right", "another left"),
// fillers before them ("ok so you'll want to"), blocks ("go two blocks") and street names set aside.
#include "frontend/nl/ClauseRules.h"

namespace humanav::frontend::instruction {

bool ClauseParser::exitNumber(Phrase& p, std::size_t start) {
  p.action = ir::Action::Exit;
  p.exit_range = range(start, pos_);
  return true;
}

bool ClauseParser::side(Phrase& p) {
  while (word("sharp") || word("hard") || word("quick") || word("immediate") || word("tight")) ++pos_;
  if (accept("left"))
    p.action = ir::Action::Left;
  else if (accept("right"))
    p.action = ir::Action::Right;
  else
    return false;
  return true;
}

bool ClauseParser::uturn() {
  if (accept("u-turn") || accept("uturn") || accept("u-turns") || accept("u-ey") || accept("u-ie") || accept("u-y"))
    return true;
  if (word("u") && word("turn", 1)) {
    pos_ += 2;
    return true;
  }
  return false;
}

void ClauseParser::fillers() {
  for (;;) {
    if (accept("please") || accept("now") || accept("just") || accept("ok") || accept("okay") || accept("so") ||
        accept("simply") || accept("immediately") || accept("then"))
      continue;
    if (word("where") && word("you", 1)) {  // "..., where you take the second exit"
      ++pos_;
      continue;
    }
    if (word("from") && word("here", 1)) {
      pos_ += 2;
      continue;
    }
    if (word("first") && (word("turn", 1) || word("go", 1) || word("take", 1) || word("you", 1))) {
      ++pos_;
      continue;
    }
    if (word("you'll") || word("you") || word("you're")) {
      std::size_t back = pos_;
      ++pos_;
      accept("will");
      accept("are");
      accept("going");
      accept("to");
      accept("want");
      accept("need");
      accept("have");
      accept("should");
      accept("can");
      accept("must");
      accept("to");
      if (pos_ == back + 1 && !word("turn") && !word("take") && !word("go") && !word("make")) {
        pos_ = back;
        return;
      }
      continue;
    }
    if (word("it's") && (word("your", 1) || word("the", 1))) {  // "it's your second right"
      ++pos_;
      continue;
    }
    return;
  }
}

bool ClauseParser::turnObject(Phrase& p, bool take, std::size_t start) {
  bool another = accept("another");
  bool article = another || accept("a") || accept("an") || accept("the") || accept("your");
  std::size_t number_at = pos_;
  if (uturn()) {
    p.action = ir::Action::UTurn;
  } else if (side(p)) {
    accept("turn");
    accept("turning");
  } else if (!another && accept("any")) {
    if (!(accept("way") || accept("direction") || accept("road") || accept("exit"))) {
      syntaxError(pos_, "expected 'any way'");
      return false;
    }
    p.action = ir::Action::Any;
  } else if (take && (word("next") || word("following")) && (word("left", 1) || word("right", 1))) {
    ++pos_;
    side(p);  // "take the next left"
    accept("turn");
    accept("turning");
  } else if (auto n = ordinal(); n && (take || article)) {  // "make your first right"
    accept("turning");
    accept("turn");
    accept("street");
    accept("road");
    if ((word("on") || word("to")) && word("the", 1) && (word("left", 2) || word("right", 2)))
      pos_ += 2;  // "the second turning on the left"
    else if ((word("on") || word("to")) && (word("left", 1) || word("right", 1)))
      ++pos_;
    if (side(p)) {  // "take the second left": counted from where the car is
      accept("turn");
      accept("turning");
      p.counted = *n;
      p.counted_range = range(start, pos_);
    } else if (accept("exit")) {
      p.exit = *n;
      exitNumber(p, number_at);
    } else {
      syntaxError(pos_, "expected 'exit', 'left' or 'right' after '" + t_[number_at].text + "'");
      return false;
    }
  } else if (take && accept("exit")) {
    accept("number");
    if (peek().kind != Tok::Number) {
      syntaxError(pos_, "expected the number of the exit ('take exit 2', 'take the second exit')");
      return false;
    }
    p.exit = static_cast<int>(t_[pos_++].value);
    exitNumber(p, number_at);
  } else if (word("slight")) {
    builder_.refuse(range(pos_, pos_ + 2),
                    "a slight turn may be a branch of a fork, not a turn at a junction; say "
                    "'turn left' or 'go straight'");
    failed_ = true;
    return false;
  } else {
    syntaxError(article ? number_at : pos_, take
                                                ? "expected 'a left', 'a right', 'a U-turn', 'the Nth exit' or 'exit N'"
                                                : "expected 'a left', 'a right' or 'a U-turn'");
    return false;
  }
  return true;
}

bool ClauseParser::streetKind(std::size_t k) const {
  for (const char* w : {"st", "street", "avenue", "ave", "road", "rd", "boulevard", "blvd", "lane", "drive"})
    if (word(w, k)) return true;
  return false;
}

bool ClauseParser::ellipsisStarts() const {
  std::size_t k = 0;
  if (word("a") || word("an") || word("the") || word("your") || word("another")) k = 1;
  const auto& at = peek(k);
  const bool ordinal_number = at.kind == Tok::Number && at.ordinal;
  const bool ordinal_word =
      at.kind == Tok::Word && (ordinalWordValue(at.text) || at.text == "next" || at.text == "following");
  if (ordinal_number || ordinal_word) ++k;
  while (word("sharp", k) || word("quick", k) || word("hard", k) || word("immediate", k)) ++k;
  if (k > 1 && (word("on", k) || word("to", k)) && word("the", k + 1)) k += 2;  // "the second on the right"
  return (k > 0 || word("another")) &&
         (word("left", k) || word("right", k) || word("u-turn", k) || (k > 0 && word("exit", k)));
}

int ClauseParser::blocks() {
  std::size_t back = pos_;
  auto n = cardinal();
  if (!n && (word("a") || word("one"))) {
    ++pos_;
    n = 1;
  }
  accept("more");
  accept("further");
  if (n && (accept("blocks") || accept("block"))) return *n;
  pos_ = back;
  return 0;
}

bool ClauseParser::maneuver(Phrase& p) {
  fillers();
  std::size_t start = pos_;
  if (ellipsisStarts()) {
    if (!turnObject(p, true, start)) return false;
  } else if (uturn()) {
    p.action = ir::Action::UTurn;
  } else if (accept("turn")) {
    if (accept("to")) accept("the");
    if (side(p))
      accept("turn");
    else if (accept("around") || accept("round") || accept("back"))
      p.action = ir::Action::UTurn;
    else {
      syntaxError(pos_, "expected 'left', 'right' or 'around' after 'turn'");
      return false;
    }
  } else if (word("bear") || word("veer")) {
    ++pos_;
    if (!side(p)) {
      syntaxError(pos_, "expected 'left' or 'right' after '" + t_[start].text + "'");
      return false;
    }
  } else if (word("take") || word("make") || word("hang") || word("do") || word("have") || word("use") ||
             word("leave") || word("pull")) {
    if (word("pull") && word("over", 1)) {  // "pull over after the bus stop"
      pos_ += 2;
      p.stop = true;
    } else {
      bool take = word("take") || word("use") || word("leave");
      bool leave = word("leave");
      ++pos_;
      if (leave) {
        if (accept("the")) accept("roundabout");
        if (!(accept("at") || accept("by") || accept("via") || accept("through"))) {
          syntaxError(pos_, "expected 'leave at the Nth exit'");
          return false;
        }
      }
      if (!turnObject(p, take, start)) return false;
    }
  } else if (word("keep") || word("stay")) {
    ++pos_;
    if (accept("going") || accept("driving") || accept("on")) {
      p.action = ir::Action::Straight;
      accept("straight");
      accept("on");
      accept("ahead");
      accept("forward");
    } else if (word("left") || word("right")) {
      ++pos_;
      builder_.refuse(range(start, pos_), "'" + t_[start].text + " " + t_[pos_ - 1].text +
                                              "' is ambiguous: it may mean a lane, not a turn; say 'turn " +
                                              t_[pos_ - 1].text + "' or 'go straight'");
      failed_ = true;
      return false;
    } else if (accept("straight")) {
      p.action = ir::Action::Straight;
      accept("on");
      accept("ahead");
    } else {
      syntaxError(pos_, "expected 'keep going straight' or 'keep straight'");
      return false;
    }
  } else if (word("go") || word("drive") || word("head") || word("continue") || word("proceed") || word("carry") ||
             word("cross") || word("get") || word("come")) {
    bool bare_ok = word("continue") || word("proceed") || word("carry") || word("cross");
    std::string verb = t_[pos_].text;
    ++pos_;
    // "go down this road", "head along the street": driving on, no junction named yet.
    if (word("under") || (word("over") && (word("the", 1) || word("a", 1)) && !nounStartsAt(2))) {
      // "go under the bridge": a landmark between junctions, not a junction
      ++pos_;
      accept("the");
      accept("a");
      std::size_t first = pos_;
      std::string name = landmarkName(first);
      if (!name.empty()) sightings_.push_back({name, range(first, pos_)});
      p.action = ir::Action::Straight;
      p.along = true;
      p.range = range(start, pos_);
      p.matched = true;
      return true;
    }
    if (word("north") || word("south") || word("east") || word("west")) {  // the heading: orientation
      ++pos_;
      p.action = ir::Action::Straight;
      p.along = true;
    }
    if (word("down") || word("up") || word("along")) {
      ++pos_;
      // "down Main St": a street's name, up to its kind word or the next anchor.
      if (!word("this") && !word("the")) {
        std::size_t k = 0;
        while (k < 4 && peek(k).kind == Tok::Word && !isReserved(peek(k).text) && !streetKind(k)) ++k;
        if (k > 0 && streetKind(k)) ++k;
        if (k > 0 && (peek(k).kind != Tok::Word || isReserved(peek(k).text))) {
          noteUnused(pos_, "the name of the road: not checked against the map");
          pos_ += k;
        }
      }
      if (accept("this") || accept("the")) {
        if (!(accept("road") || accept("street") || accept("way") || accept("avenue") || accept("block"))) --pos_;
      }
      p.action = ir::Action::Straight;
      p.along = true;
    }
    if (!p.along) {  // "follow the road" has its action
      if (verb == "carry") {
        if (!accept("on")) {
          if (!accept("straight")) {
            syntaxError(pos_, "expected 'carry on' or 'carry straight on'");
            return false;
          }
          accept("on");
          accept("ahead");
        }
        p.action = ir::Action::Straight;
        accept("straight");
        accept("on");
        accept("ahead");
      } else if (accept("straight")) {
        p.action = ir::Action::Straight;
        accept("on");
        accept("ahead");
        accept("forward");
      } else if (accept("ahead") || accept("forward") || accept("on")) {
        p.action = ir::Action::Straight;
        accept("straight");
      } else if (side(p)) {
        // "bear left": side() took the action
      } else if (accept("any")) {
        if (!(accept("way") || accept("direction"))) {
          syntaxError(pos_, "expected 'any way'");
          return false;
        }
        p.action = ir::Action::Any;
      } else if (word("past")) {
        p.skip = true;  // "go past the first junction": the anchor that follows passes junctions
      } else if (word("back")) {
        ++pos_;
        builder_.refuse(range(start, pos_), "'" + verb +
                                                " back' is ambiguous (a U-turn, or back to where?); say "
                                                "'make a U-turn'");
        failed_ = true;
        return false;
      } else if (bare_ok || word("through") || word("across") || word("over") || word("to") || word("until") ||
                 word("till") || peek().kind == Tok::Number || cardinalWord(peek().text)) {
        p.action = ir::Action::Straight;
        p.along = word("to") || word("until") || word("till");
      } else {
        syntaxError(pos_, "expected 'straight', 'left' or 'right' after '" + verb + "'");
        return false;
      }
    }
    if (p.action == ir::Action::Straight)
      if (int n = blocks()) p.blocks = n;
  } else if (accept("straight")) {
    p.action = ir::Action::Straight;
    accept("on");
    accept("ahead");
  } else if (word("through") || word("across")) {  // "through two lights, then right"
    p.action = ir::Action::Straight;
  } else if (side(p)) {
  } else if (word("skip") || word("pass") || word("miss")) {
    ++pos_;
    p.skip = true;
  } else if (word("stop") || word("park") || word("halt")) {
    ++pos_;
    p.stop = true;
    accept("there");
  } else {
    return false;
  }
  p.range = range(start, pos_);
  p.matched = true;
  return true;
}

}  // namespace humanav::frontend::instruction
