// The instruction parser: clauses separated by ',', ';', '.', "then", "and", "after that",
// "finally"; each clause a maneuver with anchors before or after it. The Builder (InstructionBuilder.h)
// places the steps on junctions and refuses what cannot be driven. Over 600 lines because it is
// one recursive-descent parser whose rules call each other; the lexer and the builder are apart.
#include "frontend/Instruction.h"

#include <fmt/format.h>

#include <algorithm>

#include "frontend/InstructionBuilder.h"
#include "frontend/InstructionLexer.h"

namespace humanav::frontend {

using namespace instruction;

namespace {

bool isJunctionNoun(std::string_view w, ir::JunctionKind& kind, bool& plural) {
  plural = !w.empty() && w.back() == 's' && w != "crossroads";
  std::string_view stem = plural ? w.substr(0, w.size() - 1) : w;
  if (w == "crossroads") stem = "crossroad";
  if (stem == "junction")
    kind = ir::JunctionKind::Unknown;
  else if (stem == "intersection" || stem == "crossroad")
    kind = ir::JunctionKind::Intersection;
  else if (stem == "roundabout")
    kind = ir::JunctionKind::Roundabout;
  else
    return false;
  return true;
}

// Words that never belong to a landmark's name.
bool isReserved(std::string_view w) {
  static const std::vector<std::string_view> words = {"a",
                                                      "an",
                                                      "the",
                                                      "at",
                                                      "after",
                                                      "past",
                                                      "beyond",
                                                      "before",
                                                      "then",
                                                      "and",
                                                      "finally",
                                                      "turn",
                                                      "go",
                                                      "take",
                                                      "make",
                                                      "hang",
                                                      "left",
                                                      "right",
                                                      "straight",
                                                      "ahead",
                                                      "on",
                                                      "stop",
                                                      "exit",
                                                      "next",
                                                      "following",
                                                      "same",
                                                      "of",
                                                      "to",
                                                      "for",
                                                      "in",
                                                      "into",
                                                      "onto",
                                                      "from",
                                                      "by",
                                                      "with",
                                                      "it",
                                                      "that",
                                                      "this",
                                                      "there",
                                                      "way",
                                                      "back",
                                                      "around",
                                                      "again",
                                                      "please",
                                                      "until",
                                                      "till",
                                                      "when",
                                                      "you",
                                                      "road",
                                                      "street",
                                                      "end",
                                                      "last",
                                                      "u-turn",
                                                      "uturn",
                                                      "bear",
                                                      "keep",
                                                      "continue",
                                                      "drive",
                                                      "head",
                                                      "skip",
                                                      "pass",
                                                      "through",
                                                      "or",
                                                      "not",
                                                      "don't",
                                                      "dont",
                                                      "never",
                                                      "junction",
                                                      "junctions",
                                                      "intersection",
                                                      "intersections",
                                                      "roundabout",
                                                      "roundabouts",
                                                      "crossroads",
                                                      "crossroad",
                                                      "any",
                                                      "is",
                                                      "are"};
  for (auto r : words)
    if (r == w) return true;
  return cardinalWord(w).has_value() || ordinalWordValue(w).has_value();
}

// Optimal string alignment distance: an adjacent transposition ("nxet") costs one edit.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// A misspelt word of the vocabulary ("nxet", "jnuction") is not taken for a landmark's name.
std::optional<std::string_view> nearVocabulary(std::string_view w) {
  static const std::vector<std::string_view> words = {
      "next",      "first",        "second",        "third",      "fourth",      "fifth",      "junction",
      "junctions", "intersection", "intersections", "roundabout", "roundabouts", "crossroads", "following",
      "exit",      "left",         "right",         "straight",   "same"};
  if (w.size() > 40) return std::nullopt;
  for (auto v : words) {
    std::size_t limit = v.size() <= 5 ? 1 : 2;
    std::size_t d = editDistance(w, v);
    if (d > 0 && d <= limit) return v;
  }
  return std::nullopt;
}

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, FileId file, DiagnosticEngine& diagnostics, const InstructionLimits& limits)
      : t_(tokens), file_(file), diagnostics_(diagnostics), builder_(file, diagnostics, limits) {}

