// [undefined-predicate]: a predicate read in a body (or #show, a query) that nothing defines: no
// rule, fact, choice, #external or #defined, and, with --kb, not a knowledge-base predicate. A
// warning without --kb (a general linter cannot know what the caller adds), an error with it.
// "Did you mean" by spelling, shared words, arity and sort (passes/Suggestions.h). A name that is
// defined under another arity is [arity-mismatch]'s. Program-level (reads DefUseIndex).
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class UndefinedPredicateCheck : public Pass {
 public:
  void initialize(PassContext& context) override;
  void finish(PassContext& context) override;
};

}  // namespace humanav::passes
