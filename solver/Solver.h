// The embedded clingo 5.4.1: ground and solve emitted clingo text, with diagnostics mapped back
// through the emitter's source map. Multi-shot: add parts, ground, assign externals, solve again.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "backend/Emitter.h"
#include "ir/Diagnostic.h"
#include "solver/Stats.h"

namespace humanav::solver {

enum class Reasoning : std::uint8_t { Enumerate, Brave, Cautious, Optimal };

struct SolveOptions {
  std::size_t model_limit = 0;    // 0 = all
  double time_limit_seconds = 0;  // 0 = none; on expiry the result is Unknown and [solver-timeout] is reported
  Reasoning reasoning = Reasoning::Enumerate;  // Optimal: only optimal models (for optimisation problems)
  bool allow_scripts = false;                  // otherwise programs containing #script are refused before grounding
  // How a model's shown atoms are returned: clingo's text (Model::atoms, sorted) and/or as symbols
  // (Model::symbols, no formatting: what the planner reads plans from).
  bool text_atoms = true;
  bool symbol_atoms = false;
  // With symbol_atoms: read only the atoms of these signatures (name, arity), by their solver
  // literals, looked up once per solve, instead of the shown atoms that clingo collects for every
  // model. Model::symbols then stays empty; Model::watched indexes SolveResult::watched_atoms.
  std::vector<std::pair<std::string, int>> watched_signatures{};
};

// One argument of a shown atom, read from clingo's symbol without formatting it.
struct ModelArg {
  enum class Kind : std::uint8_t { Number, Constant, Other };
  Kind kind = Kind::Other;
  std::int64_t number = 0;  // Number
  std::string_view name;    // Constant: the name (clingo's interned string, lives as long as the process)
  std::string text;         // Other (strings, functions, negative constants): clingo's text of the argument
};

// A shown atom as a name and arguments (clingo's symbol, not its text).
struct ModelAtom {
  std::string_view name;  // clingo's interned string; empty for a shown term that is not a function
  bool negative = false;  // classically negated (-p(1))
  std::vector<ModelArg> args;
};

struct Model {
  std::vector<std::string> atoms;   // the shown atoms, clingo's text, sorted (when text_atoms)
  std::vector<std::int64_t> costs;  // optimisation costs, highest priority first
  bool optimal = false;
  std::vector<ModelAtom>
      symbols{};  // the shown atoms in clingo's order (when symbol_atoms); last, so
                  // that {atoms, costs, optimal} still initialises a Model (no -Wmissing-field-initializers)
  std::vector<std::uint32_t> watched{};  // the true atoms of the watched signatures (SolveResult::watched_atoms)
};

enum class SolveStatus : std::uint8_t { Satisfiable, Unsatisfiable, Unknown, Error };

struct SolveResult {
  SolveStatus status = SolveStatus::Unknown;
  std::vector<Model> models;    // in order found (for Brave/Cautious: the final consequences)
  std::size_t model_count = 0;  // models enumerated
  bool exhausted = false;       // the search space was fully explored
  std::optional<std::vector<std::int64_t>> optimum;
  double seconds = 0;
  bool interrupted = false;              // interruptSearch() stopped the search (the models are those found so far)
  std::vector<ModelAtom> watched_atoms;  // every atom of SolveOptions::watched_signatures, in the grounding
};

// Asks every live Solver to stop its search as soon as it can; a search that starts later stops at
// once. Async-signal-safe (a signal handler of the CLI calls it; the library installs none). The
// results say `interrupted`, with status Unknown, or Satisfiable when models were found.
void interruptSearch() noexcept;
bool searchInterrupted() noexcept;

class Solver {
 public:
  Solver(DiagnosticEngine& diagnostics, SolveOptions options = {});
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Adds program text to a part (`base` by default). `map` (optional) maps the text's lines back to
  // original sources for clingo's messages. Returns false when clingo rejects the text.
  bool add(const std::string& text, const backend::SourceMap* map = nullptr, const std::string& part = "base",
           const std::vector<std::string>& params = {});
  // The same for text that humanav's own emitter wrote (the handbook, the constraints as lowered,
  // facts and #show lines), when a rejection ends the solver's use anyway: clingo parses it once,
  // not twice. add() parses first without side effects so that a rejected text leaves the program
  // untouched and the solver usable; here a rejection (a bug of the emitter) makes the solver
  // unusable, with clingo's messages reported as by add(). #script and #include are refused alike.
  bool addEmitted(const std::string& text, const backend::SourceMap* map = nullptr, const std::string& part = "base",
                  const std::vector<std::string>& params = {});
  // Grounds the given parts (default: base).
  bool ground(const std::vector<std::pair<std::string, std::vector<std::string>>>& parts = {{"base", {}}});
  // Sets an external atom given as clingo text, e.g. "junction(2,roundabout)"; value true/false/free.
  bool assignExternal(const std::string& atom, std::optional<bool> value);
  bool releaseExternal(const std::string& atom);
  // Adds statements to `base` with the atom `guard` (clingo text, e.g. "g(3)") appended to the body of
  // every rule, constraint, weak constraint and directive with a body, so that assumptions on the guard
  // switch the whole group on or off (used by minimalConflict). Returns false when the text is rejected.
  bool addGuarded(const std::string& text, const std::string& guard);
  // Solves under assumptions (atoms as text; a leading '-' or "not " means assumed false).
  SolveResult solve(const std::vector<std::string>& assumptions = {});
  SolveResult solve(const SolveOptions& options, const std::vector<std::string>& assumptions = {});
  // Records every later add, ground and solve into `stats` (nullptr: none); it must outlive the solver.
  void setStats(Stats* stats);

 private:
  bool addText(const std::string& text, const backend::SourceMap* map, const std::string& part,
               const std::vector<std::string>& params, bool check_first);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot convenience: add, ground, solve.
SolveResult solveText(const std::string& text, const backend::SourceMap* map, DiagnosticEngine& diagnostics,
                      const SolveOptions& options = {});

}  // namespace humanav::solver
