// Pool expansion with gringo's meaning: `p(1;2)` stands for `p(1)` or `p(2)` wherever the atom
// stands. A rule with a pool in its head or body is one rule per alternative; a choice, aggregate
// or head-aggregate element with one is one element per alternative; a conditional literal with
// one is one conditional literal per alternative (they stay a conjunction).
//
// One transform for both users: the frontend expands pools over whole argument lists
// (`p(1,2;3,4)`, which the IR cannot hold per position), the backend every pool for targets that
// have none (DLV, ASP-Core-2). Each says which pools through a selector.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "ir/Ir.h"

namespace humanav::ir {

enum class PoolExpansion : std::uint8_t {
  Keep,       // the pool stays as written
  Term,       // each alternative replaces the pool term: p(f(1;2)) -> p(f(1)), p(f(2))
  Arguments,  // the pool is its atom's whole argument list: p(1,2;3,4) -> p(1,2), p(3,4)
};

// Asked once per pool term; `whole_arguments` says that the pool is its atom's only argument.
using PoolSelector = std::function<PoolExpansion(const Term& pool, bool whole_arguments)>;

inline constexpr std::size_t kMaxUnpooledStatements = 4096;

struct UnpoolResult {
  enum class Status : std::uint8_t {
    Ok,
    TooLarge,     // the alternatives multiply beyond the limit
    Unsupported,  // a selected pool in a statement that is neither a rule nor a weak constraint
  };
  Status status = Status::Ok;
  std::vector<Statement> statements;  // empty unless Ok
};

// The statement's alternatives (the statement itself when no selected pool is in it).
UnpoolResult unpool(const Statement& statement, const PoolSelector& select, std::size_t limit = kMaxUnpooledStatements);

}  // namespace humanav::ir
