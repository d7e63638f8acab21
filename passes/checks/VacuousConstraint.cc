#include "passes/checks/VacuousConstraint.h"

#include <fmt/format.h>

namespace humanav::passes {

void VacuousConstraintCheck::report(const SolverFindings& findings, PassContext& context) {
  for (const StatementFinding& f : findings.vacuous) {
    auto& d = context.diagnostics.report(
        DiagId::VacuousConstraint, f.range,
        fmt::format("this constraint can never fire: {} ({})", f.reason, context.solver->scope()));
    d.note("it constrains nothing; check the predicate names and the junction numbers against the horizon");
  }
}

}  // namespace humanav::passes
