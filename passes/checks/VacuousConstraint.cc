#include "passes/checks/VacuousConstraint.h"

#include <fmt/format.h>

#include "passes/SolverAnalysis.h"

namespace humanav::passes {
namespace {

class VacuousConstraintCheck : public Pass {
 public:
  std::string_view name() const override { return "vacuous-constraint"; }
  std::string_view description() const override {
    return "constraints that can never fire under the knowledge base for the horizon (with --kb)";
  }
  std::vector<DiagId> reports() const override { return {DiagId::VacuousConstraint}; }

  void runOnProgram(ir::Program& program, PassContext& context) override {
    if (!context.solver) return;
    const SolverFindings& findings = context.solver->findings(program.dialect, context.diagnostics);
    for (const StatementFinding& f : findings.vacuous) {
      auto& d = context.diagnostics.report(
          DiagId::VacuousConstraint, f.range,
          fmt::format("this constraint can never fire: {} (horizon {})", f.reason, context.solver->horizon));
      d.note("it constrains nothing; check the predicate names and the junction numbers against the horizon");
    }
  }
};

}  // namespace

std::unique_ptr<Pass> createVacuousConstraintCheck() { return std::make_unique<VacuousConstraintCheck>(); }

}  // namespace humanav::passes
