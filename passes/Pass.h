// Passes over the program IR: the checks of `humanav check` (and of fix and gate), run by the
// PassManager. How to write one: passes/README.md.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"
#include "passes/Analysis.h"
#include "passes/Knowledge.h"

namespace humanav::passes {

struct SolverContext;  // passes/SolverAnalysis.h

// What every check may read. Filled by the caller (cmd_check.cc, fix, gate) once per run.
struct PassContext {
  // Every option at its default; the caller sets those it has.
  PassContext(const SourceManager& sources_in, DiagnosticEngine& diagnostics_in, AnalysisManager& analyses_in)
      : sources(sources_in), diagnostics(diagnostics_in), analyses(analyses_in) {}

  const SourceManager& sources;
  DiagnosticEngine& diagnostics;
  AnalysisManager& analyses;
  Dialect dialect = Dialect::Auto;       // the dialect the program was read as (--from, or what auto chose)
  Dialect requested = Dialect::Auto;     // --from as given (Auto: the dialect was inferred)
  std::optional<Dialect> target;         // --to: the dialect the program is meant for
  const Knowledge* knowledge = nullptr;  // --kb: the knowledge base's predicates and sorts; null without --kb
  int horizon = 0;                       // --horizon (0: not given)
  bool allow_scripts = false;            // --allow-scripts: #script and @f(...) are trusted
  SolverContext* solver = nullptr;       // --kb with a whole program: the KB problems of the solver-backed checks
};

class Pass {
 public:
  virtual ~Pass() = default;

  // The check's name is its primary diagnostic id, given once at registration (Registry.cc).
  std::string_view name() const { return diagInfo(id_).id; }
  DiagId id() const { return id_; }
  // Every id this check reports: the primary one first (--list-passes prints them; the manager
  // skips a check whose ids are all silenced with --no-warn).
  const std::vector<DiagId>& reports() const { return reports_; }

  // Before the first statement: ask for the analyses finish() will read (context.analyses.require<T>()).
  virtual void initialize(PassContext& /*context*/) {}
  // Every statement, in source order, one at a time: `check` streams, so a statement is gone after
  // this call. Keep summaries, not statements.
  virtual void runOnStatement(const ir::Statement& /*statement*/, PassContext& /*context*/) {}
  // After the last statement: program-level checks report here from their summaries and analyses.
  virtual void finish(PassContext& /*context*/) {}
  // Checks that need the whole program (the solver-backed ones) say so; the caller then keeps the
  // statements and calls runOnProgram after finish().
  virtual bool needsProgram() const { return false; }
  virtual void runOnProgram(ir::Program& /*program*/, PassContext& /*context*/) {}

 private:
  friend class CheckRegistry;
  DiagId id_ = DiagId::SyntaxError;
  std::vector<DiagId> reports_;
};

}  // namespace humanav::passes
