// [vacuous-constraint]: a constraint that can never fire under the knowledge base for the horizon (a body atom is never
// true); solver-backed, with --kb. The findings come from the shared solver analysis (passes/SolverAnalysis.h).
#pragma once

#include "passes/checks/SolverFindingsCheck.h"

namespace humanav::passes {

class VacuousConstraintCheck : public SolverFindingsCheck {
 protected:
  void report(const SolverFindings& findings, PassContext& context) override;
};

}  // namespace humanav::passes
