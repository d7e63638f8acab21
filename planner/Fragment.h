// The constraint fragment: which statements constraints handed to the planner may contain
// (docs/planner.md, "The constraint fragment"). Inside it, the planner's symbolic verifier is exact:
// the plans of KB + constraints are the plans of KB that satisfy the integrity constraints, with
// the constraints' own rules evaluated on them. Everything that acts on the knowledge base in any
// other way is refused at the statement:
//   [kb-input-defined]  the horizon (step/1, start/3), a fact about the road (an input), an internal;
//   [outside-fragment]  a knowledge-base output defined (`detour(1).`, `cross_left(1).`), #external,
//                       #edge, #heuristic, #project, #program, a choice, a disjunction or a
//                       classically negated head, weak constraints and #minimize/#maximize, and
//                       negation through recursion among the constraints' own predicates.
// With `allow_outside` the [outside-fragment] statements are let through (warnings, not errors) and
// listed: the planner then plans with them, and verify/gate say that the meaning is not proven.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::planner {

struct FragmentOptions {
  bool builtin_kb = true;      // the built-in handbook: its schema names inputs, outputs and internals
  int horizon_steps = 0;       // `step(N).` with 1 <= N <= horizon_steps only repeats a horizon fact
  bool allow_outside = false;  // --allow-outside-fragment
  // The predicates (name, arity) that a --kb FILE defines (empty with the built-in handbook).
  std::set<std::pair<std::string, std::size_t>> kb_defined;
};

struct FragmentResult {
  bool ok = true;                    // nothing refused
  std::vector<SourceRange> outside;  // statements let through by allow_outside (their ranges)
};

// Checks every statement of `program` (constraints, or the code of an LLM reply) and reports what
// is refused. `program` is the whole constraint input, so that recursion across statements is seen.
FragmentResult checkConstraintFragment(const ir::Program& program, const FragmentOptions& options,
                                       DiagnosticEngine& diagnostics);

}  // namespace humanav::planner
