// [sort-mismatch] (with --kb): an argument of a knowledge-base predicate that cannot be of its
// sort (kb/schema.def, ir/Sort.h): a step written as a constant (`cross_left(t1)`: the variable
// was written in lower case), an exit outside 1..4, a direction or junction kind the KB does not
// know, a step beyond --horizon; a variable used as two different sorts in one statement; and a
// comparison between two sorts (a step compared with an exit number). Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class SortMismatchCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
};

}  // namespace humanav::passes
