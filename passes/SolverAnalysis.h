// The solver-backed analysis shared by the checks `contradiction`, `subsumed-constraint`,
// `vacuous-constraint` and `no-effect` (and by `humanav fix` to prove a removal harmless).
//
// One grounding per scenario: the knowledge base, the horizon, the scenario facts and every
// statement of the program behind its own guard atom (planner::Problem), plus, for each integrity
// constraint i, `hv_fire(i) :- BODY_i.` and, for each plain positive atom k of its body,
// `hv_lit(i,k) :- ATOM_k.`. Every question is then one solve under assumptions:
//   contradiction  all guards on is UNSAT; a subset-minimal set of guards that stays UNSAT
//                  (deletion-based) is the conflict. KB + scenario alone UNSAT is not the program's.
//   vacuous        guards off, hv_fire(i) assumed: UNSAT (the body never holds under the KB) and
//                  some hv_lit(i,k) alone is UNSAT too (a body atom that is never true).
//   subsumed       the same UNSAT without such an atom (the KB implies the constraint), or UNSAT
//                  with the other remaining guards on (they imply it; a minimal set of them is named).
//   no-effect      the answer sets (the shown plan atoms) with guard i off equal those with it on.
// A constraint or statement counts only when it holds in every scenario (subsumed and no-effect:
// also on the longer route, see SolverScenario::longer_route). Statements are examined
// last to first, and one found removable is treated as removed for those before it, so that of two
// equal constraints only the later one is reported (removing both would change the answer sets).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"
#include "planner/Problem.h"

namespace humanav::passes {

// One scenario's problem: KB + horizon + that scenario's facts + the program's statements.
struct SolverScenario {
  std::string name;  // the scenario file, or "" for none
  const planner::Problem* problem = nullptr;
  // A longer route (the horizon plus two junctions): subsumed and no-effect statements must be so
  // there too, so that a constraint that is redundant only because the route is short is kept.
  // Vacuous constraints and contradictions are decided at the horizon itself.
  bool longer_route = false;
};

struct StatementFinding {
  std::size_t index = 0;             // into Problem::constraints() (the program's statements)
  SourceRange range;                 // the statement
  std::vector<SourceRange> because;  // the statements that imply it (subsumed), or empty
  std::string reason;                // e.g. "'cross_left(5)' is never true under the knowledge base"
};

struct SolverFindings {
  bool decided = true;                // false: a solve failed or timed out (diagnosed)
  bool kb_inconsistent = false;       // KB + scenario alone has no answer set
  std::string inconsistent_scenario;  // where the conflict (or the KB inconsistency) was found
  std::vector<SourceRange> conflict;  // minimal conflicting statements (contradiction)
  std::vector<StatementFinding> vacuous;
  std::vector<StatementFinding> subsumed;
  std::vector<StatementFinding> no_effect;
};

struct SolverAnalysisOptions {
  double time_limit_seconds = 60;    // per solve (generous: a loaded machine must not turn a proof into a timeout)
  std::size_t max_statements = 200;  // beyond this, only the contradiction is computed
  std::size_t max_models = 2000;     // no-effect compares at most this many answer sets
};

// Runs the whole analysis over every scenario. `program_dialect` is the dialect the program was
// read as (for emitting the probe rules).
SolverFindings analyseWithSolver(const std::vector<SolverScenario>& scenarios, Dialect program_dialect,
                                 DiagnosticEngine& diagnostics, const SolverAnalysisOptions& options = {});

// True when the program without the statements `removed` (indices into Problem::constraints()) has
// the plans of the whole program on every route and sensor report, in every scenario
// (planner::removalKeepsPlans; the longer-route problems add nothing to that); nullopt when no
// route bound covers the constraints or the solver could not decide.
std::optional<bool> plansUnchangedWithout(const std::vector<SolverScenario>& scenarios,
                                          const std::vector<std::size_t>& removed, SourceManager& sources,
                                          DiagnosticEngine& diagnostics);

// What the solver-backed checks are given (by `check`, `fix` and `gate` with --kb): one problem per
// scenario, all holding the same program. The findings are computed once, by the first check asking.
struct SolverContext {
  std::vector<SolverScenario> scenarios;
  SolverAnalysisOptions options;
  int horizon = 0;
  const SolverFindings& findings(Dialect program_dialect, DiagnosticEngine& diagnostics);
  // What a finding was decided on, for its message: "on a route of 3 junctions, with no sensor
  // report" or "..., in the scenario s.jsonl"; with `longer`, the route of horizon + 2 as well (the
  // subsumed and no-effect findings); with `scenario`, that one scenario (where a conflict was
  // found). Unlike verify's scope, these checks see one route length.
  std::string scope(bool longer = false, std::string_view scenario = {}) const;

 private:
  std::optional<SolverFindings> cached_;
};

// The statement index of `range` in a problem's constraints, or nullopt.
std::optional<std::size_t> statementIndex(const planner::Problem& problem, const SourceRange& range);

}  // namespace humanav::passes