  std::optional<ir::ManeuverSequence> run() {
    skipSeparators();
    if (at(Tok::End)) {
      diagnostics_.report(DiagId::InstructionSyntax, range(0, 0),
                          "the instruction is empty; expected a maneuver such as 'turn left at the next junction'");
      return std::nullopt;
    }
    while (!at(Tok::End)) {
      if (!clause()) return std::nullopt;
      if (at(Tok::End)) break;
      std::size_t before = pos_;
      skipSeparators();
      if (pos_ == before) {
        syntaxError(pos_, "expected ',', 'then', 'and' or the end of the instruction before this");
        return std::nullopt;
      }
    }
    return builder_.finish(range(0, t_.size() - 1));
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
    if (peek().kind == Tok::Word && !word("a") && !word("an"))
      if (auto n = cardinalWord(peek().text)) {
        ++pos_;
        return *n;
      }
    return std::nullopt;
  }

  // ------------------------------------------------------------ targets
  // After "at", "after", "past": which junction. `relation_at`: the junction of a maneuver.
  std::optional<Target> target(std::size_t anchor_start) {
    Target tg;
    std::size_t start = pos_;
    bool the = accept("the");
    ir::JunctionKind kind = ir::JunctionKind::Unknown;
    bool plural = false;
    auto noun = [&](Target& out, bool want_plural) -> bool {
      if (peek().kind == Tok::Word && isJunctionNoun(peek().text, kind, plural)) {
        if (plural != want_plural && !(want_plural && out.n == 1)) {
          syntaxError(pos_, want_plural ? "expected a plural ('junctions') after a number"
                                        : "expected 'junction', 'intersection' or 'roundabout' (one of them)");
          return false;
        }
        out.junction = kind;
        ++pos_;
        return true;
      }
      if (peek().kind == Tok::Word)
        if (auto near = nearVocabulary(peek().text)) {
          syntaxError(pos_, "did you mean '" + std::string(*near) + "'?");
          return false;
        }
      syntaxError(pos_, "expected 'junction', 'intersection' or 'roundabout'");
      return false;
    };
    if (accept("same")) {
      tg.kind = Target::Same;
      if (!noun(tg, false)) return std::nullopt;
    } else if (accept("next") || accept("following")) {
      if (auto n = cardinal()) {
        tg.kind = Target::Count;
        tg.n = *n;
        if (!noun(tg, true)) return std::nullopt;
      } else {
        tg.kind = Target::Next;
        if (!noun(tg, false)) return std::nullopt;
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
        if (!noun(tg, true)) return std::nullopt;
      } else {
        tg.kind = Target::Nth;
        tg.n = *n;
        if (!noun(tg, false)) return std::nullopt;
      }
    } else if (auto count = cardinal()) {
      tg.kind = Target::Count;
      tg.n = *count;
      if (!noun(tg, true)) return std::nullopt;
    } else if (!the && (accept("a") || accept("an"))) {  // "skip a junction"
      tg.kind = Target::Count;
      tg.n = 1;
      if (!noun(tg, true)) return std::nullopt;
    } else if (peek().kind == Tok::Word && isJunctionNoun(peek().text, kind, plural) && !plural) {
      ++pos_;
      tg.junction = kind;
      if (peek().kind == Tok::Number && !peek().ordinal) {  // "junction 2"
        tg.kind = Target::Nth;
        tg.n = static_cast<int>(t_[pos_++].value);
      } else if (word("number") && peek(1).kind == Tok::Number) {
        pos_ += 1;
        tg.kind = Target::Nth;
        tg.n = static_cast<int>(t_[pos_++].value);
      } else {
        tg.kind = Target::Next;  // "at the roundabout": the next one
      }
    } else {
      // A landmark: one to three words that are not part of the vocabulary.
      std::size_t first = pos_;
      std::string name;
      // "stop" ends a name too ("the bus stop").
      while (peek().kind == Tok::Word && (!isReserved(peek().text) || (pos_ > first && word("stop"))) &&
             pos_ - first < 3) {
        if (auto near = nearVocabulary(peek().text)) {
          std::size_t at = pos_;
          syntaxError(at, "did you mean '" + std::string(*near) + "'?");
          return std::nullopt;
        }
        std::string w = peek().text;
        for (char& c : w)
          if (c == '-') c = '_';
        std::erase(w, '\'');
        name += (name.empty() ? "" : "_") + w;
        ++pos_;
      }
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
    tg.range = range(anchor_start, pos_);
    return tg;
  }

  // "at ...", "after ...", "past ...": nullopt without consuming anything when none starts here.
  std::optional<Anchor> anchor(bool exit_phrase, bool straight) {
    std::size_t start = pos_;
    Anchor a;
    if (word("at") || word("on") || (exit_phrase && (word("of") || word("off") || word("from"))) ||
        (straight && (word("through") || word("across")))) {
      if (word("on") && !(word("reaching", 1) || word("the", 1))) return std::nullopt;
      ++pos_;
      accept("reaching");
      a.relation = Anchor::At;
    } else if (word("when") || word("once")) {
      ++pos_;
      accept("you");
      if (!(accept("reach") || accept("get") || accept("come"))) {
        syntaxError(start, "expected 'when you reach the ...'");
        return std::nullopt;
      }
      accept("to");
      a.relation = Anchor::At;
    } else if (word("after") || word("past") || word("beyond")) {
      a.past = !word("after");
      ++pos_;
      a.relation = Anchor::After;
    } else if (word("before") || word("until") || word("till")) {
      ++pos_;
      builder_.refuse(range(start, pos_), "'" + t_[start].text +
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
  // The maneuver words; false with an error (failed_) or without consuming (nothing matched).
  bool maneuver(Phrase& p) {
    std::size_t start = pos_;
    auto side = [&]() -> bool {
      if (accept("left"))
        p.action = ir::Action::Left;
      else if (accept("right"))
        p.action = ir::Action::Right;
      else
        return false;
      return true;
    };
    auto uturn = [&]() -> bool {
      if (accept("u-turn") || accept("uturn") || accept("u-turns")) return true;
      if (word("u") && word("turn", 1)) {
        pos_ += 2;
        return true;
      }
      return false;
    };
    accept("please");
    accept("now");
    accept("just");
    if (uturn()) {
      p.action = ir::Action::UTurn;
    } else if (accept("turn")) {
      if (accept("to")) accept("the");
      if (side())
        accept("turn");
      else if (accept("around") || accept("round") || accept("back"))
        p.action = ir::Action::UTurn;
      else {
        syntaxError(pos_, "expected 'left', 'right' or 'around' after 'turn'");
        return false;
      }
    } else if (word("bear") || word("veer")) {
      ++pos_;
      if (!side()) {
        syntaxError(pos_, "expected 'left' or 'right' after '" + t_[start].text + "'");
        return false;
      }
    } else if (word("take") || word("make") || word("hang") || word("do") || word("have") || word("use") ||
               word("leave")) {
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
      bool article = accept("a") || accept("an") || accept("the");
      std::size_t number_at = pos_;
      if (uturn())
        p.action = ir::Action::UTurn;
      else if (side())
        accept("turn");
      else if (accept("any")) {
        if (!(accept("way") || accept("direction") || accept("road") || accept("exit"))) {
          syntaxError(pos_, "expected 'any way'");
          return false;
        }
        p.action = ir::Action::Any;
      } else if (take && (word("next") || word("following")) && (word("left", 1) || word("right", 1))) {
        ++pos_;
        side();  // "take the next left"
      } else if (auto n = ordinal(); n && take) {
        if (side()) {  // "take the second left": counted from where the car is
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
      } else {
        syntaxError(article ? number_at : pos_,
                    take ? "expected 'a left', 'a right', 'a U-turn', 'the Nth exit' or 'exit N'"
                         : "expected 'a left', 'a right' or 'a U-turn'");
        return false;
      }
    } else if (word("keep") || word("stay")) {
      ++pos_;
      if (accept("going") || accept("driving")) {
        if (!accept("straight") && !accept("ahead") && !accept("forward") && !accept("on")) {
        }
        p.action = ir::Action::Straight;
        accept("on");
        accept("ahead");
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
               word("cross")) {
      bool bare_ok = word("continue") || word("proceed") || word("carry") || word("cross");
      std::string verb = t_[pos_].text;
      ++pos_;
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
      } else if (side()) {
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
      } else if (bare_ok || word("through") || word("across")) {
        p.action = ir::Action::Straight;
      } else {
        syntaxError(pos_, "expected 'straight', 'left' or 'right' after '" + verb + "'");
        return false;
      }
    } else if (accept("straight")) {
      p.action = ir::Action::Straight;
      accept("on");
      accept("ahead");
    } else if (side()) {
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

  // ------------------------------------------------------------ clauses
  bool clause() {
    std::size_t start = pos_;
    Phrase p;
    std::vector<Anchor> anchors;
    while (auto a = anchor(false, false)) {
      anchors.push_back(*a);
      if (at(Tok::Comma)) ++pos_;
    }
    if (failed_) return false;
    std::size_t maneuver_at = pos_;
    if (!maneuver(p)) {
      if (!failed_)
        syntaxError(maneuver_at, anchors.empty()
                                     ? "expected a maneuver: 'turn left', 'turn right', 'go straight', 'make a "
                                       "U-turn', 'take the second exit' or 'stop'"
                                     : "expected a maneuver after the junction: 'turn left', 'go straight', ...");
      return false;
    }
    if (t_[maneuver_at].text == "cross" && word("the")) {  // "cross the next junction"
      std::size_t at = pos_;
      auto tg = target(at);
      if (!tg) return false;
      Anchor a;
      a.target = *tg;
      a.range = range(at, pos_);
      anchors.push_back(a);
    }
    if (p.skip && !word("past") && peek().kind == Tok::Word) {
      // "skip the first junction", "pass two junctions", "pass the bus stop": the target follows.
      auto tg = target(maneuver_at);
      if (!tg) return false;
      Anchor a;
      a.relation = Anchor::After;
      a.target = *tg;
      a.range = range(maneuver_at, pos_);
      anchors.push_back(a);
    }
    for (;;) {
      bool straight = p.action == ir::Action::Straight && !p.skip && !p.stop;
      if (auto a = anchor(p.action == ir::Action::Exit, straight)) {
        anchors.push_back(*a);
        continue;
      }
      if (failed_) return false;
      if (word("for") || (p.skip && word("through"))) {
        std::size_t for_at = pos_++;
        accept("the");
        accept("next");
        auto n = cardinal();
        bool plural = false;
        ir::JunctionKind kind = ir::JunctionKind::Unknown;
        if (!n || peek().kind != Tok::Word ||
            !(isJunctionNoun(peek().text, kind, plural) || word("blocks") || word("block"))) {
          syntaxError(for_at, "expected 'for N junctions'");
          return false;
        }
        ++pos_;
        p.count = *n;
        p.count_range = range(for_at, pos_);
        continue;
      }
      if (accept("there") || accept("again")) continue;
      break;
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
    return builder_.add(p, anchors);
  }

  const std::vector<Token>& t_;
  FileId file_;
  DiagnosticEngine& diagnostics_;
  Builder builder_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

}  // namespace

std::optional<ir::ManeuverSequence> compileInstruction(FileId file, const SourceManager& sources,
                                                       DiagnosticEngine& diagnostics, const InstructionLimits& limits) {
  std::string_view text = sources.text(file);
  if (text.size() > limits.max_bytes) {
    diagnostics.report(
        DiagId::LimitExceeded, {file, 0, 0},
        fmt::format("the instruction is {} bytes long; at most {} are read", text.size(), limits.max_bytes));
    return std::nullopt;
  }
  std::vector<Token> tokens = lex(text);
  Parser parser(tokens, file, diagnostics, limits);
  return parser.run();
}

}  // namespace humanav::frontend
