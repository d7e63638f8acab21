// [script-refused] for `@f(...)` terms: a call of a script function runs script code when clingo
// grounds the program. Without --allow-scripts the frontend refuses `#script` blocks; this check
// refuses the calls too, wherever they occur (an LLM reply may call `@f` with the script supplied
// elsewhere). Statement-local.
#pragma once

#include "passes/Pass.h"

namespace humanav::passes {

class ScriptCallCheck : public Pass {
 public:
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
};

}  // namespace humanav::passes
