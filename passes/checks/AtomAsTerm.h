// [atom-as-term] (with --kb): a knowledge-base atom written as one side of a comparison,
// `:- cross_left(1) = 0.` or `turned :- cross_left(T) == true, step(T).` In ASP a comparison is
// between values: `cross_left(1)` there is the function term, never equal to 0 or `true`, so the
// literal is always false (or, with `!=`, always true) and the statement silently does nothing or
// everything; clingo says nothing. LLMs write it for "is false"/"is true". The fix-it tests the atom
// (`not cross_left(1)` for `= 0`/`= false`, `cross_left(1)` for `= 1`/`= true`/`!= 0`); it changes
// the answer sets, so `humanav fix` does not apply it on its own. Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class AtomAsTermCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
};

}  // namespace humanav::passes
