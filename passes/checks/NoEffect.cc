#include "passes/checks/NoEffect.h"

#include <fmt/format.h>

#include "passes/SolverAnalysis.h"

namespace humanav::passes {

void NoEffectCheck::initialize(PassContext& context) { with_kb_ = context.knowledge != nullptr; }

void NoEffectCheck::runOnProgram(ir::Program& program, PassContext& context) {
  if (!context.solver) return;
  const SolverFindings& findings = context.solver->findings(program.dialect, context.diagnostics);
  for (const StatementFinding& f : findings.no_effect) {
    auto& d = context.diagnostics.report(
        DiagId::NoEffect, f.range,
        fmt::format("removing this statement leaves the same answer sets under the knowledge base (horizon {})",
                    context.solver->horizon));
    d.note("the knowledge base or the other statements already give what it says");
  }
}

}  // namespace humanav::passes
