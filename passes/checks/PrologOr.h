// [prolog-syntax] for `;` used as "or" between body literals (`a :- b ; c.`): Prolog's
// disjunction, which clingo reads as "and" (so `a` needs both) and DLV does not read at all. A `;`
// right after a conditional literal (`p :- q(X) : r(X); s.`) is clingo's own separator and is
// fine. The frontend reports the other Prolog-isms (is, \+, =<, \=, !, lists). Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class PrologOrCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
};

}  // namespace humanav::passes
