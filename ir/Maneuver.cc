#include "ir/Maneuver.h"

#include <cctype>
#include <charconv>

#include "ir/ProgramText.h"

namespace humanav::ir {

std::string_view junctionKindName(JunctionKind kind) {
  switch (kind) {
    case JunctionKind::Unknown: return "unknown";
    case JunctionKind::Intersection: return "intersection";
    case JunctionKind::Roundabout: return "roundabout";
  }
  return "unknown";
}

std::optional<JunctionKind> parseJunctionKind(std::string_view text) {
  if (text == "intersection") return JunctionKind::Intersection;
  if (text == "roundabout") return JunctionKind::Roundabout;
  if (text == "unknown" || text == "junction") return JunctionKind::Unknown;
  return std::nullopt;
}

std::string_view featureName(Feature feature) {
  switch (feature) {
    case Feature::None: return "none";
    case Feature::TrafficLight: return "traffic_light";
    case Feature::StopSign: return "stop_sign";
    case Feature::TJunction: return "t_junction";
    case Feature::Roundabout: return "roundabout";
  }
  return "none";
}

std::optional<Feature> parseFeature(std::string_view text) {
  if (text == "traffic_light") return Feature::TrafficLight;
  if (text == "stop_sign") return Feature::StopSign;
  if (text == "t_junction") return Feature::TJunction;
  if (text == "roundabout") return Feature::Roundabout;
  return std::nullopt;
}

std::string_view actionName(Action action) {
  switch (action) {
    case Action::Left: return "left";
    case Action::Straight: return "straight";
    case Action::Right: return "right";
    case Action::UTurn: return "u_turn";
    case Action::Exit: return "exit";
    case Action::Any: return "any";
  }
  return "any";
}

std::optional<std::string_view> maneuverPredicate(Action action) {
  switch (action) {
    case Action::Left: return "cross_left";
    case Action::Straight: return "cross_straight";
    case Action::Right: return "cross_right";
    case Action::UTurn: return "u_turn";
    case Action::Exit:
    case Action::Any: return std::nullopt;
  }
  return std::nullopt;
}

namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool setError(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

// One step without its kind prefix and landmark suffix.
bool parseAction(std::string_view word, ManeuverStep& step, std::string* error) {
  std::string text = lower(trim(word));
  if (text == "left")
    step.action = Action::Left;
  else if (text == "straight")
    step.action = Action::Straight;
  else if (text == "right")
    step.action = Action::Right;
  else if (text == "u_turn" || text == "u-turn" || text == "uturn" || text == "back")
    step.action = Action::UTurn;
  else if (text == "any" || text == "*")
    step.action = Action::Any;
  else if (text.rfind("exit", 0) == 0) {
    std::string_view number = trim(std::string_view(text).substr(4));
    if (!number.empty() && (number.front() == ':' || number.front() == '=')) number = trim(number.substr(1));
    int exit = 0;
    auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), exit);
    if (number.empty() || ec != std::errc() || end != number.data() + number.size())
      return setError(error, "'" + programtext::displayValue(word) + "': expected 'exit N' with a number N");
    if (exit < 1 || exit > 4)
      return setError(error, "'" + programtext::displayValue(word) + "': a four-exit roundabout has exits 1 to 4");
    step.action = Action::Exit;
    step.exit = exit;
    step.junction = JunctionKind::Roundabout;
  } else {
    return setError(error, "'" + programtext::displayValue(word) +
                               "' is not a maneuver; use left, straight, right, u_turn, exit N or any");
  }
  return true;
}

}  // namespace

