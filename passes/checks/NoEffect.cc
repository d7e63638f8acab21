#include "passes/checks/NoEffect.h"

#include <fmt/format.h>

#include "passes/SolverAnalysis.h"

namespace humanav::passes {
namespace {

class NoEffectCheck : public Pass {
 public:
  std::string_view name() const override { return "no-effect"; }
  std::string_view description() const override {
    return "statements whose removal leaves the same answer sets under the knowledge base (with --kb)";
  }
  std::vector<DiagId> reports() const override { return {DiagId::NoEffect}; }

  void runOnProgram(ir::Program& program, PassContext& context) override {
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
};

}  // namespace

std::unique_ptr<Pass> createNoEffectCheck() { return std::make_unique<NoEffectCheck>(); }

}  // namespace humanav::passes
