// Minimal conflicting subsets with the public Solver API only (clingo 5.4.1 has no core call).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"

namespace humanav::solver {

// Given a program and named groups of rules (each added behind a guard atom), returns the indices
// of a subset-minimal set of groups whose union with `base` is UNSAT (deletion-based, repeated
// solving under assumptions), or nullopt when base + all groups is satisfiable (also when it could
// not be decided: an error or the time limit, both diagnosed). When time runs out during
// minimisation, the conflicting set found so far is returned with [solver-timeout].
std::optional<std::vector<std::size_t>> minimalConflict(const std::string& base, const std::vector<std::string>& groups,
                                                        DiagnosticEngine& diagnostics, double time_limit_seconds = 10);

}  // namespace humanav::solver
