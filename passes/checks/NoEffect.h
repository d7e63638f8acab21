// [no-effect]: a statement whose removal leaves the same answer sets under the knowledge base and the scenarios;
// solver-backed, with --kb. The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class NoEffectCheck : public Pass {
 public:
  void initialize(PassContext& context) override;
  bool needsProgram() const override { return with_kb_; }
  void runOnProgram(ir::Program& program, PassContext& context) override;

 private:
  bool with_kb_ = false;  // only with --kb is the program kept for it
};

}  // namespace humanav::passes
