// Ground arithmetic, checked before the solver sees it. clingo 5.4.1 computes with 32-bit
// integers and does not check them: `r(2147483648).` and `X = 2147483647+1` wrap silently,
// `-2147483648 / -1` kills the process with SIGFPE, an interval ending at 2147483647 never ends
// and a ground #sum over 2^31 wraps before it is compared. Every such value that is known when the
// text is read (integer literals, arithmetic over literals and #const values, pools and intervals of
// them, ground #sum elements) is evaluated here with checked arithmetic:
//   - a literal outside [-2^31, 2^31-1]            -> [integer-out-of-range] (error)
//   - a result outside it, INT_MIN / -1, INT_MIN \ -1, an interval ending at 2^31-1, a ground
//     #sum whose weights add up beyond it             -> [integer-overflow] (error)
//   - division or modulo by zero, 0 ** negative, arithmetic on a non-number
//                                                    -> [undefined-arithmetic] (warning): clingo
//     makes the literal false ("info: operation undefined"), and so does humanav: the meaning is kept.
// Arithmetic over variables is not known here; a crash there is turned into a diagnostic by the
// solver's isolation, not by this check.
#pragma once

#include <map>
#include <string>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::frontend {

class ArithmeticChecker {
 public:
  explicit ArithmeticChecker(DiagnosticEngine& diagnostics) : diagnostics_(diagnostics) {}

  // Reports the problems of one statement; false when an error was reported (the statement must
  // not reach the solver). Remembers `#const` values for the statements that follow.
  bool check(const ir::Statement& statement);

 private:
  DiagnosticEngine& diagnostics_;
  std::map<std::string, ir::Term, std::less<>> constants_;
};

}  // namespace humanav::frontend
