// [vacuous-constraint]: a constraint that can never fire under the knowledge base for the horizon (a body atom is never
// true); solver-backed, with --kb. The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class VacuousConstraintCheck : public Pass {
 public:
  void initialize(PassContext& context) override;
  bool needsProgram() const override { return with_kb_; }
  void runOnProgram(ir::Program& program, PassContext& context) override;

 private:
  bool with_kb_ = false;  // only with --kb is the program kept for it
};

}  // namespace humanav::passes
