// [subsumed-constraint]: a constraint implied by another one or by the knowledge base (removing it changes nothing); solver-backed, with --kb.
// The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include <memory>

#include "passes/Pass.h"

namespace humanav::passes {

std::unique_ptr<Pass> createSubsumedConstraintCheck();

}  // namespace humanav::passes
