// Shared helpers for the solver tests: a diagnostics fixture and the clingo binary as an oracle.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "solver/MinimalConflict.h"
#include "solver/Solver.h"

namespace humanav::solver::testing {

class SolverTest : public ::testing::Test {
 protected:
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};

  std::size_t count(DiagId id) const {
    const auto& pending = diagnostics.pending();
    return static_cast<std::size_t>(
        std::count_if(pending.begin(), pending.end(), [&](const Diagnostic& d) { return d.diag == id; }));
  }
  const Diagnostic* first(DiagId id) const {
    for (const Diagnostic& d : diagnostics.pending()) {
      if (d.diag == id) return &d;
    }
    return nullptr;
  }
  std::string allMessages() const {
    std::string text;
    for (const Diagnostic& d : diagnostics.pending())
      text += std::string(diagInfo(d.diag).id) + ": " + d.message + "\n";
    return text;
  }
};

// A model as one sorted line of atoms, the whole result as sorted lines (the .sol layout).
inline std::string modelLine(const Model& model) {
  std::string line;
  for (const std::string& atom : model.atoms) {
    if (!line.empty()) line += ' ';
    line += atom;
  }
  return line;
}

inline std::multiset<std::string> modelLines(const SolveResult& result) {
  std::multiset<std::string> lines;
  for (const Model& model : result.models) lines.insert(modelLine(model));
  return lines;
}

// The answer sets that the clingo binary prints for `program` with `arguments`, each as a sorted
// line; `available` is false when the binary is missing (the caller then skips).
struct OracleResult {
  bool available = false;
  std::multiset<std::string> lines;
};

inline OracleResult clingoOracle(const std::string& program, const std::string& arguments = "-n 0") {
  OracleResult result;
  const std::filesystem::path binary = "/usr/bin/clingo";
  if (!std::filesystem::exists(binary)) return result;
  const auto file = std::filesystem::path(::testing::TempDir()) /
                    ("humanav_oracle_" + std::to_string(std::hash<std::string>{}(program + arguments)) + ".lp");
  {
    std::ofstream out(file);
    out << program;
  }
  const std::string command = binary.string() + " " + arguments + " --outf=0 -V0 " + file.string() + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::string output;
  char buffer[4096];
  while (std::size_t read = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, read);
  pclose(pipe);
  std::filesystem::remove(file);
  result.available = true;
  // -V0 prints one line of atoms per model (with --opt-mode=optN -q1: per optimal model), then
  // SATISFIABLE / UNSATISFIABLE / OPTIMUM FOUND.
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line == "SATISFIABLE" || line == "UNSATISFIABLE" || line == "UNKNOWN" || line == "OPTIMUM FOUND" ||
        line.starts_with("Optimization") || line.starts_with("Consequences")) {
      continue;
    }
    std::istringstream atoms(line);
    std::vector<std::string> sorted;
    for (std::string atom; atoms >> atom;) sorted.push_back(atom);
    std::sort(sorted.begin(), sorted.end());
    std::string joined;
    for (const std::string& atom : sorted) joined += (joined.empty() ? "" : " ") + atom;
    result.lines.insert(joined);
  }
  return result;
}

}  // namespace humanav::solver::testing
