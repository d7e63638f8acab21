// Passes over the program IR: read-only checks and (later) transforms, run by the PassManager.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::passes {

struct SolverContext;  // passes/SolverAnalysis.h

struct PassContext {
  const SourceManager& sources;
  DiagnosticEngine& diagnostics;
  Dialect dialect = Dialect::Auto;  // the dialect the program was read as
  SolverContext* solver = nullptr;  // with --kb: the knowledge base and scenarios (solver-backed checks)
};

class Pass {
 public:
  virtual ~Pass() = default;
  virtual std::string_view name() const = 0;         // the --passes= name, e.g. "unsafe-variable"
  virtual std::string_view description() const = 0;  // one line for --list-passes
  virtual std::vector<DiagId> reports() const = 0;   // the diagnostic ids this pass may report

  // A statement-local pass looks at one statement at a time, so `check` can stream huge inputs
  // without keeping them. Other passes need the whole program.
  virtual bool statementLocal() const { return false; }
  virtual void runOnStatement(const ir::Statement& /*statement*/, PassContext& /*context*/) {}
  virtual void runOnProgram(ir::Program& program, PassContext& context) {
    for (const ir::Statement& s : program.statements) runOnStatement(s, context);
  }
};

struct PassInfo {
  std::string_view name;
  std::unique_ptr<Pass> (*create)();
};

// Every pass, in pipeline order (passes/Registry.cc: one line per pass).
const std::vector<PassInfo>& registeredPasses();

}  // namespace humanav::passes
