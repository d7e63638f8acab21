// Where the steps of a read instruction are (frontend/nl/Instruction.h): their junctions from the
// car, their placement by a scenario (landmarks, counted features, junction kinds), and the
// sequence back in words for describe.
#include <fmt/format.h>

#include <algorithm>

#include "frontend/nl/Instruction.h"
#include "frontend/nl/IrBuilder.h"

namespace humanav::frontend {

std::string ordinalWord(int n) {
  static const char* words[] = {"zeroth",  "first",  "second", "third", "fourth",   "fifth",  "sixth",
                                "seventh", "eighth", "ninth",  "tenth", "eleventh", "twelfth"};
  if (n >= 0 && n <= 12) return words[n];
  int last = n % 10, tens = n % 100;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th"
                       : last == 1                ? "st"
                       : last == 2                ? "nd"
                       : last == 3                ? "rd"
                                                  : "th";
  return std::to_string(n) + suffix;
}

std::optional<int> stepJunction(const ir::ManeuverSequence& sequence, std::size_t index) {
  int junction = 0;
  for (std::size_t i = 0; i <= index && i < sequence.steps.size(); ++i) {
    auto anchor = sequence.steps[i].anchor;
    if (anchor == ir::AnchorKind::Landmark || anchor == ir::AnchorKind::Feature) return std::nullopt;
    ++junction;
  }
  if (index >= sequence.steps.size()) return std::nullopt;
  return junction;
}

std::string anchorLandmark(const ir::ManeuverSequence& sequence) {
  for (const auto& step : sequence.steps)
    if (step.anchor == ir::AnchorKind::Landmark) return step.landmark;
  return "";
}

bool needsPlacement(const ir::ManeuverSequence& sequence) {
  for (const auto& step : sequence.steps)
    if (step.anchor == ir::AnchorKind::Landmark || step.anchor == ir::AnchorKind::Feature) return true;
  return false;
}

std::optional<int> sequenceJunctions(const ir::ManeuverSequence& sequence) {
  if (needsPlacement(sequence)) return std::nullopt;
  return static_cast<int>(sequence.steps.size());
}

std::optional<ir::ManeuverSequence> resolveLandmarks(const ir::ManeuverSequence& sequence,
                                                     const std::map<std::string, int>& landmark_junction,
                                                     std::string* error, const FeatureJunctions& features,
                                                     const std::map<int, ir::JunctionKind>& kinds) {
  ir::ManeuverSequence out;
  std::vector<int> step_junction;  // the junction of each step of `sequence` once placed
  out.range = sequence.range;
  out.sightings = sequence.sightings;
  out.stop = sequence.stop;
  auto placeAt = [&](const ir::ManeuverStep& step, int junction) {
    while (static_cast<int>(out.steps.size()) < junction - 1) {
      ir::ManeuverStep straight;
      straight.action = ir::Action::Straight;
      straight.range = step.range;
      out.steps.push_back(straight);
    }
    ir::ManeuverStep placed = step;
    placed.anchor = ir::AnchorKind::AtStep;
    placed.anchor_step = junction;
    placed.feature = ir::Feature::None;
    out.steps.push_back(placed);
  };
  for (const ir::ManeuverStep& step : sequence.steps) {
    if (step.anchor == ir::AnchorKind::Feature) {
      auto found = features.find(step.feature);
      int here = static_cast<int>(out.steps.size());
      int from = step.counted_from < 0                                         ? here
                 : step.counted_from == 0                                      ? 0
                 : step.counted_from <= static_cast<int>(step_junction.size()) ? step_junction[step.counted_from - 1]
                                                                               : here;
      int seen = 0, junction = 0;
      if (found != features.end())
        for (int j : found->second)
          if (j > from && ++seen == step.anchor_step) {
            junction = j;
            break;
          }
      if (junction != 0 && junction <= here) {
        if (error)
          *error = fmt::format("the {} {} is at junction {}, but the instruction reaches it only after junction {}",
                               ordinalWord(step.anchor_step), ir::featureName(step.feature), junction, here);
        return std::nullopt;
      }
      if (junction == 0) {
        if (error)
          *error = fmt::format(
              "the instruction counts {} {} after junction {}, but the scenario reports {}; give --scenario with "
              "{{\"step\": N, \"feature\": \"{}\"}}",
              step.anchor_step, ir::featureName(step.feature), from,
              seen == 0 ? std::string("none") : fmt::format("only {}", seen), ir::featureName(step.feature));
        return std::nullopt;
      }
      placeAt(step, junction);
      step_junction.push_back(junction);
      continue;
    }
    if (step.anchor != ir::AnchorKind::Landmark) {
      out.steps.push_back(step);
      step_junction.push_back(static_cast<int>(out.steps.size()));
      continue;
    }
    auto found = landmark_junction.find(step.landmark);
    if (found == landmark_junction.end()) {
      if (error)
        *error = "the instruction acts at the " + step.landmark +
                 ", but the scenario does not say at which junction it "
                 "is; give --scenario with {\"step\": N, \"landmark\": \"" +
                 step.landmark + "\"}";
      return std::nullopt;
    }
    int junction = found->second;
    if (junction <= static_cast<int>(out.steps.size())) {
      if (error)
        *error = fmt::format("the {} is at junction {}, but the instruction reaches it only after junction {}",
                             step.landmark, junction, out.steps.size());
      return std::nullopt;
    }
    placeAt(step, junction);
    step_junction.push_back(junction);
  }
  // The placed sequence has one step per junction: a sighting after step K is after that step's junction.
  for (ir::Sighting& seen : out.sightings)
    if (seen.after_step > 0 && seen.after_step <= step_junction.size())
      seen.after_step = static_cast<std::size_t>(step_junction[seen.after_step - 1]);
  // A kind the instruction requires where the scenario reports another: the reading is contradicted.
  for (std::size_t i = 0; i < out.steps.size(); ++i) {
    const ir::ManeuverStep& step = out.steps[i];
    auto kind = kinds.find(static_cast<int>(i) + 1);
    if (kind == kinds.end() || step.junction == ir::JunctionKind::Unknown || kind->second == step.junction) continue;
    if (error)
      *error = fmt::format("the instruction needs junction {} to be {}, but the scenario reports {}", i + 1,
                           step.junction == ir::JunctionKind::Roundabout ? "a roundabout" : "an intersection",
                           kind->second == ir::JunctionKind::Roundabout ? "a roundabout" : "an intersection");
    return std::nullopt;
  }
  return out;
}

std::string featureWords(ir::Feature feature) {
  switch (feature) {
    case ir::Feature::TrafficLight: return "traffic light";
    case ir::Feature::StopSign: return "stop sign";
    case ir::Feature::TJunction: return "T-junction";
    case ir::Feature::Roundabout: return "roundabout";
    case ir::Feature::None: break;
  }
  return "junction";
}

namespace {

// "turn left at the second traffic light", "turn right at the gas station": a step placed by what
// is there, as the reader reads it back (an ordinal counts from the last turn, or from the car).
std::string anchoredWords(const ir::ManeuverStep& step) {
  std::string words = instruction::actionWords(step);
  if (step.anchor == ir::AnchorKind::Landmark) {
    std::string name = step.landmark;
    std::replace(name.begin(), name.end(), '_', ' ');
    return words + " at the " + name;
  }
  return words + " at the " + (step.anchor_step == 1 ? std::string("next") : ordinalWord(step.anchor_step)) + " " +
         featureWords(step.feature);
}

}  // namespace

std::string sequenceToWords(const ir::ManeuverSequence& sequence) {
  std::string out;
  for (std::size_t i = 0; i < sequence.steps.size(); ++i) {
    const ir::ManeuverStep& step = sequence.steps[i];
    if (step.anchor == ir::AnchorKind::Landmark || step.anchor == ir::AnchorKind::Feature) {
      out += (i ? ", then " : "") + anchoredWords(step);
      continue;
    }
    bool kind_implied = step.action == ir::Action::Exit || step.action == ir::Action::UTurn;
    std::string noun = step.junction == ir::JunctionKind::Unknown || kind_implied
                           ? "junction"
                           : std::string(ir::junctionKindName(step.junction));
    std::string words = instruction::actionWords(step);
    if (i == 0) {
      words += " at the first " + noun;
    } else {
      out += ", then ";
      if (noun != "junction") words += " at the next " + noun;
    }
    out += words;
    if (!step.landmark.empty()) out += " (at the " + step.landmark + ")";
  }
  return out;
}

}  // namespace humanav::frontend
