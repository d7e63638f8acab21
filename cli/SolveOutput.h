// Prints solver results the way the clingo binary does (text, and JSON as with --outf=2), so that
// people and scripts that know clingo can read humanav's output unchanged.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "solver/Solver.h"

namespace humanav::cli {

struct SolveReport {
  std::vector<std::string> inputs;  // file names as given ("-" for standard input)
  solver::Reasoning reasoning = solver::Reasoning::Enumerate;
  bool optimising = false;  // the program has weak constraints or #minimize/#maximize
  solver::SolveResult result;
};

// "Answer: 1" / atoms / "SATISFIABLE" ... "Models       : N" like clingo's default output.
void writeClingoText(const SolveReport& report, std::ostream& out);
// clingo's --outf=2 layout: Solver, Input, Call[].Witnesses[].Value (+Costs), Result, Models.
void writeClingoJson(const SolveReport& report, std::ostream& out);

// "SATISFIABLE", "UNSATISFIABLE", "UNKNOWN" or, for a proven optimum, "OPTIMUM FOUND".
std::string resultName(const SolveReport& report);

}  // namespace humanav::cli
