// The predicate analyses most checks share (see passes/Analysis.h for how a check asks for them):
//
//   SignatureTable  every predicate name/arity (and classical negation) the program mentions, where
//                   first, and how often; the arities of each name.
//   DefUseIndex     per predicate: what defines it (facts, rules, choices, #external, #defined) and
//                   what uses it (rule bodies, constraints, weak constraints, #minimize, #show,
//                   queries), each with its first location; and what the program shows.
//
// Both stream: they keep one summary per predicate, never the statements.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ir/Ir.h"
#include "passes/Analysis.h"

namespace humanav::passes {

struct PredicateKey {
  Symbol name;
  std::uint32_t arity = 0;
  bool negated = false;  // classical negation: -p/1 is its own predicate
  friend bool operator==(const PredicateKey& a, const PredicateKey& b) {
    return a.name == b.name && a.arity == b.arity && a.negated == b.negated;
  }
  friend bool operator<(const PredicateKey& a, const PredicateKey& b);
  std::string display() const;  // "p/2", "-p/1"
  static PredicateKey of(const ir::Atom& atom) {
    return {atom.predicate, static_cast<std::uint32_t>(atom.arity()), atom.classical_negation};
  }
};

struct PredicateKeyHash {
  std::size_t operator()(const PredicateKey& k) const noexcept {
    return k.name.hash() * 31 + static_cast<std::size_t>(k.arity * 2) + (k.negated ? 1 : 0);
  }
};

// A map from predicates to T in first-seen order, with a one-entry cache (a million facts of one
// predicate cost one hash lookup per statement at most).
template <class T>
class PredicateMap {
 public:
  T& operator[](const PredicateKey& key) {
    if (last_ != kNone && keys_[last_] == key) return values_[last_];
    auto [it, inserted] = index_.try_emplace(key, keys_.size());
    if (inserted) {
      keys_.push_back(key);
      values_.emplace_back();
    }
    last_ = it->second;
    return values_[last_];
  }
  const T* find(const PredicateKey& key) const {
    auto it = index_.find(key);
    return it == index_.end() ? nullptr : &values_[it->second];
  }
  std::size_t size() const { return keys_.size(); }
  const PredicateKey& key(std::size_t i) const { return keys_[i]; }
  const T& value(std::size_t i) const { return values_[i]; }
  std::size_t indexOf(const PredicateKey& key) const {
    auto it = index_.find(key);
    return it == index_.end() ? kNone : it->second;
  }
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

 private:
  std::unordered_map<PredicateKey, std::size_t, PredicateKeyHash> index_;
  std::vector<PredicateKey> keys_;
  std::vector<T> values_;
  std::size_t last_ = kNone;
};

class SignatureTable : public Analysis {
 public:
  struct Entry {
    SourceRange first;      // first mention
    std::size_t count = 0;  // mentions
  };
  void observe(const ir::Statement& statement) override;

  const PredicateMap<Entry>& predicates() const { return predicates_; }
  const Entry* find(const PredicateKey& key) const { return predicates_.find(key); }
  // Every predicate with this name (any arity, either sign), in first-seen order.
  std::vector<PredicateKey> withName(Symbol name) const;

 private:
  PredicateMap<Entry> predicates_;
};

// What defines a predicate and what uses it.
enum class DefKind : std::uint8_t { Fact = 1, Rule = 2, Choice = 4, External = 8, Declared = 16 /* #defined */ };
enum class UseKind : std::uint16_t {
  RuleBody = 1,
  Constraint = 2,
  WeakConstraint = 4,
  Optimize = 8,
  Show = 16,
  Query = 32,
  Directive = 64,
};

class DefUseIndex : public Analysis {
 public:
  struct Entry {
    SourceRange first_definition;            // invalid when nothing defines it
    SourceRange first_use;                   // invalid when nothing uses it
    std::size_t definitions = 0;             // statements that define it
    std::size_t uses = 0;                    // literal occurrences outside heads
    std::uint8_t defined_by = 0;             // DefKind bits
    std::uint16_t used_by = 0;               // UseKind bits
    bool used_negatively = false;            // under `not` somewhere
    std::optional<ir::Atom> first_use_atom;  // the atom at first_use, as written
    std::vector<SourceRange> use_sites;      // the first kMaxSites atoms that use it (for fix-its)
    static constexpr std::size_t kMaxSites = 32;
    bool defined() const { return defined_by != 0; }
    bool used() const { return used_by != 0; }
  };
  void observe(const ir::Statement& statement) override;

  const PredicateMap<Entry>& predicates() const { return predicates_; }
  const Entry* find(const PredicateKey& key) const { return predicates_.find(key); }
  // Whether the program restricts its output (#show p/n, #show t : B or `#show.`): only then is a
  // predicate that nothing uses or shows known to be unused.
  bool restrictsOutput() const { return restricts_output_; }
  // Whether the program has #script blocks or @-functions (their uses are invisible).
  bool hasScripts() const { return has_scripts_; }

 private:
  PredicateMap<Entry> predicates_;
  bool restricts_output_ = false;
  bool has_scripts_ = false;
};

}  // namespace humanav::passes
