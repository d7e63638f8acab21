// Sorts (the types of knowledge-base arguments) and predicate signatures: the typing that lets later
// checks say "junction kind expected, got 'left'" about user and LLM rules. The knowledge base
// declares its predicates with these sorts in kb/schema.def.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Ir.h"
#include "ir/Symbol.h"

namespace humanav::ir {

// One entry per sort: enum name, spelling in docs and messages, and what it holds.
#define HUMANAV_SORTS(X)                                                               \
  X(Step, "step", "a junction ahead, an integer 1..H")                                 \
  X(Stage, "stage", "a point of the drive, 0 (the start) or a step")                   \
  X(JunctionKind, "junction_kind", "intersection or roundabout")                       \
  X(Direction, "direction", "left, straight, right or back (relative to the heading)") \
  X(Side, "side", "left or right")                                                     \
  X(Exit, "exit", "a roundabout exit, an integer 1..4")                                \
  X(Landmark, "landmark", "a landmark name such as gas_station or bus_stop")           \
  X(Feature, "feature", "a junction feature: traffic_light, stop_sign or t_junction")  \
  X(Heading, "heading", "a compass heading: n, e, s or w")                             \
  X(Coordinate, "coordinate", "a grid coordinate, a non-negative integer")             \
  X(TrafficSide, "traffic_side", "right or left")                                      \
  X(TurnIndex, "turn_index", "the position of a turn in a detour, an integer 1..4")    \
  X(PatternTag, "pattern_tag", "same or other (which side a detour turn is on)")

enum class Sort : std::uint8_t {
#define HUMANAV_SORT_ENUM(Name, Spelling, Doc) Name,
  HUMANAV_SORTS(HUMANAV_SORT_ENUM)
#undef HUMANAV_SORT_ENUM
      Count
};

std::string_view sortName(Sort sort);         // e.g. "junction_kind"
std::string_view sortDescription(Sort sort);  // e.g. "intersection or roundabout"
std::optional<Sort> parseSort(std::string_view name);

// The constants of an enumerated sort (empty for integer sorts and for Landmark, which is open).
std::span<const std::string_view> sortConstants(Sort sort);
// The integer range of an integer sort; nullopt for symbolic sorts. `horizon` bounds Step and Stage
// (0 = unknown: no upper bound).
struct IntegerRange {
  std::int64_t low = 0;
  std::optional<std::int64_t> high;
};
std::optional<IntegerRange> sortIntegerRange(Sort sort, std::int64_t horizon = 0);

// Whether a ground term can be a value of the sort. Variables and non-ground terms are accepted
// (they are typed by the rule they occur in, not here).
bool sortAdmits(Sort sort, const Term& term, std::int64_t horizon = 0);

// How a predicate is used: Input is given as facts (scenario, horizon), Output is what plans and
// constraints read, Internal is a helper of the knowledge base that constraints should not use.
enum class PredicateRole : std::uint8_t { Input, Output, Internal };
std::string_view predicateRoleName(PredicateRole role);

struct PredicateSignature {
  Symbol name;
  std::vector<Sort> arguments;
  PredicateRole role = PredicateRole::Output;
  std::string doc;  // one line in plain words
  std::size_t arity() const { return arguments.size(); }
  std::string display() const;  // "name/arity"
  std::string typed() const;    // "name(step, direction)"
};

}  // namespace humanav::ir
