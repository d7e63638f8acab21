// The Maneuver IR: what an instruction means as a sequence of steps ("turn left at the next
// junction, then go straight, then take exit 2"), independent of any ASP text. Produced by the
// natural-language frontend and by `verify --expect`, lowered to constraints by the planner.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Source.h"

namespace humanav::ir {

// The kind of a junction ahead. Unknown: the instruction does not say (either kind will do).
enum class JunctionKind : std::uint8_t { Unknown, Intersection, Roundabout };
std::string_view junctionKindName(JunctionKind kind);  // "unknown", "intersection", "roundabout"
std::optional<JunctionKind> parseJunctionKind(std::string_view text);

// What the car does at a junction. Exit: a numbered roundabout exit (ManeuverStep::exit).
// Any: the step is passed without a requirement ("after the first junction").
enum class Action : std::uint8_t { Left, Straight, Right, UTurn, Exit, Any };
std::string_view actionName(Action action);  // "left", "straight", "right", "u_turn", "exit", "any"

// The knowledge-base atom that holds when `action` is taken at step T (Exit and Any have none).
std::optional<std::string_view> maneuverPredicate(Action action);  // e.g. "cross_left"

// Where a step happens relative to the previous one.
enum class AnchorKind : std::uint8_t {
  Next,      // the next junction after the previous step (the first junction for the first step)
  AtStep,    // the junction with index `anchor_step` ahead of the car
  After,     // some junction after the previous step (or after `anchor_step` when it is set)
  Landmark,  // the junction where `landmark` is
};

struct ManeuverStep {
  Action action = Action::Straight;
  std::optional<int> exit;  // Action::Exit: 1..4
  AnchorKind anchor = AnchorKind::Next;
  int anchor_step = 0;                            // AtStep / After: 1-based junction index (0 = unset)
  JunctionKind junction = JunctionKind::Unknown;  // required kind ("at the next intersection")
  std::string landmark;                           // required landmark at that junction ("at the bus stop")
  SourceRange range;                              // the words or flag text it came from
};

struct ManeuverSequence {
  std::vector<ManeuverStep> steps;
  SourceRange range;
};

// Parses the `--expect` notation: comma-separated steps, each one of
//   left | straight | right | u_turn (also u-turn, uturn, back) | exit N (also exit:N, exitN) | any (also *)
// optionally prefixed with a kind and suffixed with a landmark: `roundabout:exit 2`, `left@bus_stop`.
// Every step is anchored at the next junction. Returns nullopt and sets `error` on bad input.
std::optional<ManeuverSequence> parseManeuverList(std::string_view text, std::string* error = nullptr);

// The same notation back (stable, used in messages and golden files).
std::string formatManeuverStep(const ManeuverStep& step);
std::string formatManeuverSequence(const ManeuverSequence& sequence);

}  // namespace humanav::ir
