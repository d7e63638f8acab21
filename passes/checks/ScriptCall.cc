#include "passes/checks/ScriptCall.h"

#include <fmt/format.h>

#include "ir/Visitor.h"

namespace humanav::passes {

void ScriptCallCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  if (context.allow_scripts || !s.features.has(Feature::ExternalFunction)) return;
  ir::visit(s, [&](const ir::Term& t) {
    if (t.kind != ir::TermKind::External) return;
    context.diagnostics
        .report(DiagId::ScriptRefused, t.range,
                fmt::format("'@{}(...)' calls a script function, which runs arbitrary code while grounding; script "
                            "calls are refused in untrusted input",
                            t.name.str()))
        .note(
            "compute the value with ASP arithmetic or facts instead, or pass --allow-scripts if the program and "
            "its #script are trusted");
  });
}

}  // namespace humanav::passes
