// Plans drawn as roads (SVG 1.1, written by planner/Svg.h): each junction in order with its kind,
// the car's path through it with the maneuver and exit, the landmarks and reported signs where
// they are, a detour around its block. The road is drawn straightened: the car always enters a
// junction from the left, heading right, so "left" leaves upwards and "right" downwards.
// Readable without colour: the path is a solid line with arrows, a detour a dashed one, each sign
// its own shape with a word beside it; every label is text.
#pragma once

#include <string>
#include <vector>

#include "planner/Describe.h"
#include "planner/Plan.h"
#include "planner/Problem.h"

namespace humanav::planner {

// A reported sign or closure at a junction, from the scenario's facts.
struct RoadSign {
  int step = 0;
  std::string kind;   // "blocked", "no_turn", "one_way_against", "closed_exit"
  std::string where;  // a direction (left, straight, right, back) or, for closed_exit, the exit
  friend bool operator==(const RoadSign&, const RoadSign&) = default;
};
// The signs among sensor facts (other facts, e.g. sensed/2 and landmark/2, are in the plans).
std::vector<RoadSign> roadSigns(const std::vector<SensorFact>& facts);

struct PlanPanel {
  std::string caption;  // e.g. "Plan 3" or "counterexample (admitted, breaks the sequence)"
  Plan plan;
};

struct PictureOptions {
  std::string title = "humanav plans";
  Traffic traffic = Traffic::Right;
  std::vector<RoadSign> signs;
  bool xml_declaration = true;              // false: an <svg> element to stand inside HTML
  std::string id = "hv";                    // prefix of the ids in the drawing: distinct for drawings in one page
  int max_columns = 0;                      // panels side by side at most (0: as many as fit 1130 px)
  std::string no_maneuver = "no maneuver";  // the label of a step without one (describe: "any maneuver")
  bool show_differences = true;             // name in each caption where the plan differs from the first
};

// One SVG document: the panels as small multiples (a grid, in order), each plan's differences to
// the first panel named in its caption, a legend above.
std::string plansToSvg(const std::vector<PlanPanel>& panels, const PictureOptions& options);
// The same for plain plans, captioned "Plan 1", "Plan 2", ...
std::string plansToSvg(const std::vector<Plan>& plans, const PictureOptions& options);
// `describe --format svg`: each reading drawn over the first junction kinds it allows (the caption
// says how many combinations it has: "kinds 1 of 8"); free steps are labelled "any maneuver".
std::string readingsToSvg(const DescribeResult& result, int horizon, const PictureOptions& options);

}  // namespace humanav::planner
