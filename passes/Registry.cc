// The pipeline: one line per pass, in the order they run.
#include "passes/Pass.h"
#include "passes/checks/Contradiction.h"
#include "passes/checks/NoEffect.h"
#include "passes/checks/SubsumedConstraint.h"
#include "passes/checks/UnsafeVariable.h"
#include "passes/checks/VacuousConstraint.h"

namespace humanav::passes {

const std::vector<PassInfo>& registeredPasses() {
  static const std::vector<PassInfo> passes = {
      {"unsafe-variable", &createUnsafeVariableCheck},
      {"contradiction", &createContradictionCheck},
      {"subsumed-constraint", &createSubsumedConstraintCheck},
      {"vacuous-constraint", &createVacuousConstraintCheck},
      {"no-effect", &createNoEffectCheck},
  };
  return passes;
}

}  // namespace humanav::passes
