#include "passes/checks/NoEffect.h"

#include <fmt/format.h>

namespace humanav::passes {

void NoEffectCheck::report(const SolverFindings& findings, PassContext& context) {
  for (const StatementFinding& f : findings.no_effect) {
    auto& d = context.diagnostics.report(
        DiagId::NoEffect, f.range,
        fmt::format("removing this statement leaves the same answer sets under the knowledge base {}",
                    context.solver->scope(true)));
    d.note("the knowledge base or the other statements already give what it says");
  }
}

}  // namespace humanav::passes
