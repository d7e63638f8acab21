// The clause parser (frontend/nl/ClauseParser.h): one clause, a maneuver with anchors before or
// after it. Over 600 lines because it is one recursive-descent parser whose rules call each other;
// the lexer, the lexicon, the splitter and the builder are apart.
#include "frontend/nl/ClauseParser.h"

#include <fmt/format.h>

#include <algorithm>

#include "frontend/nl/IrBuilder.h"
#include "frontend/nl/Lexer.h"
#include "frontend/nl/Lexicon.h"

namespace humanav::frontend::instruction {

namespace {

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, FileId file, DiagnosticEngine& diagnostics, Builder& builder,
         ClauseContext& context)
      : t_(tokens), file_(file), diagnostics_(diagnostics), builder_(builder), context_(context) {}

  bool run() {
    if (!clause()) return false;
    if (!at(Tok::End)) {
      syntaxError(pos_, "expected ',', 'then', 'and' or the end of the instruction before this");
      return false;
    }
    return true;
  }

 private:
  // ------------------------------------------------------------ tokens
  const Token& peek(std::size_t k = 0) const { return t_[std::min(pos_ + k, t_.size() - 1)]; }
  bool at(Tok kind) const { return peek().kind == kind; }
  bool word(std::string_view w, std::size_t k = 0) const { return peek(k).kind == Tok::Word && peek(k).text == w; }
  bool accept(std::string_view w) {
    if (!word(w)) return false;
    ++pos_;
    return true;
  }
  SourceRange range(std::size_t from, std::size_t to) const {  // tokens [from, to)
    if (to <= from) return {file_, t_[from].begin, t_[from].begin};
    return {file_, t_[from].begin, t_[to - 1].end};
  }
  bool separatorAt(std::size_t k) const {
    const Token& tok = t_[std::min(k, t_.size() - 1)];
    if (tok.kind == Tok::Comma || tok.kind == Tok::Semicolon || tok.kind == Tok::Period || tok.kind == Tok::End)
      return true;
    if (tok.kind != Tok::Word) return false;
    return tok.text == "then" || tok.text == "finally" || tok.text == "afterwards" || tok.text == "and" ||
           tok.text == "lastly";
  }
  void skipSeparators() {
    for (;;) {
      if (at(Tok::Comma) || at(Tok::Semicolon) || at(Tok::Period) || word("then") || word("finally") ||
          word("afterwards") || word("afterward") || word("and") || word("lastly"))
        ++pos_;
      else if (word("after") && (word("that", 1) || word("this", 1) || word("which", 1)))
        pos_ += 2;
      else
        return;
    }
  }

  // Underlines the words from `from` to the end of the clause and says what was expected.
  void syntaxError(std::size_t from, const std::string& expected) {
    std::size_t to = from;
    if (t_[from].kind != Tok::End) ++to;
    while (t_[from].kind == Tok::Word && to + 1 < t_.size() && t_[to].kind == Tok::Word && !isReserved(t_[to].text) &&
           !separatorAt(to))
      ++to;
    std::string words;
    for (std::size_t k = from; k < to; ++k) words += (k > from ? " " : "") + t_[k].text;
    std::string message = t_[from].kind == Tok::End
                              ? "the instruction ends too early: " + expected
                              : (t_[from].kind == Tok::Other ? "unexpected character '" + t_[from].text + "'"
                                                             : "not understood: '" + words + "'") +
                                    "; " + expected;
    failed_ = true;
    diagnostics_.report(DiagId::InstructionSyntax, range(from, to), message);
  }

  // ------------------------------------------------------------ numbers
  // An ordinal word or "2nd".
  std::optional<int> ordinal() {
    if (peek().kind == Tok::Number && peek().ordinal) return static_cast<int>(t_[pos_++].value);
    if (peek().kind == Tok::Word)
      if (auto n = ordinalWordValue(peek().text)) {
        ++pos_;
        return *n;
      }
    return std::nullopt;
  }
  std::optional<int> cardinal() {
    if (peek().kind == Tok::Number && !peek().ordinal) return static_cast<int>(t_[pos_++].value);
    if (word("one") && !nounStartsAt(1)) return std::nullopt;  // "the next one": anaphora, not a count
    if (peek().kind == Tok::Word && !word("a") && !word("an"))
      if (auto n = cardinalWord(peek().text)) {
        ++pos_;
        return *n;
      }
    return std::nullopt;
  }

