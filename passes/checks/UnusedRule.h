// [unused-rule]: a predicate the program derives (by rules, choices or facts) that nothing needs:
// no constraint, weak constraint, #minimize, #show, query or directive reads it, directly or
// through other rules, and, with --kb, it is not a knowledge-base predicate. Only reported when
// the program's output is known: with --kb, or when the program restricts its output with #show
// or a query (otherwise every atom is output and nothing is unused). Program-level (reads
// DependencyGraph and DefUseIndex).
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class UnusedRuleCheck : public Pass {
 public:
  void initialize(PassContext& context) override;
  void finish(PassContext& context) override;
};

}  // namespace humanav::passes
