// [unsafe-variable]: a variable that no positive body literal binds (clingo rejects such rules,
// DLV reports a safety error). Statement-local.
#pragma once

#include <set>
#include <string>

#include "passes/Pass.h"

namespace humanav::passes {

class UnsafeVariableCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;

  using ConstNames = std::set<std::string, std::less<>>;

 private:
  ConstNames consts_;  // the #const names seen so far: they may stand for numbers
};

}  // namespace humanav::passes
