// A self-contained HTML page for `verify --report` and `gate --report`: the stages, the
// diagnostics with their source lines, the counterexample and the missing plan drawn beside the
// intended one, and the scope of what was proven. No script, no external style, font or image:
// the pictures are inline SVG (planner/PlanPicture.h). Every text is HTML-escaped.
//
// The stages' details are rendered generically from their JSON (what verifyResultToJson and the
// gate's stages give), so that a field added later shows up without a change here; plans (objects
// with "steps") are drawn, a "scope" member gets its own heading.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ir/Maneuver.h"
#include "planner/PlanPicture.h"

namespace humanav::planner {

std::string htmlEscape(std::string_view text);

// The plan of planToJson's JSON; nullopt when `json` is not one.
std::optional<Plan> planFromJson(const nlohmann::ordered_json& json);

// The expected sequence realised over the junction kinds of `like` (what the intended plan looks
// like where the counterexample drives): roundabout steps get the exit of their direction.
Plan intendedPlanLike(const Plan& like, const ir::ManeuverSequence& expected, Traffic traffic);

struct ReportInput {
  std::string title;    // "humanav gate" ...
  std::string command;  // the command line, shown as given
  bool passed = false;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();       // [{name, passed, skipped?, summary, detail}]
  nlohmann::ordered_json diagnostics = nlohmann::ordered_json::array();  // as `check --format json`
  // The text of line `line` (1-based) of `file`, for the diagnostics; nullopt when unknown.
  std::function<std::optional<std::string>(const std::string& file, int line)> source_line;
  std::optional<ir::ManeuverSequence> expected;
  PictureOptions picture;  // traffic side and signs for the drawings
};

std::string reportToHtml(const ReportInput& input);

}  // namespace humanav::planner
