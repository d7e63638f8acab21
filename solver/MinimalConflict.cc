#include "solver/MinimalConflict.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "solver/Solver.h"

namespace humanav::solver {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

std::optional<std::vector<std::size_t>> minimalConflict(const std::string& base, const std::vector<std::string>& groups,
                                                        DiagnosticEngine& diagnostics, double time_limit_seconds) {
  // A guard predicate that none of the texts mentions.
  std::string guard = "_humanav_guard";
  auto mentioned = [&](const std::string& name) {
    if (base.find(name) != std::string::npos) return true;
    return std::any_of(groups.begin(), groups.end(),
                       [&](const std::string& g) { return g.find(name) != std::string::npos; });
  };
  while (mentioned(guard)) guard += '_';
  auto guardAtom = [&](std::size_t index) { return fmt::format("{}({})", guard, index); };

  Solver solver(diagnostics);
  if (!solver.add(base)) return std::nullopt;
  if (!groups.empty() && !solver.add(fmt::format("{{ {}(0..{}) }}.", guard, groups.size() - 1))) return std::nullopt;
  for (std::size_t index = 0; index < groups.size(); ++index) {
    if (!solver.addGuarded(groups[index], guardAtom(index))) return std::nullopt;
  }
  if (!solver.ground()) return std::nullopt;

  const auto start = Clock::now();
  // Whether base plus exactly the groups in `active` has an answer set; nullopt when the time ran out.
  auto satisfiable = [&](const std::vector<bool>& active) -> std::optional<bool> {
    SolveOptions options;
    options.model_limit = 1;
    if (time_limit_seconds > 0) {
      options.time_limit_seconds = time_limit_seconds - secondsSince(start);
      if (options.time_limit_seconds <= 0) return std::nullopt;
    }
    std::vector<std::string> assumptions;
    for (std::size_t index = 0; index < groups.size(); ++index) {
      assumptions.push_back(active[index] ? guardAtom(index) : "not " + guardAtom(index));
    }
    SolveResult result = solver.solve(options, assumptions);
    if (result.status == SolveStatus::Satisfiable) return true;
    if (result.status == SolveStatus::Unsatisfiable) return false;
    return std::nullopt;
  };

  std::vector<bool> active(groups.size(), true);
  auto all = satisfiable(active);
  if (!all || *all) return std::nullopt;
  // Deletion-based: drop each group in turn and keep it out when the rest still conflicts.
  for (std::size_t index = 0; index < groups.size(); ++index) {
    active[index] = false;
    auto without = satisfiable(active);
    if (!without) {
      active[index] = true;
      diagnostics.report(DiagId::SolverTimeout, {},
                         "the conflict search stopped at its time limit; the conflicting set may not be minimal");
      break;
    }
    if (*without) active[index] = true;
  }
  std::vector<std::size_t> conflict;
  for (std::size_t index = 0; index < groups.size(); ++index) {
    if (active[index]) conflict.push_back(index);
  }
  return conflict;
}

}  // namespace humanav::solver