  // ------------------------------------------------------------ targets
  // Whether a noun of a target starts here (a junction or a feature noun, "one", "end of the road").
  bool nounStarts() const { return nounStartsAt(0); }
  bool nounStartsAt(std::size_t k) const {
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

  void countsFeature(Target& out, ir::Feature feature) {
    out.feature = feature;
    context_.last_feature = feature;
    context_.last_kind = ir::JunctionKind::Unknown;
  }

  // The noun of a target: a junction noun, a feature ("light", "traffic lights", "set of lights",
  // "stop sign", "T-junction", "the end of the road"), or "one" / nothing ("the third one", "at the
  // third"): what was counted last. False with an error.
  bool noun(Target& out, bool want_plural, bool elided_ok) {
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

  // A word that would start a landmark's name (so the noun was not elided: "the first church").
  bool isLandmarkWord() const { return peek().kind == Tok::Word && !isReserved(peek().text); }

  // A landmark: one to three words that are not part of the vocabulary; size words left out ("the
  // big church" is the church). Empty (and an error) when none is there.
  std::string landmarkName(std::size_t& first) {
    while (peek().kind == Tok::Word && isLandmarkAdjective(peek().text)) ++pos_;
    first = pos_;
    std::string name;
    // "stop" ends a name too ("the bus stop").
    while (peek().kind == Tok::Word && (!isReserved(peek().text) || (pos_ > first && word("stop"))) &&
           pos_ - first < 3) {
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

  // After "at", "after", "past": which junction.
  std::optional<Target> target(std::size_t anchor_start) {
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

  // "on your left", "on the corner", "on the right-hand side", "there": where something is.
  void skipSidePhrase() {
    if ((word("on") || word("to")) && (word("your", 1) || word("the", 1)) &&
        (word("left", 2) || word("right", 2) || word("corner", 2) || word("right-hand", 2) || word("left-hand", 2))) {
      pos_ += 3;
      accept("side");
    }
  }

  // "at ...", "after ...", "past ...", "until ...": nullopt without consuming anything when none
  // starts here. `approach`: the verb sends the car somewhere ("head to the corner").
  std::optional<Anchor> anchor(bool exit_phrase, bool straight, bool approach = false) {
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

  // ------------------------------------------------------------ maneuvers
  bool exitNumber(Phrase& p, std::size_t start) {
    p.action = ir::Action::Exit;
    p.exit_range = range(start, pos_);
    return true;
  }
  bool side(Phrase& p) {
    while (word("sharp") || word("hard") || word("quick") || word("immediate") || word("tight")) ++pos_;
    if (accept("left"))
      p.action = ir::Action::Left;
    else if (accept("right"))
      p.action = ir::Action::Right;
    else
      return false;
    return true;
  }
  bool uturn() {
    if (accept("u-turn") || accept("uturn") || accept("u-turns") || accept("u-ey") || accept("u-ie") || accept("u-y"))
      return true;
    if (word("u") && word("turn", 1)) {
      pos_ += 2;
      return true;
    }
    return false;
  }
  // What people put before a maneuver: "ok so", "now", "you'll want to", "you need to", "it's your".
  void fillers() {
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
  // "a left", "the second right", "another left", "your first turning on the right": the object of
  // take/make/hang, or a clause of its own ("then a right"). `take`: ordinals and exits allowed.
  bool turnObject(Phrase& p, bool take, std::size_t start) {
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
      syntaxError(article ? number_at : pos_,
                  take ? "expected 'a left', 'a right', 'a U-turn', 'the Nth exit' or 'exit N'"
                       : "expected 'a left', 'a right' or 'a U-turn'");
      return false;
    }
    return true;
  }
  // "street", "st", "avenue", ... at peek(k): the end of a road's name.
  bool streetKind(std::size_t k) const {
    for (const char* w : {"st", "street", "avenue", "ave", "road", "rd", "boulevard", "blvd", "lane", "drive"})
      if (word(w, k)) return true;
    return false;
  }

  // Whether an elliptic maneuver starts here: "a right", "the second left", "another left", "2nd left".
  bool ellipsisStarts() const {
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
  // "go two blocks", "for three blocks": N (0 when none is written here).
  int blocks() {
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
  // The maneuver words; false with an error (failed_) or without consuming (nothing matched).
  bool maneuver(Phrase& p) {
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
      // Two branches are empty on purpose: "follow the road" and "bear left" (side()) have their action.
      if (p.along) {  // NOLINT(bugprone-branch-clone)
      } else if (verb == "carry") {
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

  // "stop in front of the pharmacy", "stop just past the post office", "stop halfway down the block",
  // "park on the right": where the drive ends, when it is not a junction.
  bool stopPlace(Phrase& p) {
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

  // Hedges and conditions: a careful passenger asks back.
  bool refuseHedges() {
    for (std::size_t k = pos_; k < t_.size() && t_[k].kind != Tok::End; ++k) {
      if (t_[k].kind == Tok::Other) return true;  // the syntax error says it better
      const std::string& w = t_[k].text;
      std::string why;
      if (w == "wait" || w == "sorry" || w == "actually" || w == "scratch" || w == "oops")
        why = "the directions correct themselves ('" + w + "'); give the corrected route alone";
      else if (w == "if" || w == "unless")
        why = "a conditional maneuver ('" + w + " ...') is not planned ahead; give the route to take";
      else if (w == "or" && k > pos_)
        why = "'or' leaves the choice open; say one maneuver at one junction";
      else if (w == "think" || w == "maybe" || w == "probably" || w == "guess" || w == "perhaps")
        why = "the directions say they are unsure ('" + w + "'); confirm the route";
      else if (w == "somewhere" || (w == "about" && !(k > 0 && t_[k - 1].text == "round")) || w == "roughly" ||
               w == "approximately")
        why = "'" + w + "' names no junction; say which one";
      else if ((w == "few" || w == "couple" || w == "bit" || w == "while" || w == "several") && k > pos_)
        why = "'a " + w + "' is not a number of junctions; say how many";
      else if (w == "don't" || w == "dont" || w == "not" || w == "never")
        why = "a maneuver not to make does not say which one to make; say the maneuver";
      if (!why.empty()) {
        builder_.refuse(range(k, k + 1), why);
        failed_ = true;
        return false;
      }
    }
    return true;
  }

  // ------------------------------------------------------------ clauses
  void anchorWithExtras(std::vector<Anchor>& anchors, Anchor a) {
    for (auto& extra : extra_before_) anchors.push_back(extra);
    extra_before_.clear();
    anchors.push_back(std::move(a));
  }

  bool clause() {
    std::size_t start = pos_;
    if (!refuseHedges()) return false;
    Phrase p;
    std::vector<Anchor> anchors;
    fillers();
    if (at(Tok::End) || chatterOnly()) {  // "From here,", "It's easy:"
      noteUnused(start, "no maneuver: words around the directions");
      pos_ = t_.size() - 1;
      return true;
    }
    // "... and the one after": the same maneuver again at the next one.
    if (word("the") && (word("one", 1) || (word("next", 1) && word("one", 2))) && builder_.lastAction()) {
      std::size_t from = pos_;
      auto tg = target(from);
      if (!tg) return false;
      if (!at(Tok::End)) {
        syntaxError(pos_, "expected the end of the clause after '" + t_[from].text + " ...'");
        return false;
      }
      Anchor a;
      a.target = *tg;
      a.range = range(from, pos_);
      p.matched = true;
      p.action = *builder_.lastAction();
      p.range = p.clause_range = range(from, pos_);
      return builder_.add(p, {a});
    }
    while (auto a = anchor(false, false)) anchorWithExtras(anchors, *a);
    if (failed_) return false;
    std::size_t maneuver_at = pos_;
    if (!anchors.empty() && at(Tok::End)) {  // "at the second junction, turn left": the place comes first
      for (const Anchor& a : anchors)
        if (a.relation == Anchor::At) {
          if (!builder_.approach(a)) return false;
        } else {
          Phrase pass;
          pass.matched = true;
          pass.skip = true;
          pass.range = pass.clause_range = range(start, pos_);
          if (!builder_.add(pass, {a})) return false;
        }
      return true;
    }
    if (!maneuver(p)) {
      if (!failed_)
        syntaxError(maneuver_at, anchors.empty()
                                     ? "expected a maneuver: 'turn left', 'turn right', 'go straight', 'make a "
                                       "U-turn', 'take the second exit' or 'stop'"
                                     : "expected a maneuver after the junction: 'turn left', 'go straight', ...");
      return false;
    }
    maneuver_seen_ = true;
    if (p.stop && !stopPlace(p)) return false;
    if (t_[maneuver_at].text == "cross" && peek().kind != Tok::End) {  // "cross the next junction"
      accept("over");
      std::size_t at = pos_;
      auto tg = target(at);
      if (!tg) return false;
      Anchor a;
      a.target = *tg;
      a.range = range(at, pos_);
      anchorWithExtras(anchors, a);
    }
    if (p.skip && !word("past") && peek().kind == Tok::Word) {
      // "skip the first junction", "pass two junctions", "pass the bus stop": the target follows.
      auto tg = target(maneuver_at);
      if (!tg) return false;
      Anchor a;
      a.relation = Anchor::After;
      a.target = *tg;
      a.range = range(maneuver_at, pos_);
      anchorWithExtras(anchors, a);
    }
    bool street_name = false;
    for (;;) {
      bool straight = p.action == ir::Action::Straight && !p.skip && !p.stop;
      if (auto a = anchor(p.action == ir::Action::Exit, straight, p.along || p.action == ir::Action::Straight)) {
        anchorWithExtras(anchors, *a);
        continue;
      }
      if (failed_) return false;
      if (word("for") || (p.skip && word("through"))) {
        std::size_t for_at = pos_++;
        accept("the");
        accept("next");
        if (int n = blocks()) {
          p.blocks = n;
          continue;
        }
        auto n = cardinal();
        accept("more");
        accept("further");
        bool plural = false;
        ir::JunctionKind kind = ir::JunctionKind::Unknown;
        if (!n || peek().kind != Tok::Word || !isJunctionNoun(peek().text, kind, plural)) {
          syntaxError(for_at, "expected 'for N junctions'");
          return false;
        }
        ++pos_;
        p.count = *n;
        p.count_range = range(for_at, pos_);
        continue;
      }
      if (accept("twice")) {
        p.repeat = 2;
        continue;
      }
      // "go three lights and turn left": straight on through them
      if (p.action == ir::Action::Straight && !p.stop && (peek().kind == Tok::Number || cardinalWord(peek().text)) &&
          !word("a") && !word("an") && nounStartsAt(1)) {
        std::size_t from = pos_;
        auto tg = target(from);
        if (!tg) return false;
        Anchor a;
        a.relation = Anchor::After;
        a.at_each = true;
        a.target = *tg;
        a.range = range(from, pos_);
        anchorWithExtras(anchors, a);
        p.skip = true;
        continue;
      }
      if (auto n = cardinal(); n && accept("times")) {
        p.repeat = *n;
        continue;
      }
      if (int n = blocks(); n && p.action == ir::Action::Straight) {
        p.blocks = n;
        continue;
      }
      if (accept("there") || accept("again") || accept("here")) continue;
      // "turn left onto Elm Street", "right into the high street": the road's name, not a junction.
      if ((word("onto") || word("into")) && (peek(1).kind == Tok::Word || peek(1).kind == Tok::Number)) {
        std::size_t from = pos_;
        while (peek().kind == Tok::Word || peek().kind == Tok::Number) ++pos_;
        noteUnused(from, "the name of the road turned into: not checked against the map");
        street_name = true;
        continue;
      }
      if (word("on") && (peek(1).kind == Tok::Word || peek(1).kind == Tok::Number) && !word("the", 1)) {
        // "turn right on Main Street", "on 5th Avenue"
        std::size_t from = pos_, k = pos_ + 1;
        while (k < t_.size() && k < pos_ + 5 && (t_[k].kind == Tok::Word || t_[k].kind == Tok::Number) &&
               !(t_[k].text == "street" || t_[k].text == "road" || t_[k].text == "avenue" || t_[k].text == "lane" ||
                 t_[k].text == "boulevard" || t_[k].text == "drive"))
          ++k;
        if (k < t_.size() && t_[k].kind == Tok::Word &&
            (t_[k].text == "street" || t_[k].text == "road" || t_[k].text == "avenue" || t_[k].text == "lane" ||
             t_[k].text == "boulevard" || t_[k].text == "drive")) {
          pos_ = k + 1;
          noteUnused(from, "the name of the road: not checked against the map");
          street_name = true;
          continue;
        }
        // "go north on Elm for two blocks": one or two name words, then the clause goes on.
        std::size_t n = 1;
        while (n < 3 && peek(n).kind == Tok::Word && !isReserved(peek(n).text) && !nearVocabulary(peek(n).text)) ++n;
        if (n > 1 && (peek(n).kind != Tok::Word || isReserved(peek(n).text)) && !word("reaching", 1)) {
          pos_ += n;
          noteUnused(from, "the name of the road: not checked against the map");
          street_name = true;
          continue;
        }
      }
      if (word("when") && (word("it's", 1) || word("safe", 1) || (word("it", 1) && word("is", 2)))) {
        std::size_t from = pos_;
        while (peek().kind == Tok::Word) ++pos_;
        noteUnused(from, "a caution, not a place");
        continue;
      }
      std::size_t before_side = pos_;
      skipSidePhrase();
      if (pos_ != before_side) continue;
      break;
    }
    (void)street_name;
    if (context_.after_leaving) {
      context_.after_leaving = false;
      bool placed = p.counted > 0 || p.blocks > 0 || !anchors.empty() || builder_.hasPending();
      if (!placed && p.action != ir::Action::Straight) {
        builder_.refuse(range(maneuver_at, pos_),
                        "after leaving a car park or a driveway a bare turn may be the turn onto the road, not at a "
                        "junction; say 'turn " +
                            std::string(ir::actionName(p.action)) + " at the first junction'");
        return false;
      }
    }
    // "go through the next two lights", "drive through two junctions": straight on at each.
    if (p.action == ir::Action::Straight && !p.skip && !p.stop)
      for (Anchor& a : anchors)
        if (a.relation == Anchor::At && (a.target.kind == Target::Count || a.target.kind == Target::FirstCount)) {
          a.relation = Anchor::After;
          a.at_each = true;
          p.skip = true;
        }
    // "go straight past the first junction": straight on through it, nothing more.
    if (p.action == ir::Action::Straight && !p.skip && !anchors.empty() && anchors.back().relation == Anchor::After &&
        anchors.back().past && p.count == 0 &&
        std::none_of(anchors.begin(), anchors.end(), [](const Anchor& a) { return a.relation == Anchor::At; }))
      p.skip = true;
    if (!separatorAt(pos_)) {
      syntaxError(pos_, anchors.empty() && p.action != ir::Action::Exit
                            ? "expected 'at the next junction', 'at the first junction', 'after ...', ',', 'then' or "
                              "the end"
                            : "expected ',', 'then', 'and' or the end of the instruction");
      return false;
    }
    p.clause_range = range(start, pos_);
    // "keep going until the T-junction", "head to the corner": the next maneuver is there.
    auto until =
        std::find_if(anchors.begin(), anchors.end(), [](const Anchor& a) { return a.relation == Anchor::Until; });
    if (until != anchors.end()) {
      if (p.action != ir::Action::Straight || p.skip || p.stop || p.count > 0 || p.blocks > 0) {
        builder_.refuse(until->range,
                        "this sends the car somewhere, and the clause also does something else; say where the turn "
                        "is ('turn left at the lights')");
        return false;
      }
      for (const Anchor& a : anchors)
        if (&a != &*until) {
          if (a.relation == Anchor::At) {
            builder_.refuse(a.range, "the car is sent to two places in one clause; name one of them");
            return false;
          }
          Phrase pass;
          pass.matched = true;
          pass.skip = true;
          pass.range = pass.clause_range = a.range;
          if (!builder_.add(pass, {a})) return false;
        }
      return builder_.approach(*until);
    }
    if (p.along && anchors.empty() && p.blocks == 0) {  // "go down this road": nothing at a junction
      noteUnused(start, "driving along the road: no junction named");
      return true;
    }
    if (!builder_.add(p, anchors)) return false;
    for (const Seen& seen : sightings_) builder_.sight(seen.landmark, false, seen.range);
    return true;
  }

  // A clause of chatter: "it's easy", "ok", "right so".
  bool chatterOnly() const {
    for (std::size_t k = pos_; k < t_.size() && t_[k].kind != Tok::End; ++k)
      if (!(t_[k].kind == Tok::Word &&
            (t_[k].text == "it's" || t_[k].text == "easy" || t_[k].text == "simple" || t_[k].text == "ok" ||
             t_[k].text == "okay" || t_[k].text == "so" || t_[k].text == "well" || t_[k].text == "sure" ||
             t_[k].text == "alright" || t_[k].text == "here" || t_[k].text == "from" || t_[k].text == "really" ||
             t_[k].text == "quite")))
        return false;
    return true;
  }

  void noteUnused(std::size_t from, std::string why) {
    if (!context_.report) return;
    SourceRange r = range(from, pos_);
    std::string text;
    for (std::size_t k = from; k < pos_; ++k) text += (k > from ? " " : "") + t_[k].text;
    context_.report->unused.push_back({text, r, std::move(why)});
  }

  const std::vector<Token>& t_;
  FileId file_;
  DiagnosticEngine& diagnostics_;
  Builder& builder_;
  ClauseContext& context_;
  std::vector<Anchor> extra_before_;
  struct Seen {
    std::string landmark;
    SourceRange range;
  };
  std::vector<Seen> sightings_;  // "with the bank on the corner": reported after the clause's step
  std::size_t pos_ = 0;
  bool failed_ = false;
  bool maneuver_seen_ = false;
};

}  // namespace

bool parseActionClause(const std::vector<Token>& tokens, FileId file, DiagnosticEngine& diagnostics, Builder& builder,
                       ClauseContext& context) {
  Parser parser(tokens, file, diagnostics, builder, context);
  return parser.run();
}

}  // namespace humanav::frontend::instruction
