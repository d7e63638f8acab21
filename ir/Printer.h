// A stable, dialect-neutral dump of the IR (for --print-ir, golden tests and debugging).
#pragma once

#include <string>

#include "ir/Ir.h"

namespace humanav::ir {

// The source spelling of operators, shared by the dump and the emitters.
std::string_view spelling(BinaryOp op);          // "+", "\\", "**", ...
std::string_view spelling(CompareOp op);         // "=", "!=", "<=", ...
std::string_view spelling(AggregateFunction f);  // "#count", "#sum+", ...
std::string_view spelling(BuiltinKind k);        // "#succ", "+", "*", ...

std::string dumpTerm(const Term& term);
// Appends dumpTerm(term) to `out` without building temporaries for integers, names, strings and
// function terms over them (the checks key a million ground atoms this way).
void appendTerm(std::string& out, const Term& term);
std::string dumpLiteral(const Literal& literal);
std::string dumpStatement(const Statement& statement);
std::string dumpProgram(const Program& program);  // one statement per line

}  // namespace humanav::ir
