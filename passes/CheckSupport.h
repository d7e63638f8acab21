// Small helpers the checks share (not a check).
#pragma once

#include <optional>
#include <string>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"
#include "passes/Pass.h"

namespace humanav::passes {

// The range of the predicate name inside an atom's range (for a rename fix-it).
SourceRange predicateNameRange(const SourceManager& sources, SourceRange atom, Symbol name);
// "file:line:column" of a range, as notes print it inside a message.
std::string where(const SourceManager& sources, SourceRange range);
// One line about a KB predicate: "a knowledge-base output: the car turns left at junction T".
std::string describeKbPredicate(const ir::PredicateSignature& signature);
// The range of the separator `separator` (',' or ';') written between two literals of one statement,
// outside comments; nullopt when another separator stands there or the ranges are not in order.
std::optional<SourceRange> separatorBetween(const SourceManager& sources, SourceRange left, SourceRange right,
                                            char separator);

}  // namespace humanav::passes
