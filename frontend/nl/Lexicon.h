// The reader's vocabulary (frontend/nl/): which words name junctions and junction features, which
// words never belong to a landmark's name, number words, and the near-misses of the vocabulary
// ("nxet", "round about") that are pointed out instead of being taken for landmark names.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "ir/Maneuver.h"

namespace humanav::frontend::instruction {

// "junction(s)", "intersection(s)", "crossroads", "roundabout(s)", and the words people use for a
// junction of unknown kind: "corner(s)", "street(s)", "turning(s)", "side street(s)". `plural` is set.
bool isJunctionNoun(std::string_view word, ir::JunctionKind& kind, bool& plural);

// One-word feature nouns: "light(s)", "lights", "stoplight(s)", "signal(s)" (traffic lights);
// "t" or "t-junction" (T-junction). Multi-word ones ("stop sign", "set of lights", "end of the road")
// are read by the clause parser.
std::optional<ir::Feature> featureNoun(std::string_view word, bool& plural);

// Words that never belong to a landmark's name.
bool isReserved(std::string_view word);

// Words of size and age that are not part of a landmark's name ("the big church" is the church).
bool isLandmarkAdjective(std::string_view word);

// A misspelt word of the vocabulary, or nullopt.
std::optional<std::string_view> nearVocabulary(std::string_view word);

// Number words: "one".."twelve", "a"/"an"/"single" are 1; ordinals "first".."twelfth", "zeroth" (0).
std::optional<int> cardinalWord(std::string_view word);
std::optional<int> ordinalWordValue(std::string_view word);

// Optimal string alignment distance: an adjacent transposition ("nxet") costs one edit.
std::size_t editDistance(std::string_view a, std::string_view b);

}  // namespace humanav::frontend::instruction
