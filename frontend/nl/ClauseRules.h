// The clause parser's rules (internal to frontend/nl/): one recursive-descent parser of an action
// clause, whose rules call each other. Declared here once; defined by what they read:
//   ClauseParser.cc     tokens, numbers, the clause itself and its hedges ("maybe", "if", "or")
//   ClauseAnchors.cc    where: "at the second light", "after the church", "until the T-junction",
//                       landmark names, "with the bank on the corner"
//   ClauseManeuvers.cc  what: "turn left", "take the second right", "then a right", "go two blocks"
//   ClauseStops.cc      where the drive ends: "stop in front of the pharmacy", "park on the right"
// The lexer, the lexicon, the splitter and the builder are apart (frontend/nl/Instruction.h).
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/nl/ClauseParser.h"
#include "frontend/nl/IrBuilder.h"
#include "frontend/nl/Lexer.h"
#include "frontend/nl/Lexicon.h"

namespace humanav::frontend::instruction {

class ClauseParser {
 public:
  ClauseParser(const std::vector<Token>& tokens, FileId file, DiagnosticEngine& diagnostics, Builder& builder,
               ClauseContext& context)
      : t_(tokens), file_(file), diagnostics_(diagnostics), builder_(builder), context_(context) {}

  bool run();

 private:
  // ------------------------------------------------------------ tokens (ClauseParser.cc)
  const Token& peek(std::size_t k = 0) const { return t_[std::min(pos_ + k, t_.size() - 1)]; }
  bool at(Tok kind) const { return peek().kind == kind; }
  bool word(std::string_view w, std::size_t k = 0) const { return peek(k).kind == Tok::Word && peek(k).text == w; }
  bool accept(std::string_view w);
  SourceRange range(std::size_t from, std::size_t to) const {  // tokens [from, to)
    if (to <= from) return {file_, t_[from].begin, t_[from].begin};
    return {file_, t_[from].begin, t_[to - 1].end};
  }
  bool separatorAt(std::size_t k) const;
  void skipSeparators();

  // Underlines the words from `from` to the end of the clause and says what was expected.
  void syntaxError(std::size_t from, const std::string& expected);

  // ------------------------------------------------------------ numbers (ClauseParser.cc)
  // An ordinal word or "2nd".
  std::optional<int> ordinal();
  std::optional<int> cardinal();

  // ------------------------------------------------------------ targets and anchors (ClauseAnchors.cc)
  // Whether a noun of a target starts here (a junction or a feature noun, "one", "end of the road").
  bool nounStarts() const { return nounStartsAt(0); }
  bool nounStartsAt(std::size_t k) const;

  void countsFeature(Target& out, ir::Feature feature);

  // The noun of a target: a junction noun, a feature ("light", "traffic lights", "set of lights",
  // "stop sign", "T-junction", "the end of the road"), or "one" / nothing ("the third one", "at the
  // third"): what was counted last. False with an error.
  bool noun(Target& out, bool want_plural, bool elided_ok);

  // A word that would start a landmark's name (so the noun was not elided: "the first church").
  bool isLandmarkWord() const { return peek().kind == Tok::Word && !isReserved(peek().text); }

  // A landmark: one to three words that are not part of the vocabulary; size words left out ("the
  // big church" is the church). Empty (and an error) when none is there.
  std::string landmarkName(std::size_t& first);

  // After "at", "after", "past": which junction.
  std::optional<Target> target(std::size_t anchor_start);

  // "on your left", "on the corner", "on the right-hand side", "there": where something is.
  void skipSidePhrase();

  // "at ...", "after ...", "past ...", "until ...": nullopt without consuming anything when none
  // starts here. `approach`: the verb sends the car somewhere ("head to the corner").
  std::optional<Anchor> anchor(bool exit_phrase, bool straight, bool approach = false);

  // ------------------------------------------------------------ maneuvers (ClauseManeuvers.cc; stopPlace:
  // ClauseStops.cc; refuseHedges: ClauseParser.cc)
  bool exitNumber(Phrase& p, std::size_t start);
  bool side(Phrase& p);
  bool uturn();
  // What people put before a maneuver: "ok so", "now", "you'll want to", "you need to", "it's your".
  void fillers();
  // "a left", "the second right", "another left", "your first turning on the right": the object of
  // take/make/hang, or a clause of its own ("then a right"). `take`: ordinals and exits allowed.
  bool turnObject(Phrase& p, bool take, std::size_t start);
  // "street", "st", "avenue", ... at peek(k): the end of a road's name.
  bool streetKind(std::size_t k) const;

  // Whether an elliptic maneuver starts here: "a right", "the second left", "another left", "2nd left".
  bool ellipsisStarts() const;
  // "go two blocks", "for three blocks": N (0 when none is written here).
  int blocks();
  // The maneuver words; false with an error (failed_) or without consuming (nothing matched).
  bool maneuver(Phrase& p);

  // "stop in front of the pharmacy", "stop just past the post office", "stop halfway down the block",
  // "park on the right": where the drive ends, when it is not a junction.
  bool stopPlace(Phrase& p);

  // Hedges and conditions: a careful passenger asks back.
  bool refuseHedges();

  // ------------------------------------------------------------ clauses (ClauseParser.cc)
  void anchorWithExtras(std::vector<Anchor>& anchors, Anchor a);

  bool clause();

  // A clause of chatter: "it's easy", "ok", "right so".
  bool chatterOnly() const;

  void noteUnused(std::size_t from, std::string why);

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

}  // namespace humanav::frontend::instruction
