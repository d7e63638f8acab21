// [no-effect]: a statement whose removal leaves the same answer sets under the knowledge base and the scenarios; solver-backed, with --kb.
// The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include <memory>

#include "passes/Pass.h"

namespace humanav::passes {

std::unique_ptr<Pass> createNoEffectCheck();

}  // namespace humanav::passes
