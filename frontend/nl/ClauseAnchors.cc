// The clause parser's anchors (frontend/nl/ClauseRules.h): which junction a maneuver is at or after
// ("at the second light", "after the church", "the one after that", "until the T-junction"), the
// nouns counted, landmark names, and the descriptions kept as sightings ("with the bank on the
// corner").
#include "frontend/nl/ClauseRules.h"

namespace humanav::frontend::instruction {

bool ClauseParser::nounStartsAt(std::size_t k) const {
  if (word("dead", k) && word("end", k + 1)) return true;
  if (word("main", k) && (word("road", k + 1) || word("street", k + 1))) return true;
  while (word("more", k) || word("other", k) || word("further", k) || word("mini", k) || word("big", k) ||
         word("main", k))
    ++k;
  if (peek(k).kind != Tok::Word) return false;
  bool plural = false;
  ir::JunctionKind kind;
  const std::string& w = peek(k).text;
  return isJunctionNoun(w, kind, plural) || featureNoun(w, plural) || w == "one" || w == "ones" ||
         (w == "traffic" && (word("light", k + 1) || word("lights", k + 1))) ||
         (w == "stop" &&
          (word("light", k + 1) || word("lights", k + 1) || word("sign", k + 1) || word("signs", k + 1))) ||
         w == "set" || w == "sets" || w == "end" ||
         (w == "side" &&
          (word("street", k + 1) || word("streets", k + 1) || word("road", k + 1) || word("roads", k + 1)));
}

void ClauseParser::countsFeature(Target& out, ir::Feature feature) {
  out.feature = feature;
  context_.last_feature = feature;
  context_.last_kind = ir::JunctionKind::Unknown;
}

bool ClauseParser::noun(Target& out, bool want_plural, bool elided_ok) {
  bool plural = false;
  ir::JunctionKind kind = ir::JunctionKind::Unknown;
  while (word("more") || word("other") || word("further") || word("mini") || word("big") ||
         (word("main") && !word("road", 1) && !word("street", 1)))
    ++pos_;
  if (word("dead") && word("end", 1)) {  // "until you hit a dead end"
    pos_ += 2;
    countsFeature(out, ir::Feature::TJunction);
    return true;
  }
  if (word("main") && (word("road", 1) || word("street", 1))) {  // "cross the main road": the junction with it
    pos_ += 2;
    out.junction = ir::JunctionKind::Unknown;
    context_.last_feature = ir::Feature::None;
    return true;
  }
  if (word("end") && !word("of", 1)) {  // "right at the end": the end of the road
    ++pos_;
    countsFeature(out, ir::Feature::TJunction);
    return true;
  }
  if (word("side") && (word("street", 1) || word("streets", 1) || word("road", 1) || word("roads", 1))) {
    ++pos_;
    if (word("road") || word("roads")) {
      ++pos_;
      out.junction = ir::JunctionKind::Unknown;
      context_.last_feature = ir::Feature::None;
      return true;
    }
  }
  if ((word("traffic") || word("stop")) && (word("light", 1) || word("lights", 1))) {
    pos_ += 2;
    countsFeature(out, ir::Feature::TrafficLight);
    return true;
  }
  if (word("stop") && (word("sign", 1) || word("signs", 1))) {
    pos_ += 2;
    countsFeature(out, ir::Feature::StopSign);
    return true;
  }
  if ((word("set") || word("sets")) && word("of", 1)) {
    pos_ += 2;
    accept("traffic");
    if (!(accept("lights") || accept("light"))) {
      syntaxError(pos_, "expected 'set of lights'");
      return false;
    }
    countsFeature(out, ir::Feature::TrafficLight);
    return true;
  }
  if (word("end") && word("of", 1)) {  // "the end of the road" is a T-junction; "of the block" the next corner
    pos_ += 2;
    accept("the");
    accept("this");
    if (accept("road") || accept("street") || accept("lane")) {
      countsFeature(out, ir::Feature::TJunction);
      return true;
    }
    if (accept("block")) {
      out.junction = ir::JunctionKind::Unknown;
      context_.last_feature = ir::Feature::None;
      return true;
    }
    syntaxError(pos_, "expected 'the end of the road' or 'the end of the block'");
    return false;
  }
  if (peek().kind == Tok::Word)
    if (auto feature = featureNoun(peek().text, plural)) {
      ++pos_;
      if (*feature == ir::Feature::TJunction) accept("junction");
      countsFeature(out, *feature);
      return true;
    }
  if (peek().kind == Tok::Word && isJunctionNoun(peek().text, kind, plural)) {
    if (plural != want_plural && !(want_plural && out.n == 1) && !(plural && peek().text == "streets")) {
      syntaxError(pos_, want_plural ? "expected a plural ('junctions') after a number"
                                    : "expected 'junction', 'intersection' or 'roundabout' (one of them)");
      return false;
    }
    out.junction = kind;
    context_.last_feature = ir::Feature::None;
    context_.last_kind = kind;
    ++pos_;
    return true;
  }
  if (accept("one") || accept("ones") || accept("set") || accept("sets") ||
      (elided_ok && (at(Tok::End) || !nounStarts()) && !isLandmarkWord())) {
    // "the third one", "at the third": what was counted last.
    out.feature = context_.last_feature;
    out.junction = context_.last_feature == ir::Feature::None ? context_.last_kind : ir::JunctionKind::Unknown;
    return true;
  }
  if (peek().kind == Tok::Word)
    if (auto near = nearVocabulary(peek().text)) {
      syntaxError(pos_, "did you mean '" + std::string(*near) + "'?");
      return false;
    }
  syntaxError(pos_, "expected 'junction', 'intersection' or 'roundabout'");
  return false;
}

std::string ClauseParser::landmarkName(std::size_t& first) {
  while (peek().kind == Tok::Word && isLandmarkAdjective(peek().text)) ++pos_;
  first = pos_;
  std::string name;
  // "stop" ends a name too ("the bus stop").
  while (peek().kind == Tok::Word && (!isReserved(peek().text) || (pos_ > first && word("stop"))) && pos_ - first < 3) {
    if (word("fork") || word("split") || word("y-junction")) {  // which branch is "left" is not a turn
      builder_.refuse(range(pos_, pos_ + 1),
                      "a fork is not a junction of the knowledge base: its branches may be a lane or a bend, "
                      "not a turn; say 'turn left at the next junction' or 'go straight'");
      failed_ = true;
      return "";
    }
    if (word("round") && word("about", 1)) {
      syntaxError(pos_, "did you mean 'roundabout'? ('round about' is not a landmark)");
      return "";
    }
    if (auto near = nearVocabulary(peek().text)) {
      syntaxError(pos_, "did you mean '" + std::string(*near) + "'?");
      return "";
    }
    std::string w = peek().text;
    for (char& c : w)
      if (c == '-') c = '_';
    std::erase(w, '\'');
    name += (name.empty() ? "" : "_") + w;
    ++pos_;
  }
  return name;
}

std::optional<Target> ClauseParser::target(std::size_t anchor_start) {
  Target tg;
  std::size_t start = pos_;
  bool the = accept("the") || accept("this") || accept("your");
  if (!the && (word("it") || word("them") || word("that") || word("this") || word("there"))) {
    // "the second junction after it", "the first left after them": from the previous step.
    ++pos_;
    tg.kind = Target::Relative;
    tg.n = 0;
    tg.range = range(anchor_start, pos_);
    return tg;
  }
  if (the && (word("one") || word("ones")) && !word("of", 1)) {  // "the one after that": the next one
    ++pos_;
    tg.kind = Target::Next;
    tg.feature = context_.last_feature;
    tg.junction = context_.last_feature == ir::Feature::None ? context_.last_kind : ir::JunctionKind::Unknown;
    if (word("after") && (word("that", 1) || word("this", 1) || word("it", 1))) {
      pos_ += 2;
    } else if (word("after") && word("next", 1)) {
      pos_ += 2;
      tg.kind = Target::Relative;
      tg.n = 2;
    } else if (word("after") && (peek(1).kind == Tok::End)) {
      pos_ += 1;
    }
    tg.range = range(anchor_start, pos_);
    return tg;
  }
  if (accept("same")) {
    tg.kind = Target::Same;
    if (!noun(tg, false, false)) return std::nullopt;
  } else if (accept("next") || accept("following")) {
    if (auto n = cardinal()) {
      tg.kind = Target::Count;
      tg.n = *n;
      if (!noun(tg, true, true)) return std::nullopt;
    } else {
      tg.kind = Target::Next;
      if (!noun(tg, false, true)) return std::nullopt;
    }
  } else if (word("last") || word("final")) {
    ++pos_;
    builder_.refuse(range(anchor_start, pos_),
                    "'the last junction' is not known ahead of time: junctions are counted from the car; say "
                    "which junction ('the third junction')");
    return std::nullopt;
  } else if (auto n = ordinal()) {
    if (auto count = cardinal()) {  // "the first two junctions"
      if (*n != 1) {
        syntaxError(start, "expected 'the first N junctions'");
        return std::nullopt;
      }
      tg.kind = Target::FirstCount;
      tg.n = *count;
      if (!noun(tg, true, true)) return std::nullopt;
    } else {
      tg.kind = Target::Nth;
      tg.n = *n;
      if (!noun(tg, false, true)) return std::nullopt;
    }
  } else if (auto count = cardinal()) {
    tg.kind = Target::Count;
    tg.n = *count;
    if (!noun(tg, true, false)) return std::nullopt;
  } else if (!the && (accept("a") || accept("an"))) {  // "skip a junction"
    tg.kind = Target::Count;
    tg.n = 1;
    if (!noun(tg, true, false)) return std::nullopt;
    if (tg.feature != ir::Feature::None) tg.kind = Target::Next;  // "until you hit a dead end": the next one
  } else if (nounStarts() && !word("one") && !word("ones")) {
    bool plural = false;
    ir::JunctionKind kind;
    if (peek().kind == Tok::Word && isJunctionNoun(peek().text, kind, plural) && plural) {
      syntaxError(pos_, "expected 'junction', 'intersection' or 'roundabout' (one of them)");
      return std::nullopt;
    }
    if (!noun(tg, false, false)) return std::nullopt;
    if (tg.feature == ir::Feature::None && peek().kind == Tok::Number && !peek().ordinal) {  // "junction 2"
      tg.kind = Target::Nth;
      tg.n = static_cast<int>(t_[pos_++].value);
    } else if (tg.feature == ir::Feature::None && word("number") && peek(1).kind == Tok::Number) {
      pos_ += 1;
      tg.kind = Target::Nth;
      tg.n = static_cast<int>(t_[pos_++].value);
    } else {
      tg.kind = Target::Next;  // "at the roundabout", "at the lights": the next one
    }
  } else {
    std::size_t first = pos_;
    std::string name = landmarkName(first);
    if (failed_) return std::nullopt;
    if (name.empty()) {
      syntaxError(pos_, std::string("expected ") + (the ? "" : "'the' and ") +
                            "'next', 'first', 'second', ..., a junction, intersection or roundabout, or a landmark "
                            "such as 'the bus stop'");
      return std::nullopt;
    }
    tg.kind = Target::Landmark;
    tg.landmark = name;
    tg.range = range(first, pos_);
    return tg;
  }
  // "the junction after next", "the light after the next one": two ahead.
  if (tg.kind == Target::Next && word("after") &&
      (word("next", 1) || (word("the", 1) && word("next", 2) && (word("one", 3) || word("junction", 3))))) {
    pos_ += word("next", 1) ? 2 : 4;
    tg.kind = Target::Relative;
    tg.n = 2;
  }
  // "the second junction after the roundabout": counted from there.
  if ((tg.kind == Target::Nth || tg.kind == Target::Next) && word("after")) {
    std::size_t after_at = pos_++;
    auto from = target(after_at);
    if (!from) return std::nullopt;
    Anchor passed;
    passed.relation = Anchor::After;
    passed.target = *from;
    passed.at_each = true;
    passed.range = range(after_at, pos_);
    extra_before_.push_back(passed);
    tg.n = tg.kind == Target::Next ? 1 : tg.n;
    tg.kind = Target::Relative;
  }
  // "the corner with the coffee shop": the junction where it is; "the light with the bank on the
  // corner": a sighting there.
  if (word("with") || word("by") || (word("where") && !word("you", 1))) {
    std::size_t with_at = pos_++;
    bool where = t_[with_at].text == "where";
    accept("the");
    accept("a");
    accept("an");
    std::size_t first = pos_;
    std::string name = landmarkName(first);
    if (failed_) return std::nullopt;
    if (name.empty()) {
      syntaxError(pos_, "expected a landmark after '" + t_[with_at].text + "'");
      return std::nullopt;
    }
    if (where) {
      accept("is");
      accept("are");
    }
    skipSidePhrase();
    bool plain = tg.kind == Target::Next && tg.feature == ir::Feature::None;
    if (plain) {
      tg = Target{};
      tg.kind = Target::Landmark;
      tg.landmark = name;
      tg.range = range(first, pos_);
      return tg;
    }
    sightings_.push_back({name, range(with_at, pos_)});
  }
  skipSidePhrase();
  tg.range = range(anchor_start, pos_);
  return tg;
}

void ClauseParser::skipSidePhrase() {
  if ((word("on") || word("to")) && (word("your", 1) || word("the", 1)) &&
      (word("left", 2) || word("right", 2) || word("corner", 2) || word("right-hand", 2) || word("left-hand", 2))) {
    pos_ += 3;
    accept("side");
  }
}

std::optional<Anchor> ClauseParser::anchor(bool exit_phrase, bool straight, bool approach) {
  std::size_t start = pos_;
  Anchor a;
  if (((word("just") || word("immediately") || word("shortly")) &&
       (word("after", 1) || word("past", 1) || word("at", 1) || word("beyond", 1) || word("before", 1))) ||
      (maneuver_seen_ && word("right") && (word("after", 1) || word("past", 1))))
    ++pos_;  // "just after the supermarket", "take a left right after the bridge"
  if (word("when") && (word("it's", 1) || word("safe", 1) || word("it", 1))) return std::nullopt;
  if (exit_phrase && word("out") && word("of", 1)) ++pos_;  // "the first exit out of the roundabout"
  if (word("at") || word("on") || (exit_phrase && (word("of") || word("off") || word("from"))) ||
      (straight && (word("through") || word("across") || word("over")))) {
    if (word("on") && !(word("reaching", 1) || word("the", 1))) return std::nullopt;
    if (word("on") && word("the", 1) && (word("left", 2) || word("right", 2))) return std::nullopt;
    ++pos_;
    accept("reaching");
    if (t_[pos_ - 1].text == "over" || t_[pos_ - 1].text == "through")
      accept("at");  // "straight over at the crossroads"
    a.relation = Anchor::At;
  } else if (word("when") || word("once")) {
    ++pos_;
    accept("you");
    if (!(accept("reach") || accept("get") || accept("come") || accept("hit"))) {
      syntaxError(start, "expected 'when you reach the ...'");
      return std::nullopt;
    }
    accept("to");
    a.relation = Anchor::At;
  } else if (word("where") && !word("you", 1)) {  // "turn right where the bank is on the corner"
    ++pos_;
    accept("the");
    accept("a");
    std::size_t first = pos_;
    std::string name = landmarkName(first);
    if (name.empty()) {
      if (!failed_) syntaxError(pos_, "expected a landmark after 'where'");
      failed_ = true;
      return std::nullopt;
    }
    accept("is");
    accept("are");
    skipSidePhrase();
    a.relation = Anchor::At;
    a.target.kind = Target::Landmark;
    a.target.landmark = name;
    a.target.range = range(first, pos_);
    a.range = range(start, pos_);
    return a;
  } else if ((word("after") || word("in")) && (cardinalWord(peek(1).text) || peek(1).kind == Tok::Number)) {
    // "turn left after two blocks", "in two blocks": at the junction that ends the second block
    std::size_t back = pos_++;
    if (int n = blocks()) {
      a.relation = Anchor::At;
      a.target.kind = Target::Relative;
      a.target.n = n;
      a.range = range(start, pos_);
      return a;
    }
    pos_ = back;
    if (word("in")) return std::nullopt;
    a.past = false;
    ++pos_;
    a.relation = Anchor::After;
  } else if (word("after") || word("past") || word("beyond")) {
    a.past = !word("after");
    ++pos_;
    a.relation = Anchor::After;
  } else if (word("until") || word("till") || (approach && word("to") && !word("your", 1))) {
    ++pos_;
    a.relation = Anchor::Until;
    if (accept("you")) {
      if (word("can't") || word("cannot") || word("can")) {  // "until you can't go any further"
        while (peek().kind == Tok::Word) ++pos_;
        a.target.kind = Target::Next;
        countsFeature(a.target, ir::Feature::TJunction);
        a.range = range(start, pos_);
        return a;
      }
      if (!(accept("reach") || accept("get") || accept("come") || accept("hit") || accept("see"))) {
        syntaxError(start, "expected 'until you reach the ...'");
        failed_ = true;
        return std::nullopt;
      }
      accept("to");
    }
    if (word("the") && (word("road", 1) || word("street", 1)) && word("ends", 2)) {  // "until the road ends"
      pos_ += 3;
      a.target.kind = Target::Next;
      countsFeature(a.target, ir::Feature::TJunction);
      a.range = range(start, pos_);
      return a;
    }
    if (word("the") && word("end", 1) && !word("of", 2)) {  // "follow this road to the end"
      pos_ += 2;
      a.target.kind = Target::Next;
      countsFeature(a.target, ir::Feature::TJunction);
      a.range = range(start, pos_);
      return a;
    }
  } else if (word("before")) {
    ++pos_;
    builder_.refuse(range(start, pos_), "'" + t_[pos_ - 1].text +
                                            "' does not say at which junction to act; name the junction "
                                            "('at the second junction', 'at the bus stop')");
    failed_ = true;
    return std::nullopt;
  } else {
    return std::nullopt;
  }
  auto tg = target(start);
  if (!tg) {
    failed_ = true;
    return std::nullopt;
  }
  // "until the roundabout": the first junction ahead that is one, however many come before.
  if (a.relation == Anchor::Until && tg->kind == Target::Next && tg->feature == ir::Feature::None &&
      tg->junction == ir::JunctionKind::Roundabout)
    tg->feature = ir::Feature::Roundabout;
  a.target = *tg;
  a.range = range(start, pos_);
  return a;
}

}  // namespace humanav::frontend::instruction
