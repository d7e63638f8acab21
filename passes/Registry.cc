// The pipeline: one line per check, in the order they run. A check's name is its primary
// diagnostic id; the class lives in passes/checks/<Name>.h/.cc (see passes/README.md).
#include "passes/Registry.h"

#include "passes/checks/ArityMismatch.h"
#include "passes/checks/AtomAsTerm.h"
#include "passes/checks/CommaHead.h"
#include "passes/checks/Contradiction.h"
#include "passes/checks/DialectMixing.h"
#include "passes/checks/DuplicateRule.h"
#include "passes/checks/NoEffect.h"
#include "passes/checks/PrologOr.h"
#include "passes/checks/ScriptCall.h"
#include "passes/checks/SingletonVariable.h"
#include "passes/checks/SortMismatch.h"
#include "passes/checks/SubsumedConstraint.h"
#include "passes/checks/UndefinedPredicate.h"
#include "passes/checks/UnsafeVariable.h"
#include "passes/checks/UnusedRule.h"
#include "passes/checks/VacuousConstraint.h"

namespace humanav::passes {

namespace {
void registerAll(CheckRegistry& r) {
  // --- statement-local static checks
  r.registerCheck<DialectMixingCheck>(DiagId::DialectMixing);
  r.registerCheck<PrologOrCheck>(DiagId::PrologSyntax);
  r.registerCheck<CommaHeadCheck>(DiagId::CommaHead);
  r.registerCheck<ScriptCallCheck>(DiagId::ScriptRefused);
  r.registerCheck<UnsafeVariableCheck>(DiagId::UnsafeVariable);
  r.registerCheck<SingletonVariableCheck>(DiagId::SingletonVariable);
  r.registerCheck<SortMismatchCheck>(DiagId::SortMismatch);
  r.registerCheck<AtomAsTermCheck>(DiagId::AtomAsTerm);
  // --- program-level static checks (stream, report in finish())
  r.registerCheck<UndefinedPredicateCheck>(DiagId::UndefinedPredicate);
  r.registerCheck<ArityMismatchCheck>(DiagId::ArityMismatch);
  r.registerCheck<UnusedRuleCheck>(DiagId::UnusedRule);
  r.registerCheck<DuplicateRuleCheck>(DiagId::DuplicateRule);
  // --- the whole program; solver-backed with --kb (passes/SolverAnalysis.h)
  r.registerCheck<ContradictionCheck>(DiagId::Contradiction);
  r.registerCheck<SubsumedConstraintCheck>(DiagId::SubsumedConstraint);
  r.registerCheck<VacuousConstraintCheck>(DiagId::VacuousConstraint);
  r.registerCheck<NoEffectCheck>(DiagId::NoEffect);
}
}  // namespace

const CheckRegistry::Entry* CheckRegistry::find(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.name() == name) return &e;
  return nullptr;
}

const CheckRegistry& checkRegistry() {
  static const CheckRegistry registry = [] {
    CheckRegistry r;
    registerAll(r);
    return r;
  }();
  return registry;
}

}  // namespace humanav::passes
