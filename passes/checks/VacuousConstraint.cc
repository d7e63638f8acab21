#include "passes/checks/VacuousConstraint.h"

#include <fmt/format.h>

#include "passes/SolverAnalysis.h"

namespace humanav::passes {

void VacuousConstraintCheck::initialize(PassContext& context) { with_kb_ = context.knowledge != nullptr; }

void VacuousConstraintCheck::runOnProgram(ir::Program& program, PassContext& context) {
  if (!context.solver) return;
  const SolverFindings& findings = context.solver->findings(program.dialect, context.diagnostics);
  for (const StatementFinding& f : findings.vacuous) {
    auto& d = context.diagnostics.report(
        DiagId::VacuousConstraint, f.range,
        fmt::format("this constraint can never fire: {} (horizon {})", f.reason, context.solver->horizon));
    d.note("it constrains nothing; check the predicate names and the junction numbers against the horizon");
  }
}

}  // namespace humanav::passes
