// [contradiction]: no answer set is left. Static cases, found while the statements stream by (no
// knowledge base needed): a ground fact and a constraint against it (`p.` and `:- p.`), an atom and
// its classical negation as facts (`p.` and `-p.`), `:- not p.` with `:- p.`. The ground facts are
// indexed up to kMaxFacts (a million-fact file costs no more than that). With --kb, solver-backed:
// the smallest set of the program's statements that leave no plan together with the knowledge base
// (passes/SolverAnalysis.h), each pointed to with a note.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "passes/Pass.h"
#include "passes/analyses/Predicates.h"

namespace humanav::passes {

class ContradictionCheck : public Pass {
 public:
  static constexpr std::size_t kMaxFacts = 100000;

  void initialize(PassContext& context) override;
  void runOnStatement(const ir::Statement& statement, PassContext& context) override;
  bool needsProgram() const override { return with_kb_; }
  void runOnProgram(ir::Program& program, PassContext& context) override;

 private:
  // Ground atoms by their printed form ("-blocked(1,straight)"), and the predicates (with their
  // sign) they belong to: a statement whose predicate has no entry skips building its key.
  struct Index {
    absl::flat_hash_map<absl::string_view, SourceRange> atoms;  // the keys' text lives in `blocks`
    std::vector<std::unique_ptr<char[]>> blocks;
    char* block_next = nullptr;  // the free part of the last block
    std::size_t block_left = 0;
    std::unordered_set<PredicateKey, PredicateKeyHash> predicates;
    std::optional<PredicateKey> last_inserted;  // a million facts of one predicate: one set insertion
    bool has(const PredicateKey& predicate) const { return predicates.count(predicate) != 0; }
    const SourceRange* find(std::string_view key) const;
    void insert(const PredicateKey& predicate, std::string_view key, SourceRange range);
  };
  struct Keys {
    std::string_view atom;     // "p(1,a)" for p(1,a), "-p(1,a)" for -p(1,a)
    std::string_view negated;  // the same atom with its classical negation flipped
  };
  void contradiction(PassContext& context, SourceRange at, SourceRange other, std::string message, std::string note);
  // The keys of `atom` and of its classical negation, valid until the next call.
  Keys keysOf(const ir::Atom& atom);

  bool with_kb_ = false;
  bool found_ = false;
  Index facts_, forbidden_, required_;
  std::string key_;  // keysOf's buffer: "-" followed by the atom without its sign
};

}  // namespace humanav::passes
