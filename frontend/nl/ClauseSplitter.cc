#include "frontend/nl/ClauseSplitter.h"

#include <algorithm>

#include "frontend/nl/Lexicon.h"

namespace humanav::frontend::instruction {

namespace {

bool isWord(const std::vector<Token>& t, std::size_t k, std::string_view w) {
  return k < t.size() && t[k].kind == Tok::Word && t[k].text == w;
}

bool oneOf(std::string_view word, std::initializer_list<std::string_view> words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

bool isGerund(const Token& token) {
  return token.kind == Tok::Word && token.text.size() > 4 && token.text.ends_with("ing") &&
         oneOf(token.text, {"turning", "taking", "making", "going", "heading", "hanging", "bearing", "stopping"});
}

// The number of tokens of the separator that starts at k (0 when none does).
std::size_t separatorLength(const std::vector<Token>& t, std::size_t k) {
  const Token& tok = t[k];
  if (tok.kind == Tok::Comma || tok.kind == Tok::Semicolon || tok.kind == Tok::Period) return 1;
  if (tok.kind != Tok::Word) return 0;
  if (oneOf(tok.text, {"then", "finally", "afterwards", "afterward", "lastly", "and", "but"})) return 1;
  // "after that" separates, but "the one after that" and "the second junction after that." (at the
  // end of a clause) are anchors.
  if (tok.text == "after" && (isWord(t, k + 1, "that") || isWord(t, k + 1, "this") || isWord(t, k + 1, "which"))) {
    bool clause_start = k == 0 || t[k - 1].kind != Tok::Word || separatorLength(t, k - 1) > 0;
    const Token& next = t[std::min(k + 2, t.size() - 1)];
    bool clause_end = next.kind != Tok::Word && next.kind != Tok::Number;
    if (!clause_start && (isWord(t, k - 1, "one") || clause_end)) return 0;
    return 2;
  }

  if (tok.text == "before" && k + 1 < t.size() && isGerund(t[k + 1])) return 1;  // "before turning right"
  return 0;
}

// "left left right": two turns in a row, no separator between them.
bool splitsBefore(const std::vector<Token>& t, std::size_t k) {
  const Token& tok = t[k];
  if (k == 0 || tok.kind != Tok::Word) return false;
  bool turn = tok.text == "left" || tok.text == "right" || tok.text == "straight";
  bool after_turn = isWord(t, k - 1, "left") || isWord(t, k - 1, "right") || isWord(t, k - 1, "straight");
  return turn && after_turn && !(isWord(t, k + 1, "after") || isWord(t, k + 1, "past") || isWord(t, k + 1, "at"));
}

// Whether words [k, end) contain the phrase.
bool hasPhrase(const std::vector<Token>& t, std::size_t begin, std::size_t end,
               std::initializer_list<std::string_view> phrase) {
  for (std::size_t k = begin; k + phrase.size() <= end; ++k) {
    std::size_t i = 0;
    for (auto w : phrase) {
      if (!isWord(t, k + i, w)) break;
      ++i;
    }
    if (i == phrase.size()) return true;
  }
  return false;
}

ClauseKind classify(const std::vector<Token>& t, Clause& c) {
  std::size_t b = c.begin, e = c.end;
  auto first = [&](std::size_t k) -> std::string_view {
    return b + k < e && t[b + k].kind == Tok::Word ? std::string_view(t[b + k].text) : "";
  };
  // Orientation at the start: where the car faces before the first junction.
  if (hasPhrase(t, b, e, {"so", "that"}) || hasPhrase(t, b, e, {"behind", "you"}) ||
      hasPhrase(t, b, e, {"your", "back", "to"}) || first(0) == "face" || first(0) == "facing" ||
      first(0) == "orient" ||
      (oneOf(first(0), {"head", "go", "drive"}) && oneOf(first(1), {"north", "south", "east", "west"}) && e - b == 2))
    return ClauseKind::Orientation;
  // "make a right out of the parking lot": the turn onto the road, not at a junction.
  if (hasPhrase(t, b, e, {"out", "of"}) && !hasPhrase(t, b, e, {"out", "of", "the", "roundabout"})) {
    c.leaves_a_place = true;
    c.leaves_here = hasPhrase(t, b, e, {"out", "of", "here"}) || hasPhrase(t, b, e, {"out", "of", "there"});
    return ClauseKind::Orientation;
  }
  if ((oneOf(first(0), {"leave", "exit"}) && oneOf(first(1), {"the", "this", "our", "my"}) &&
       oneOf(first(2), {"car", "parking", "driveway", "garage", "lot", "hotel", "station"})) ||
      (oneOf(first(0), {"pull", "back"}) && first(1) == "out")) {
    c.leaves_a_place = true;
    return ClauseKind::Orientation;
  }
  // Road following: the road bends, the car stays on it; not a maneuver at a junction.
  if (hasPhrase(t, b, e, {"as", "it"}) || hasPhrase(t, b, e, {"follow", "the", "road"}) ||
      hasPhrase(t, b, e, {"follow", "it"}) || hasPhrase(t, b, e, {"follow", "this"}) ||
      hasPhrase(t, b, e, {"follow", "this", "road"}) || hasPhrase(t, b, e, {"following", "the", "road"}) ||
      hasPhrase(t, b, e, {"stay", "on", "this", "road"}) || hasPhrase(t, b, e, {"stay", "on", "the", "road"}))
    return ClauseKind::RoadFollowing;
  // Arrival: the drive ends here.
  if (hasPhrase(t, b, e, {"you", "have", "arrived"}) || hasPhrase(t, b, e, {"you've", "arrived"}) ||
      hasPhrase(t, b, e, {"you're", "there"}) || hasPhrase(t, b, e, {"you", "are", "there"}) ||
      hasPhrase(t, b, e, {"your", "destination"}) || hasPhrase(t, b, e, {"you", "can", "park"}))
    return ClauseKind::Arrival;
  // Descriptions: what the car passes or will see.
  if (oneOf(first(0), {"passing", "there's"}) || (first(0) == "where" && first(1) != "you") ||
      (first(0) == "there" && oneOf(first(1), {"is", "are"})) || hasPhrase(t, b, e, {"you'll", "see"}) ||
      hasPhrase(t, b, e, {"you", "will", "see"}) || hasPhrase(t, b, e, {"you'll", "pass"}) ||
      hasPhrase(t, b, e, {"you", "will", "pass"}) ||
      (hasPhrase(t, b, e, {"you", "see"}) && !hasPhrase(t, b, e, {"until", "you", "see"}) &&
       !hasPhrase(t, b, e, {"till", "you", "see"})) ||
      hasPhrase(t, b, e, {"will", "be"}) || (first(0) == "with" && !hasPhrase(t, b, e, {"behind"})) ||
      ((first(0) == "the" || first(0) == "it's" || first(0) == "our" || first(0) == "it") &&
       (hasPhrase(t, b, e, {"is", "on"}) || hasPhrase(t, b, e, {"is", "the"}) || hasPhrase(t, b, e, {"is", "right"}) ||
        hasPhrase(t, b, e, {"are", "on"}))))
    return ClauseKind::Description;
  return ClauseKind::Action;
}

}  // namespace

std::string_view clauseKindName(ClauseKind kind) {
  switch (kind) {
    case ClauseKind::Action: return "action";
    case ClauseKind::Orientation: return "orientation";
    case ClauseKind::RoadFollowing: return "road following";
    case ClauseKind::Description: return "description";
    case ClauseKind::Arrival: return "arrival";
  }
  return "action";
}

std::vector<Clause> splitClauses(const std::vector<Token>& tokens) {
  std::vector<Clause> out;
  std::size_t begin = 0;
  std::size_t k = 0;
  while (k < tokens.size()) {
    if (k > begin && tokens[k].kind != Tok::End && splitsBefore(tokens, k)) {
      Clause c;
      c.begin = begin;
      c.end = k;
      c.kind = classify(tokens, c);
      out.push_back(c);
      begin = k;
    }
    std::size_t length = tokens[k].kind == Tok::End ? 1 : separatorLength(tokens, k);
    if (length == 0) {
      ++k;
      continue;
    }
    if (k > begin) {
      Clause c;
      c.begin = begin;
      c.end = k;
      c.kind = classify(tokens, c);
      out.push_back(c);
    }
    k += length;
    begin = k;
  }
  return out;
}

std::size_t firstUnsafeWord(const std::vector<Token>& t, std::size_t begin, std::size_t end) {
  for (std::size_t k = begin; k < end; ++k) {
    if (t[k].kind == Tok::Number) return k;
    if (t[k].kind != Tok::Word) continue;
    const std::string& w = t[k].text;
    // "on your left", "on the right", "on the corner", "to your left": where a landmark is.
    if ((w == "on" || w == "to") && k + 2 < end && (isWord(t, k + 1, "your") || isWord(t, k + 1, "the")) &&
        (isWord(t, k + 2, "left") || isWord(t, k + 2, "right") || isWord(t, k + 2, "corner"))) {
      k += 2;
      continue;
    }
    if ((w == "right" || w == "just") && (isWord(t, k + 1, "there") || isWord(t, k + 1, "here"))) {
      ++k;  // "right there on the corner"
      continue;
    }
    bool plural = false;
    ir::JunctionKind kind;
    if (oneOf(w, {"once",     "when",  "as",     "if",    "unless", "turn",      "turning", "left", "right",
                  "straight", "exit",  "u-turn", "uturn", "next",   "following", "after",   "past", "until",
                  "till",     "block", "blocks", "twice", "again",  "another",   "stop"}) ||
        isJunctionNoun(w, kind, plural) || featureNoun(w, plural) || (ordinalWordValue(w).has_value()) ||
        (cardinalWord(w).has_value() && w != "a" && w != "an"))
      return k;
  }
  return end;
}

}  // namespace humanav::frontend::instruction
