// Loading the paper's example files into a planning problem, for the planner tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "kb/Scenario.h"
#include "planner/Problem.h"

namespace humanav::planner::testing {

inline std::filesystem::path paperDir() { return std::filesystem::path(HUMANAV_SOURCE_DIR) / "examples" / "paper"; }

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Everything a problem refers to lives here (SourceManager and the engine by reference).
struct Loaded {
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  CollectingDiagnosticConsumer collected;
  std::optional<Problem> problem;

  std::string messages() {
    diagnostics.flush();
    std::string out;
    for (const auto& d : collected.diagnostics) out += d.message + "\n";
    return out;
  }
};

// Constraint files and scenario files are names under examples/paper (or absolute paths);
// `inline_constraints` is added as one more constraints buffer.
inline std::unique_ptr<Loaded> load(const std::vector<std::string>& constraint_files, int horizon,
                                    const std::vector<std::string>& scenario_files = {},
                                    const std::string& inline_constraints = {}) {
  auto loaded = std::make_unique<Loaded>();
  loaded->diagnostics.addConsumer(&loaded->collected);
  ProblemOptions options;
  options.horizon = horizon;
  for (const auto& name : constraint_files) {
    auto path = paperDir() / name;
    options.constraint_files.push_back(loaded->sources.addBuffer(path.string(), readText(path)));
  }
  if (!inline_constraints.empty())
    options.constraint_files.push_back(loaded->sources.addBuffer("inline.lp", inline_constraints));
  kb::ScenarioOptions scenario_options;
  scenario_options.horizon = horizon;
  for (const auto& name : scenario_files) {
    auto scenario =
        kb::loadScenarioFile((paperDir() / name).string(), loaded->sources, loaded->diagnostics, scenario_options);
    if (!scenario) return loaded;
    for (const auto& fact : scenario->facts) options.scenario.push_back({fact.text(), fact.statement.range});
  }
  loaded->problem = Problem::load(options, loaded->sources, loaded->diagnostics);
  return loaded;
}

// The facts of each non-empty line of a JSON-lines event file, one vector per event, read as drive
// reads them (kb::ScenarioReader::feedJsonLine).
inline std::vector<std::vector<SensorFact>> eventFacts(kb::ScenarioReader& reader, const SourceManager& sources,
                                                       FileId file) {
  std::vector<std::vector<SensorFact>> events;
  std::string_view text = sources.text(file);
  std::uint32_t begin = 0;
  while (begin < text.size()) {
    std::size_t newline = text.find('\n', begin);
    auto end = static_cast<std::uint32_t>(newline == std::string_view::npos ? text.size() : newline);
    if (end > begin) {
      std::vector<SensorFact>& facts = events.emplace_back();
      for (const auto& fact : reader.feedJsonLine(file, begin, end))
        facts.push_back({fact.text(), fact.statement.range});
    }
    begin = end + 1;
  }
  return events;
}

// Runs a command and returns its standard output (empty when it cannot be started).
inline std::string runCommand(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  pclose(pipe);
  return out;
}

}  // namespace humanav::planner::testing
