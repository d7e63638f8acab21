// Parsers for the commonest statements that build the IR directly without ANTLR, whose cold
// adaptive prediction dominates a short run (docs/PERFORMANCE.md, issue 16): a ground fact made
// only of constants, decimal integers and strings without escapes (`edge(1,2,"n3").`), and a
// constraint or a rule with one plain atom as head whose body holds only plain atoms (`not` allowed),
// comparisons of variables and integers (or one `a + b`, `a - b` of them, in atoms too), and
// `#count{X,... : atom} op N` (#sum, #min, #max alike). Anything else is left to the grammar,
// unchanged. tests/unit/frontend/fast_path_test.cc proves that both paths give the
// same IR, ranges, features and (no) diagnostics.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "ir/Ir.h"

namespace humanav::frontend {

// `text` is the statement's text starting at byte `base` of `file`, ending with its '.'.
std::optional<ir::Statement> parseSimpleFact(std::string_view text, FileId file, std::uint32_t base);

// A rule or constraint the fast path read in full, with the first use of each dialect feature
// (as the grammar's builder records them).
struct FastStatement {
  ir::Statement statement;
  std::vector<ir::FeatureUse> uses;
};

// `head :- body.` or `:- body.` in the shapes above; nullopt for anything else.
std::optional<FastStatement> parseSimpleRule(std::string_view text, FileId file, std::uint32_t base);

}  // namespace humanav::frontend
