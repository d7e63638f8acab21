// "Did you mean": the predicate a misspelt or misremembered name most likely stands for, from the
// program's own predicates and the knowledge base's, by edit distance (`sensd` -> `sensed`), by
// shared words (`go_straight` -> `cross_straight`), by arity and, with --kb, by sort.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ir/Ir.h"
#include "passes/Knowledge.h"
#include "passes/analyses/Predicates.h"

namespace humanav::passes {

struct Suggestion {
  PredicateKey key;
  bool from_knowledge = false;  // a KB predicate (else one the program defines)
  bool unique = false;          // the only candidate of its rank: safe to offer as a fix-it
  std::string reason;           // "a typo", "shares 'straight'"
};

// `used` is the atom as written (its arguments are checked against KB sorts).
std::optional<Suggestion> suggestPredicate(const ir::Atom& used, const DefUseIndex& program,
                                           const Knowledge* knowledge);

// The words of a snake_case or camelCase name ("go_straight" -> go, straight).
std::vector<std::string> nameWords(std::string_view name);

}  // namespace humanav::passes
