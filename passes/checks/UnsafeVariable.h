// [unsafe-variable]: a variable that no positive body literal binds (clingo rejects such rules,
// DLV reports a safety error). Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class UnsafeVariableCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
};

}  // namespace humanav::passes
