// [arity-mismatch]: a predicate used with an arity under which nothing defines it while the same
// name is defined with another arity (`cross_left(T, left)` where only cross_left/1 exists), and,
// with --kb, any atom of a knowledge-base input or output with another arity than the KB's. An
// error with --kb; without it a warning, since clingo accepts p/1 and p/2 as two predicates.
// Program-level (reads DefUseIndex and SignatureTable).
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class ArityMismatchCheck : public Pass {
 public:
  void initialize(PassContext& context) override;
  void finish(PassContext& context) override;
};

}  // namespace humanav::passes
