// [subsumed-constraint]: a constraint implied by another one or by the knowledge base (removing it changes nothing);
// solver-backed, with --kb. The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include "passes/checks/SolverFindingsCheck.h"

namespace humanav::passes {

class SubsumedConstraintCheck : public SolverFindingsCheck {
 protected:
  void report(const SolverFindings& findings, PassContext& context) override;
};

}  // namespace humanav::passes
