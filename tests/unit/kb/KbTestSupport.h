// Test support for the kb/ tests: solve the handbook plus extra DLV text and inspect the answer sets.
// When the humanav binary is built (HUMANAV_BINARY_DIR/humanav), programs go through our own
// toolchain: `humanav solve --from dlv` (our parser, our clingo emitter, the embedded solver).
// Without it (a build of the kb layer alone) the clingo binary solves a mechanical translation
// (dl2clingo.sed). toolchain_test.cc checks that both agree with clingo on the same programs.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "kb/KnowledgeBase.h"

namespace humanav::kb::test {

inline constexpr const char* kClingo = "/usr/bin/clingo";

using AnswerSet = std::set<std::string>;

struct Solution {
  bool satisfiable = false;
  std::vector<AnswerSet> answer_sets;
  std::string error;  // non-empty when clingo could not run or rejected the program
};

inline bool clingoAvailable() { return std::filesystem::exists(kClingo); }

inline std::string runCommand(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return output;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  pclose(pipe);
  return output;
}

inline std::string humanavBinary() { return std::string(HUMANAV_BINARY_DIR) + "/humanav"; }
inline bool humanavAvailable() { return std::filesystem::exists(humanavBinary()); }

// Reads clingo's --outf=2 JSON (also what `humanav solve --format json` prints).
inline Solution parseClingoJson(const std::string& out) {
  Solution solution;
  std::size_t brace = out.find('{');
  nlohmann::json result =
      brace == std::string::npos ? nlohmann::json() : nlohmann::json::parse(out.substr(brace), nullptr, false);
  if (result.is_discarded() || !result.is_object() || !result.contains("Result")) {
    solution.error = out.empty() ? "no output" : out;
    return solution;
  }
  solution.satisfiable = result["Result"] == "SATISFIABLE";
  if (result.contains("Call"))
    for (const auto& call : result["Call"])
      if (call.contains("Witnesses"))
        for (const auto& witness : call["Witnesses"]) {
          AnswerSet atoms;
          for (const auto& atom : witness["Value"]) atoms.insert(atom.get<std::string>());
          solution.answer_sets.push_back(std::move(atoms));
        }
  return solution;
}

enum class Toolchain { Auto, Humanav, EmitThenClingo, SedThenClingo };

// Solves DLV text and returns every answer set. Auto: our toolchain when it is built.
inline Solution solveDlv(const std::string& dlv_text, Toolchain toolchain = Toolchain::Auto) {
  static int counter = 0;
  namespace fs = std::filesystem;
  if (toolchain == Toolchain::Auto) toolchain = humanavAvailable() ? Toolchain::Humanav : Toolchain::SedThenClingo;
  fs::path dir = fs::temp_directory_path() / ("humanav-kb-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::path dl = dir / ("p" + std::to_string(++counter) + ".dl");
  fs::path lp = dl;
  lp.replace_extension(".lp");
  std::ofstream(dl) << dlv_text;
  fs::path err = dl;
  err.replace_extension(".err");
  // stderr goes to its own file: warnings quote source lines, which may hold '{'.
  std::string to_err = " 2>'" + err.string() + "'";
  std::string out;
  switch (toolchain) {
    case Toolchain::Humanav:
      out = runCommand(humanavBinary() + " solve --from dlv -n 0 --format json '" + dl.string() + "'" + to_err);
      break;
    case Toolchain::EmitThenClingo:
      runCommand(humanavBinary() + " emit --from dlv --to clingo '" + dl.string() + "' > '" + lp.string() + "'" +
                 to_err);
      out = runCommand(std::string(kClingo) + " --outf=2 -n 0 '" + lp.string() + "' 2>>'" + err.string() + "'");
      break;
    default: {
      std::string sed = std::string(HUMANAV_SOURCE_DIR) + "/tests/unit/kb/dl2clingo.sed";
      runCommand("sed -f '" + sed + "' '" + dl.string() + "' > '" + lp.string() + "'" + to_err);
      out = runCommand(std::string(kClingo) + " --outf=2 -n 0 '" + lp.string() + "' 2>>'" + err.string() + "'");
    }
  }
  Solution solution = parseClingoJson(out);
  if (!solution.error.empty()) {
    std::ifstream messages(err);
    solution.error += "\n" + std::string((std::istreambuf_iterator<char>(messages)), std::istreambuf_iterator<char>());
  }
  fs::remove(dl);
  fs::remove(lp);
  fs::remove(err);
  std::error_code ignored;
  fs::remove(dir, ignored);  // only once empty: tests of one process share it
  return solution;
}

// The embedded handbook plus the horizon facts for `steps` junctions plus `extra` (DLV). When
// `extra` sets its own start pose, the horizon's is left out.
inline std::string kbProgram(int steps, const std::string& extra) {
  std::string horizon = horizonFactsText(steps);
  if (extra.find("start(") != std::string::npos) {
    std::istringstream lines(horizon);
    std::string line, kept;
    while (std::getline(lines, line))
      if (line.rfind("start(", 0) != 0) kept += line + "\n";
    horizon = kept;
  }
  return std::string(handbookText()) + "\n" + horizon + "\n" + extra + "\n";
}

inline Solution solveKb(int steps, const std::string& extra, Toolchain toolchain = Toolchain::Auto) {
  return solveDlv(kbProgram(steps, extra), toolchain);
}

}  // namespace humanav::kb::test
