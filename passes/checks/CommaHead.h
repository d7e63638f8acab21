// [comma-head] for `a, b :- c.`: clingo reads ',' between head atoms as 'or' (gringo's
// `disjunctionsep`; checked with the binary: `c. a, b :- c.` has the two answer sets {c,a} and
// {c,b}). A model that writes `X="a", Y="b" :- ...` or `turn_left(1), slow(1) :- ...` almost always
// meant 'and'. The frontend keeps the statement as the disjunction clingo reads (emitted as ';', 'v'
// or '|'); this warning says so, with the two-rule "and" as the fix-it and ';' for "or" in a note.
// Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class CommaHeadCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
};

}  // namespace humanav::passes
