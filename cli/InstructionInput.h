// The built-in instruction compiler as the CLI uses it: `translate TEXT`, `--instruction TEXT` of
// plan and verify. The text is one buffer of the session (named "<instruction>", or the file it was
// read from), so diagnostics underline its words.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/Session.h"
#include "frontend/nl/Instruction.h"
#include "ir/Maneuver.h"

namespace humanav::cli {

// Reads TEXT ('-': standard input) into a buffer and compiles it. nullopt after diagnosing.
// `report` gets the spans the reader did not use.
std::optional<ir::ManeuverSequence> compileInstructionArgument(Session& session, const std::string& text,
                                                               bool is_file = false,
                                                               frontend::ReadingReport* report = nullptr);

// Where the scenario files put each landmark (their first junction), read quietly (the planner
// reads and diagnoses the same files again). `unusable` gets why the first file that cannot be read
// or has errors was skipped.
// `features` and `kinds` (when given) get the junctions of each reported feature and kind.
std::map<std::string, int> scenarioLandmarks(const std::vector<std::string>& paths, std::string* unusable = nullptr,
                                             frontend::FeatureJunctions* features = nullptr,
                                             std::map<int, ir::JunctionKind>* kinds = nullptr);

// The instruction with its landmarks and counted features placed by the scenario; nullopt and `error` when it cannot be
// (a scenario that cannot be used is named as the reason, and sets `scenario_unusable`).
std::optional<ir::ManeuverSequence> placeInstruction(const ir::ManeuverSequence& sequence,
                                                     const std::vector<std::string>& scenario_paths, std::string* error,
                                                     bool* scenario_unusable = nullptr);

}  // namespace humanav::cli
