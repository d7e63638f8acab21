// [vacuous-constraint]: a constraint that can never fire under the knowledge base for the horizon (a body atom is never true); solver-backed, with --kb.
// The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include <memory>

#include "passes/Pass.h"

namespace humanav::passes {

std::unique_ptr<Pass> createVacuousConstraintCheck();

}  // namespace humanav::passes
