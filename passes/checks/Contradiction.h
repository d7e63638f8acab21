// [contradiction]: no answer set is left. Static cases (no knowledge base needed): a ground fact and
// a constraint against it (`p.` and `:- p.`), an atom and its classical negation as facts (`p.` and
// `-p.`), `:- not p.` with `:- p.`. With --kb, solver-backed: the smallest set of the program's
// statements that leave no plan together with the knowledge base (passes/SolverAnalysis.h), each
// pointed to with a note.
#pragma once

#include <memory>

#include "passes/Pass.h"

namespace humanav::passes {

std::unique_ptr<Pass> createContradictionCheck();

}  // namespace humanav::passes
