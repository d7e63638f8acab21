// [prolog-syntax] for `;` used as "or" between body literals (`a :- b ; c.`): Prolog's
// disjunction, which clingo reads as "and" (so `a` needs both) and DLV does not read at all.
// clingo programmers write `;` for "and" too (`p :- q(X) : r(X); s.`, `b :- a(X), c(X); v.`), so
// it is reported only between two alternatives: atoms of one predicate, or over the same
// variables (`cross_left(T) ; cross_right(T)`), neither of them conditional. The frontend reports the other Prolog-isms
// (is, \+, =<, \=, !, lists). Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class PrologOrCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
};

}  // namespace humanav::passes
