// The clause parser (frontend/nl/ClauseParser.h): one clause, a maneuver with anchors before or
// after it. The rules are declared in ClauseRules.h; this file holds the entry point, the token and
// number rules, the clause rule that puts anchors and maneuver together, and the hedges refused.
#include "frontend/nl/ClauseParser.h"

#include "frontend/nl/ClauseRules.h"

namespace humanav::frontend::instruction {

bool ClauseParser::run() {
  if (!clause()) return false;
  if (!at(Tok::End)) {
    syntaxError(pos_, "expected ',', 'then', 'and' or the end of the instruction before this");
    return false;
  }
  return true;
}

bool ClauseParser::accept(std::string_view w) {
  if (!word(w)) return false;
  ++pos_;
  return true;
}

bool ClauseParser::separatorAt(std::size_t k) const {
  const Token& tok = t_[std::min(k, t_.size() - 1)];
  if (tok.kind == Tok::Comma || tok.kind == Tok::Semicolon || tok.kind == Tok::Period || tok.kind == Tok::End)
    return true;
  if (tok.kind != Tok::Word) return false;
  return tok.text == "then" || tok.text == "finally" || tok.text == "afterwards" || tok.text == "and" ||
         tok.text == "lastly";
}

void ClauseParser::skipSeparators() {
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

void ClauseParser::syntaxError(std::size_t from, const std::string& expected) {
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

std::optional<int> ClauseParser::ordinal() {
  if (peek().kind == Tok::Number && peek().ordinal) return static_cast<int>(t_[pos_++].value);
  if (peek().kind == Tok::Word)
    if (auto n = ordinalWordValue(peek().text)) {
      ++pos_;
      return *n;
    }
  return std::nullopt;
}

std::optional<int> ClauseParser::cardinal() {
  if (peek().kind == Tok::Number && !peek().ordinal) return static_cast<int>(t_[pos_++].value);
  if (word("one") && !nounStartsAt(1)) return std::nullopt;  // "the next one": anaphora, not a count
  if (peek().kind == Tok::Word && !word("a") && !word("an"))
    if (auto n = cardinalWord(peek().text)) {
      ++pos_;
      return *n;
    }
  return std::nullopt;
}

bool ClauseParser::refuseHedges() {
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

void ClauseParser::anchorWithExtras(std::vector<Anchor>& anchors, Anchor a) {
  for (auto& extra : extra_before_) anchors.push_back(extra);
  extra_before_.clear();
  anchors.push_back(std::move(a));
}

bool ClauseParser::clause() {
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

bool ClauseParser::chatterOnly() const {
  for (std::size_t k = pos_; k < t_.size() && t_[k].kind != Tok::End; ++k)
    if (!(t_[k].kind == Tok::Word &&
          (t_[k].text == "it's" || t_[k].text == "easy" || t_[k].text == "simple" || t_[k].text == "ok" ||
           t_[k].text == "okay" || t_[k].text == "so" || t_[k].text == "well" || t_[k].text == "sure" ||
           t_[k].text == "alright" || t_[k].text == "here" || t_[k].text == "from" || t_[k].text == "really" ||
           t_[k].text == "quite")))
      return false;
  return true;
}

void ClauseParser::noteUnused(std::size_t from, std::string why) {
  if (!context_.report) return;
  SourceRange r = range(from, pos_);
  std::string text;
  for (std::size_t k = from; k < pos_; ++k) text += (k > from ? " " : "") + t_[k].text;
  context_.report->unused.push_back({text, r, std::move(why)});
}

bool parseActionClause(const std::vector<Token>& tokens, FileId file, DiagnosticEngine& diagnostics, Builder& builder,
                       ClauseContext& context) {
  ClauseParser parser(tokens, file, diagnostics, builder, context);
  return parser.run();
}

}  // namespace humanav::frontend::instruction
