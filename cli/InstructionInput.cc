#include "cli/InstructionInput.h"

#ifdef HUMANAV_HAVE_PLANNER
#include <fmt/format.h>

#include <algorithm>

#include "frontend/nl/Instruction.h"
#include "kb/Scenario.h"
#include "planner/Plan.h"

namespace humanav::cli {

std::optional<ir::ManeuverSequence> compileInstructionArgument(Session& session, const std::string& text, bool is_file,
                                                               frontend::ReadingReport* report) {
  std::optional<FileId> file;
  if (is_file || text == "-")
    file = session.read(text);
  else
    file = session.sources().addBuffer("<instruction>", text);
  if (!file) return std::nullopt;
  frontend::ReadingReport ignored;
  return frontend::readInstruction(*file, session.sources(), session.diagnostics(), report ? *report : ignored);
}

std::map<std::string, int> scenarioLandmarks(const std::vector<std::string>& paths, std::string* unusable,
                                             frontend::FeatureJunctions* features,
                                             std::map<int, ir::JunctionKind>* kinds) {
  std::map<std::string, int> out;
  SourceManager sources;
  DiagnosticEngine quiet(sources);
  for (const auto& path : paths) {
    std::size_t reported_before = quiet.pending().size();
    std::size_t errors_before = quiet.errorCount();
    auto scenario = kb::loadScenarioFile(path, sources, quiet);
    if (!scenario || quiet.errorCount() > errors_before) {
      if (unusable && unusable->empty()) {
        auto first_error =
            std::find_if(quiet.pending().begin() + static_cast<std::ptrdiff_t>(reported_before), quiet.pending().end(),
                         [](const Diagnostic& d) { return d.severity == Severity::Error; });
        if (first_error == quiet.pending().end()) {
          *unusable = "the scenario '" + path + "' cannot be used";
        } else {
          PresumedLocation where =
              first_error->range.file != kInvalidFile ? sources.presumedBegin(first_error->range) : PresumedLocation{};
          *unusable = where.valid() ? fmt::format("{}:{}:{}: {}", path, where.line, where.column, first_error->message)
                                    : first_error->message;
        }
        *unusable += " (the landmark cannot be placed without the scenario)";
      }
      continue;
    }
    for (const auto& fact : scenario->facts) {
      auto atom = planner::splitAtom(fact.text());
      if (!atom || atom->args.size() != 2) continue;
      auto step = fact.step();
      if (!step) continue;
      if (atom->predicate == "feature" && features) {
        if (auto feature = ir::parseFeature(atom->args[1])) {
          auto& at = (*features)[*feature];
          if (std::find(at.begin(), at.end(), *step) == at.end())
            at.insert(std::upper_bound(at.begin(), at.end(), *step), *step);
        }
        continue;
      }
      if (atom->predicate == "sensed" && kinds) {
        if (auto kind = ir::parseJunctionKind(atom->args[1]); kind && *kind != ir::JunctionKind::Unknown) {
          (*kinds)[*step] = *kind;
          if (*kind == ir::JunctionKind::Roundabout && features) {
            auto& at = (*features)[ir::Feature::Roundabout];
            if (std::find(at.begin(), at.end(), *step) == at.end())
              at.insert(std::upper_bound(at.begin(), at.end(), *step), *step);
          }
        }
        continue;
      }
      if (atom->predicate != "landmark") continue;
      auto [at, inserted] = out.emplace(atom->args[1], *step);
      if (!inserted && *step < at->second) at->second = *step;
    }
  }
  return out;
}

std::optional<ir::ManeuverSequence> placeInstruction(const ir::ManeuverSequence& sequence,
                                                     const std::vector<std::string>& scenario_paths, std::string* error,
                                                     bool* scenario_unusable) {
  if (!frontend::needsPlacement(sequence)) return sequence;
  std::string unusable;
  frontend::FeatureJunctions features;
  std::map<int, ir::JunctionKind> kinds;
  auto landmarks = scenarioLandmarks(scenario_paths, &unusable, &features, &kinds);
  auto placed = frontend::resolveLandmarks(sequence, landmarks, error, features, kinds);
  // A scenario that cannot be read is the reason, not "the scenario does not say where".
  if (!placed && !unusable.empty() && error) *error = unusable;
  if (!placed && scenario_unusable) *scenario_unusable = !unusable.empty();
  return placed;
}

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
