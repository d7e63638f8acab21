#include "passes/checks/SubsumedConstraint.h"

#include <fmt/format.h>

namespace humanav::passes {

void SubsumedConstraintCheck::report(const SolverFindings& findings, PassContext& context) {
  for (const StatementFinding& f : findings.subsumed) {
    bool by_kb = f.because.empty();
    auto& d = context.diagnostics.report(
        DiagId::SubsumedConstraint, f.range,
        by_kb ? fmt::format("this constraint is implied by the knowledge base: it never removes an answer set {}",
                            context.solver->scope(true))
              : fmt::format("this constraint is implied by {}: it never removes an answer set they leave {}",
                            f.because.size() == 1 ? "another statement" : "other statements",
                            context.solver->scope(true)));
    for (const SourceRange& other : f.because)
      d.note(fmt::format("implied by '{}'", context.sources.text(other)), other);
    if (by_kb) d.note(f.reason);
    d.note("removing it leaves the same answer sets ('humanav fix' removes it)");
    d.fix(f.range, "");
  }
}

}  // namespace humanav::passes
