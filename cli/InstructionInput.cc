#include "cli/InstructionInput.h"

#ifdef HUMANAV_HAVE_PLANNER
#include <fmt/format.h>

#include <algorithm>

#include "frontend/nl/Instruction.h"
#include "kb/Scenario.h"
#include "planner/Plan.h"

namespace humanav::cli {

std::optional<ir::ManeuverSequence> compileInstructionArgument(Session& session, const std::string& text,
                                                               bool is_file) {
  std::optional<FileId> file;
  if (is_file || text == "-")
    file = session.read(text);
  else
    file = session.sources().addBuffer("<instruction>", text);
  if (!file) return std::nullopt;
  return frontend::compileInstruction(*file, session.sources(), session.diagnostics());
}

std::map<std::string, int> scenarioLandmarks(const std::vector<std::string>& paths, std::string* unusable) {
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
      if (!atom || atom->predicate != "landmark" || atom->args.size() != 2) continue;
      auto step = fact.step();
      if (!step) continue;
      auto [at, inserted] = out.emplace(atom->args[1], *step);
      if (!inserted && *step < at->second) at->second = *step;
    }
  }
  return out;
}

std::optional<ir::ManeuverSequence> placeInstruction(const ir::ManeuverSequence& sequence,
                                                     const std::vector<std::string>& scenario_paths, std::string* error,
                                                     bool* scenario_unusable) {
  if (frontend::anchorLandmark(sequence).empty()) return sequence;
  std::string unusable;
  auto placed = frontend::resolveLandmarks(sequence, scenarioLandmarks(scenario_paths, &unusable), error);
  // A scenario that cannot be read is the reason, not "the scenario does not say where".
  if (!placed && !unusable.empty() && error) *error = unusable;
  if (!placed && scenario_unusable) *scenario_unusable = !unusable.empty();
  return placed;
}

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
