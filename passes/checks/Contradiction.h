// [contradiction]: no answer set is left. Static cases, found while the statements stream by (no
// knowledge base needed): a ground fact and a constraint against it (`p.` and `:- p.`), an atom and
// its classical negation as facts (`p.` and `-p.`), `:- not p.` with `:- p.`. The ground facts are
// indexed up to kMaxFacts (a million-fact file costs no more than that). With --kb, solver-backed:
// the smallest set of the program's statements that leave no plan together with the knowledge base
// (passes/SolverAnalysis.h), each pointed to with a note.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "passes/Pass.h"

namespace humanav::passes {

class ContradictionCheck : public Pass {
 public:
  static constexpr std::size_t kMaxFacts = 100000;

  void initialize(PassContext& context) override;
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
  bool needsProgram() const override { return with_kb_; }
  void runOnProgram(ir::Program& program, PassContext& context) override;

 private:
  struct Seen {
    SourceRange range;
    std::string key;  // the ground atom, e.g. "-blocked(1,straight)"
  };
  void contradiction(PassContext& context, SourceRange at, SourceRange other, std::string message, std::string note);

  bool with_kb_ = false;
  bool found_ = false;
  std::unordered_map<std::string, Seen> facts_, forbidden_, required_;
};

}  // namespace humanav::passes
