// [no-effect]: a statement whose removal leaves the same answer sets under the knowledge base and the scenarios;
// solver-backed, with --kb. The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include "passes/checks/SolverFindingsCheck.h"

namespace humanav::passes {

class NoEffectCheck : public SolverFindingsCheck {
 protected:
  void report(const SolverFindings& findings, PassContext& context) override;
};

}  // namespace humanav::passes