std::optional<ManeuverSequence> parseManeuverList(std::string_view text, std::string* error) {
  ManeuverSequence sequence;
  if (trim(text).empty()) {
    setError(error, "the expected maneuver list is empty");
    return std::nullopt;
  }
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    std::string_view item =
        trim(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (item.empty()) {
      setError(error, "empty step in the maneuver list (two commas in a row?)");
      return std::nullopt;
    }
    ManeuverStep step;
    if (auto hash = item.find('#'); hash != std::string_view::npos) {
      std::string_view counted = trim(item.substr(hash + 1));
      item = trim(item.substr(0, hash));
      if (auto caret = counted.find('^'); caret != std::string_view::npos) {
        std::string_view from = trim(counted.substr(caret + 1));
        counted = trim(counted.substr(0, caret));
        int k = 0;
        auto [end, ec] = std::from_chars(from.data(), from.data() + from.size(), k);
        if (from.empty() || ec != std::errc() || end != from.data() + from.size() || k < 0 ||
            static_cast<std::size_t>(k) > sequence.steps.size()) {
          setError(error, "'^K' names an earlier step (0 = the car)");
          return std::nullopt;
        }
        step.counted_from = k;
      }
      int n = 1;
      std::size_t digits = 0;
      while (digits < counted.size() && std::isdigit(static_cast<unsigned char>(counted[digits]))) ++digits;
      if (digits > 0) {
        auto [end, ec] = std::from_chars(counted.data(), counted.data() + digits, n);
        if (ec != std::errc() || n < 1 || n > 12) {
          setError(error, "'#N' counts 1 to 12 junctions with the feature");
          return std::nullopt;
        }
      }
      auto feature = parseFeature(lower(counted.substr(digits)));
      if (!feature) {
        setError(error, "'" + programtext::displayValue(counted) +
                            "' is not a junction feature; use traffic_light, stop_sign or t_junction");
        return std::nullopt;
      }
      step.anchor = AnchorKind::Feature;
      step.anchor_step = n;
      step.feature = *feature;
    }
    if (auto at = item.find('@'); at != std::string_view::npos) {
      std::string_view written = trim(item.substr(at + 1));
      step.landmark = programtext::normaliseLandmark(written);
      item = trim(item.substr(0, at));
      if (step.landmark.empty()) {
        setError(error, "'@' must be followed by a landmark name");
        return std::nullopt;
      }
      // The landmark becomes program text (`landmark(T,NAME)`): only a name of the sort passes.
      if (auto problem = programtext::landmarkProblem(step.landmark)) {
        setError(error, "'" + programtext::displayValue(written) + "' in the step '" + programtext::displayValue(item) +
                            "@...' is not a landmark name: " + *problem);
        return std::nullopt;
      }
    }
    std::optional<JunctionKind> prefix_kind;
    if (auto colon = item.find(':'); colon != std::string_view::npos) {
      std::string head = lower(trim(item.substr(0, colon)));
      if (auto kind = parseJunctionKind(head)) {
        prefix_kind = kind;
        item = trim(item.substr(colon + 1));
      }
    }
    if (!parseAction(item, step, error)) return std::nullopt;
    if (prefix_kind) {
      if (step.action == Action::Exit && *prefix_kind == JunctionKind::Intersection) {
        setError(error, "an intersection has no numbered exits");
        return std::nullopt;
      }
      if (step.action == Action::UTurn && *prefix_kind == JunctionKind::Intersection) {
        setError(error, "U-turns are only possible at a roundabout");
        return std::nullopt;
      }
      if (*prefix_kind != JunctionKind::Unknown) step.junction = *prefix_kind;
    }
    sequence.steps.push_back(std::move(step));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return sequence;
}

std::string formatManeuverStep(const ManeuverStep& step) {
  std::string out;
  bool kind_implied = step.action == Action::Exit && step.junction == JunctionKind::Roundabout;
  if (step.junction != JunctionKind::Unknown && !kind_implied) {
    out += junctionKindName(step.junction);
    out += ':';
  }
  if (step.action == Action::Exit)
    out += "exit " + std::to_string(step.exit.value_or(0));
  else
    out += actionName(step.action);
  if (!step.landmark.empty()) out += "@" + step.landmark;
  if (step.anchor == AnchorKind::Feature) {
    out += "#";
    if (step.anchor_step > 1) out += std::to_string(step.anchor_step);
    out += featureName(step.feature);
    if (step.counted_from >= 0) out += "^" + std::to_string(step.counted_from);
  }
  return out;
}

std::string formatManeuverSequence(const ManeuverSequence& sequence) {
  std::string out;
  for (std::size_t i = 0; i < sequence.steps.size(); ++i) {
    if (i) out += ',';
    out += formatManeuverStep(sequence.steps[i]);
  }
  return out;
}

}  // namespace humanav::ir
