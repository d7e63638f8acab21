// A planning problem: the knowledge base, the scenario facts, the horizon and the constraints,
// parsed once and emitted for clingo, with every constraint statement behind its own guard atom so
// that one grounding serves plan, verify (constraints on / expected sequence on) and drive.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "backend/Emitter.h"
#include "ir/Diagnostic.h"
#include "ir/Ir.h"
#include "kb/KnowledgeBase.h"
#include "solver/Stats.h"

namespace humanav::planner {

using Traffic = kb::TrafficSide;

// The predicates the planner adds to the program it grounds (guards, the expectation, sensor
// bridges, explanation probes); constraint files that name one of them are refused
// ([reserved-name]). Other `hv_` names (the emitters' fresh auxiliaries, e.g. `hv_agg` in the
// output of `fix --to dlv`) are the user's to keep.
inline constexpr std::string_view kReservedPredicates[] = {
    "hv_body", "hv_expect", "hv_fire", "hv_follows",  "hv_in",
    "hv_len",  "hv_lit",    "hv_mode", "hv_support",  "hv_on",
    "hv_rm",   "hv_rmv",    "hv_viol", "hv_violated", "hv_unwritable_fact"};
bool isReservedPredicate(std::string_view name);

// One extrinsic fact (a scenario line or a sensor event), as clingo text, with where it came from.
struct SensorFact {
  std::string atom;   // e.g. "sensed(2,roundabout)"
  SourceRange range;  // the line of the scenario file or event stream
};

struct ProblemOptions {
  std::string kb_file;                           // --kb FILE; empty: the embedded handbook
  FileId kb_buffer = kInvalidFile;               // --kb already read by the caller (wins over kb_file)
  std::vector<FileId> constraint_files;          // constraints or raw LLM replies (parsed by load)
  std::vector<ir::Program> constraint_programs;  // constraints the caller parsed already (the CLI)
  Dialect constraints_dialect = Dialect::Auto;   // --from
  std::vector<SensorFact> scenario;              // --scenario: facts already read by kb::loadScenario
  int horizon = 3;
  Traffic traffic = Traffic::Right;
  // With the built-in handbook (no kb_file): take its clingo text and source map as compiled at
  // build time (planner/CompiledKb.h) instead of parsing and emitting it. kbProgram() is then
  // empty, so explanations (which read the handbook's IR) need this off.
  bool compiled_kb = false;
  // --allow-outside-fragment: statements outside the constraint fragment (planner/Fragment.h) are
  // warned about instead of refused, and listed in outsideFragment().
  bool allow_outside_fragment = false;
  solver::Stats* stats = nullptr;  // --stats: every parse, emit, add, ground and solve is recorded here
};

// One constraint-file statement, the unit of guards, explanations and minimal conflicts.
struct ConstraintStatement {
  ir::Statement statement;
  std::string clingo;  // the statement alone, emitted for clingo (no guard)
  std::string guard;   // its guard atom, e.g. "hv_on(3)"
  SourceRange range;   // where it is written (in the reply, for an LLM reply)
};

class Problem {
 public:
  // Parses and emits everything; returns nullopt when an input has errors (reported to `diagnostics`).
  static std::optional<Problem> load(const ProblemOptions& options, SourceManager& sources,
                                     DiagnosticEngine& diagnostics);

  int horizon() const { return horizon_; }
  Traffic traffic() const { return traffic_; }

  // The handbook's IR (empty when loaded with compiled_kb).
  const ir::Program& kbProgram() const { return kb_program_; }
  solver::Stats* stats() const { return stats_; }
  const backend::EmitResult& kbEmitted() const { return kb_emitted_; }
  // The handbook's program holds the horizon and traffic facts too (appended, emitted together);
  // this is any further fixed text (empty today, kept for callers that add it separately).
  const std::string& horizonText() const { return horizon_text_; }
  const std::vector<SensorFact>& scenarioFacts() const { return scenario_facts_; }
  std::string scenarioText() const;  // the scenario facts as clingo facts
  const std::vector<ConstraintStatement>& constraints() const { return constraints_; }
  // All constraint statements with their guard literal added to the body, and the #external
  // declarations of the guards; with its source map.
  const backend::EmitResult& guardedConstraints() const { return guarded_; }
  std::string guardExternals() const;  // "#external hv_on(0). ..."
  // How to emit further statements for the same program (the checks' probes): for clingo, with the
  // handbook's `#const maxint` (merged with the constraints' #maxint) bounding #int and DLV
  // arithmetic, without declaring it again.
  backend::EmitOptions besideKbEmitOptions() const;

  // KB + horizon + scenario, for one-shot solving (used by benchmarks and the from-scratch path).
  std::string baseText() const;

  // The same problem over every route of `from`..`to` junctions at once: the handbook without
  // step/1 and start/3 facts, which horizonText() derives from one chosen `hv_len(N)` (the route
  // length is a choice of the solver, so one grounding covers every length; the start stays at
  // 2N+1 as for a fixed horizon N). The bound #maxint is the one of `to`. nullopt when
  // 1 <= from <= to does not hold or the handbook cannot be emitted (diagnosed).
  std::optional<Problem> overRouteLengths(int from, int to, SourceManager& sources,
                                          DiagnosticEngine& diagnostics) const;
  // 0 for a problem of one horizon; `from` of overRouteLengths (and horizon() is `to`).
  int routeFrom() const { return route_from_; }
  // The built-in handbook (not a --kb file): its schema and the locality the route bound relies on.
  bool builtinKb() const { return builtin_kb_; }
  // The statements let through by allow_outside_fragment: verify cannot prove what they mean.
  const std::vector<SourceRange>& outsideFragment() const { return outside_fragment_; }
  std::int64_t maxint() const { return maxint_; }

 private:
  bool emitKb(int steps, bool with_start, SourceManager& sources, DiagnosticEngine& diagnostics);

  int horizon_ = 3;
  Traffic traffic_ = Traffic::Right;
  solver::Stats* stats_ = nullptr;
  ir::Program kb_program_;
  backend::EmitResult kb_emitted_;
  std::string horizon_text_;
  std::int64_t maxint_ = 0;  // the bound the handbook declares for the whole program
  int route_from_ = 0;
  std::vector<SourceRange> outside_fragment_;
  bool compiled_ = false;
  bool builtin_kb_ = true;
  FileId handbook_file_ = kInvalidFile;
  std::size_t handbook_statements_ = 0;  // kb_program_ without the horizon and traffic facts
  std::vector<SensorFact> scenario_facts_;
  std::vector<ConstraintStatement> constraints_;
  backend::EmitResult guarded_;
};

// The guard atom of constraint statement `index`.
std::string guardAtom(std::size_t index);

// Parses a constraints file, or the code in a raw LLM reply, with the given dialect.
std::optional<ir::Program> parseConstraintFile(FileId file, Dialect dialect, SourceManager& sources,
                                               DiagnosticEngine& diagnostics);

// `statement` with `guard` added to every body it has (rules, weak constraints, optimisation
// elements); directives without a body are returned unchanged.
ir::Statement withGuard(const ir::Statement& statement, const std::string& guard_predicate, std::int64_t index);

}  // namespace humanav::planner
