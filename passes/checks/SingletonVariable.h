// [singleton-variable]: a named variable that occurs once in its statement, inside a positive atom
// (where it binds nothing anything else reads): a typo for another variable, or a don't-care that
// should be '_'. Occurrences elsewhere are unsafe and [unsafe-variable] reports them. Names that
// start with '_' are don't-cares by convention and never reported. Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class SingletonVariableCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;

 private:
  SourceRange last_;  // a pool `edge(X,Y;Y,X)` becomes several statements with one range
};

}  // namespace humanav::passes
