#include "cli/InstructionInput.h"

#ifdef HUMANAV_HAVE_PLANNER
#include "frontend/Instruction.h"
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

std::map<std::string, int> scenarioLandmarks(const std::vector<std::string>& paths) {
  std::map<std::string, int> out;
  SourceManager sources;
  DiagnosticEngine quiet(sources);
  for (const auto& path : paths) {
    auto scenario = kb::loadScenarioFile(path, sources, quiet);
    if (!scenario) continue;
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
                                                     const std::vector<std::string>& scenario_paths,
                                                     std::string* error) {
  if (frontend::anchorLandmark(sequence).empty()) return sequence;
  return frontend::resolveLandmarks(sequence, scenarioLandmarks(scenario_paths), error);
}

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
