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

// A feature a junction may have, reported by perception (kb/schema.def: feature(T,F)). What people
// count is often not junctions but these: "the second light" is the second junction with a light.
enum class Feature : std::uint8_t { None, TrafficLight, StopSign, TJunction, Roundabout };
// "none", "traffic_light", "stop_sign", "t_junction", "roundabout" (counted by the junction's kind:
// "keep going until the roundabout" is the first junction ahead that is one).
std::string_view featureName(Feature feature);
std::optional<Feature> parseFeature(std::string_view text);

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
  Feature,   // the `anchor_step`-th junction with `feature` after the previous step (the car for the first)
};

struct ManeuverStep {
  Action action = Action::Straight;
  std::optional<int> exit;  // Action::Exit: 1..4
  AnchorKind anchor = AnchorKind::Next;
  int anchor_step = 0;                            // AtStep / After: 1-based junction index (0 = unset)
  JunctionKind junction = JunctionKind::Unknown;  // required kind ("at the next intersection")
  std::string landmark;                           // required landmark at that junction ("at the bus stop")
  Feature feature = Feature::None;                // AnchorKind::Feature: what is counted
  // AnchorKind::Feature: where the count starts: -1 after the previous step's junction, 0 at the car,
  // K after the junction of step K (1-based; "turn right, then left at the second light": the turn).
  int counted_from = -1;
  SourceRange range;  // the words or flag text it came from
};

// A landmark the instruction says the car will see: at the junction of step `after_step` (0 = before
// the first step) or on the road after it (`between`). A check the car can make, not a requirement.
struct Sighting {
  std::string landmark;
  std::size_t after_step = 0;  // the number of steps before it
  bool between = false;        // on the road after that step's junction, not at it
  SourceRange range;
};

// Where the instruction ends the drive: `stop` said, at a landmark or not (after the last step).
struct StopPoint {
  bool said = false;
  std::string landmark;  // "stop in front of the pharmacy": pharmacy (empty when none is named)
  SourceRange range;
};

struct ManeuverSequence {
  std::vector<ManeuverStep> steps;
  std::vector<Sighting> sightings;
  StopPoint stop;
  SourceRange range;
};

// Parses the `--expect` notation: comma-separated steps, each one of
//   left | straight | right | u_turn (also u-turn, uturn, back) | exit N (also exit:N, exitN) | any (also *)
// optionally prefixed with a kind and suffixed with a landmark: `roundabout:exit 2`, `left@bus_stop`,
// or with a counted feature: `left#2traffic_light` (at the second junction with a traffic light
// after the previous step; `left#traffic_light` is the first; `left#2traffic_light^0` counts from the
// car, `^K` from the junction of step K).
// Every step is anchored at the next junction. Returns nullopt and sets `error` on bad input.
std::optional<ManeuverSequence> parseManeuverList(std::string_view text, std::string* error = nullptr);

// The same notation back (stable, used in messages and golden files).
std::string formatManeuverStep(const ManeuverStep& step);
std::string formatManeuverSequence(const ManeuverSequence& sequence);

}  // namespace humanav::ir
