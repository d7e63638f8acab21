#include "frontend/nl/Lexicon.h"

#include <algorithm>
#include <array>
#include <vector>

namespace humanav::frontend::instruction {

namespace {

constexpr std::array<std::string_view, 13> kCardinals = {"zero",  "one",   "two",  "three", "four",   "five",  "six",
                                                         "seven", "eight", "nine", "ten",   "eleven", "twelve"};
constexpr std::array<std::string_view, 13> kOrdinals = {"zeroth", "first",    "second",  "third",  "fourth",
                                                        "fifth",  "sixth",    "seventh", "eighth", "ninth",
                                                        "tenth",  "eleventh", "twelfth"};

bool oneOf(std::string_view word, std::initializer_list<std::string_view> words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

}  // namespace

std::optional<int> cardinalWord(std::string_view word) {
  if (word == "a" || word == "an" || word == "single") return 1;
  for (std::size_t i = 0; i < kCardinals.size(); ++i)
    if (kCardinals[i] == word) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> ordinalWordValue(std::string_view word) {
  for (std::size_t i = 0; i < kOrdinals.size(); ++i)
    if (kOrdinals[i] == word) return static_cast<int>(i);
  return std::nullopt;
}

bool isJunctionNoun(std::string_view w, ir::JunctionKind& kind, bool& plural) {
  plural = !w.empty() && w.back() == 's' && w != "crossroads";
  std::string_view stem = plural ? w.substr(0, w.size() - 1) : w;
  if (w == "crossroads") stem = "crossroad";
  if (oneOf(stem, {"junction", "corner", "street", "turning", "turnoff", "turn-off", "cross-street", "crossing"}))
    kind = ir::JunctionKind::Unknown;
  else if (stem == "intersection" || stem == "crossroad")
    kind = ir::JunctionKind::Intersection;
  else if (stem == "roundabout")
    kind = ir::JunctionKind::Roundabout;
  else
    return false;
  return true;
}

std::optional<ir::Feature> featureNoun(std::string_view w, bool& plural) {
  plural = !w.empty() && w.back() == 's';
  std::string_view stem = plural ? w.substr(0, w.size() - 1) : w;
  if (oneOf(stem, {"light", "stoplight", "signal", "traffic-light"})) return ir::Feature::TrafficLight;
  if (oneOf(stem, {"t-junction", "t-intersection"}) || w == "t") {
    if (w == "t") plural = false;
    return ir::Feature::TJunction;
  }
  if (oneOf(stem, {"stop-sign"})) return ir::Feature::StopSign;
  return std::nullopt;
}

bool isReserved(std::string_view w) {
  static const std::vector<std::string_view> words = {
      "a",          "an",          "the",        "at",        "after",     "past",         "beyond",
      "before",     "then",        "and",        "finally",   "turn",      "go",           "take",
      "make",       "hang",        "left",       "right",     "straight",  "ahead",        "on",
      "stop",       "exit",        "next",       "following", "same",      "of",           "to",
      "for",        "in",          "into",       "onto",      "from",      "by",           "with",
      "it",         "that",        "this",       "there",     "way",       "back",         "around",
      "again",      "please",      "until",      "till",      "when",      "you",          "road",
      "end",        "last",        "u-turn",     "uturn",     "bear",      "keep",         "continue",
      "drive",      "head",        "skip",       "pass",      "through",   "or",           "not",
      "don't",      "dont",        "never",      "junction",  "junctions", "intersection", "intersections",
      "roundabout", "roundabouts", "crossroads", "crossroad", "any",       "is",           "are",
      "where",      "which",       "one",        "another",   "twice",     "your",         "lights",
      "light",      "traffic",     "where's",    "corner",    "block",     "blocks",       "will",
      "you'll",     "see",         "twice",      "if",        "unless",    "near",         "front",
      "just",       "street",      "streets",    "i",         "think",     "maybe",        "or",
      "pull",       "over",        "signs",      "sign",      "once",      "reach",        "get",
      "come",       "side",        "so",         "until",     "as",        "while"};
  for (auto r : words)
    if (r == w) return true;
  return cardinalWord(w).has_value() || ordinalWordValue(w).has_value();
}

bool isLandmarkAdjective(std::string_view w) {
  return oneOf(w, {"big", "large", "small", "little", "old", "new", "tall", "huge", "giant", "nice"});
}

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

}  // namespace humanav::frontend::instruction
