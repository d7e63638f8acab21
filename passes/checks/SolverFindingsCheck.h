// The shape of the solver-backed checks ([subsumed-constraint], [vacuous-constraint],
// [no-effect]): they run only with --kb (then the program is kept for them), over the whole
// program, and each reports its part of the findings that the shared solver analysis computes once
// for all three (passes/SolverAnalysis.h). A check of this kind says only how it reports.
#pragma once

#include "passes/Pass.h"
#include "passes/SolverAnalysis.h"

namespace humanav::passes {

class SolverFindingsCheck : public Pass {
 public:
  void initialize(PassContext& context) override { with_kb_ = context.knowledge != nullptr; }
  bool needsProgram() const override { return with_kb_; }
  void runOnProgram(ir::Program& program, PassContext& context) override {
    if (!context.solver) return;
    report(context.solver->findings(program.dialect, context.diagnostics), context);
  }

 protected:
  // Reports this check's findings (context.solver is set).
  virtual void report(const SolverFindings& findings, PassContext& context) = 0;

 private:
  bool with_kb_ = false;  // only with --kb is the program kept for it
};

}  // namespace humanav::passes
