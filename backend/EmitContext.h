// Internal to backend/: what the lowering steps and the printers share while emitting one program.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "backend/Emitter.h"
#include "ir/Ir.h"

namespace humanav::backend::detail {

// The three printable families: clingo, classic DLV, and ASP-Core-2 (DLV2 is Core2 plus extras).
enum class Family : std::uint8_t { Clingo, Dlv, Core2 };
Family familyOf(Dialect target);

// Every name the program uses (predicates, constants, function symbols), so that the names the
// lowering invents never clash with the program's own.
class NameTable {
 public:
  explicit NameTable(const ir::Program& program);
  // A fresh lowercase name starting with `base` that the program does not use; reserved from now on.
  std::string freshPredicate(const std::string& base);
  bool uses(const std::string& name) const { return used_.count(name) != 0; }
  // The predicate signatures "name/arity" (with a leading '-' for classical negation).
  const std::set<std::pair<std::string, std::size_t>>& signatures() const { return signatures_; }
  // Whether freshPredicate() was called: the output then has predicates the program did not.
  bool invented() const { return invented_; }

 private:
  bool invented_ = false;
  std::set<std::string> used_;
  std::set<std::pair<std::string, std::size_t>> signatures_;
};

// Fresh variable names inside one statement (a statement is its own variable scope).
class VariableNames {
 public:
  VariableNames() = default;
  void reserveFrom(const ir::Term& term);
  void reserveFrom(const std::vector<ir::Literal>& literals);
  void reserveFrom(const ir::Literal& literal);
  ir::Term fresh(const std::string& prefix);

 private:
  std::set<std::string> used_;
};

struct EmitContext {
  EmitContext(const ir::Program& program, const EmitOptions& options, DiagnosticEngine& diagnostics);

  const ir::Program& program;
  EmitOptions options;
  Family family;
  DiagnosticEngine& diagnostics;
  NameTable names;
  std::optional<std::int64_t> maxint;         // from `#maxint = N.`
  std::string maxint_constant;                // its name in clingo output
  std::map<std::string, ir::Term> constants;  // `#const` values, for substitution
  bool failed = false;
  SourceRange current;  // the statement being emitted: where a diagnostic without its own range points

  // DLV/DLV2 predicate names that clingo and ASP-Core-2 cannot spell get a fresh lowercase one.
  std::map<std::string, std::string> renamed_predicates;  // original -> emitted
  std::string predicateSpelling(std::string_view original);

  // Reports [not-expressible] for `construct` at `range` and marks the emission as failed.
  void notExpressible(SourceRange range, const std::string& construct, const std::string& hint = {});
  std::string targetName() const;
  std::uint32_t lineOf(SourceRange range) const;
};

// ---------------------------------------------------------------- term utilities

// Variables of a term / literal in first-occurrence order, without duplicates (anonymous excluded).
void appendVariables(const ir::Term& term, std::vector<Symbol>& out);
void appendVariables(const ir::Literal& literal, std::vector<Symbol>& out);
// The global variables of a body: those outside aggregate elements and conditions.
std::vector<Symbol> globalVariables(const std::vector<ir::Literal>& body);
bool containsKind(const ir::Term& term, ir::TermKind kind);
bool containsAnonymous(const ir::Literal& literal);
// `p(X)` as a term (a function, a constant, or `-p(X)` for classical negation).
ir::Term atomAsTerm(const ir::Atom& atom);
// An element that a body `{ l }` became: its tuple is the literal's own atom (`#count{p(X) : p(X)}`).
bool isLiteralForm(const ir::AggregateElement& element);
// Integer value of a ground arithmetic term, if it has one.
std::optional<std::int64_t> evaluate(const ir::Term& term);
// Replaces `#const` names by their values (constants only, never function symbols).
ir::Term substituteConstants(const ir::Term& term, const std::map<std::string, ir::Term>& constants);

// ---------------------------------------------------------------- lowering and printing

// A statement ready for printing in the target family, with the range it came from.
struct Lowered {
  ir::Statement statement;
  SourceRange origin;
  std::vector<std::string> comments;
  std::vector<std::string> trailing_comments;  // printed after the statement, on its last line
};

// Rewrites the program into statements every construct of which the target family can print.
// Reports [not-expressible] for what cannot be rewritten (the statement is then left out).
std::vector<Lowered> lowerForClingo(EmitContext& context, EmitResult& result);
std::vector<Lowered> lowerForDlv(EmitContext& context, EmitResult& result);
std::vector<Lowered> lowerForCore2(EmitContext& context, EmitResult& result);

// One rewrite per file (backend/<Name>.cc):
// ComparisonHeads.cc: comparison disjuncts and choice elements (clingo) as body literals and cases.
bool hasComparisonHead(const ir::Rule& rule);
std::vector<ir::Rule> lowerComparisonHeads(const ir::Rule& rule, EmitContext& context);
// ChoiceDisjunction.cc: a choice rule for classic DLV, as disjunctions over fresh complement atoms
// plus constraints for the bounds; `complements` maps "p/n" to its complement's name.
std::vector<ir::Rule> choiceAsDisjunction(const ir::Rule& rule, EmitContext& context,
                                          std::map<std::string, std::string>& complements);
// TimesProduct.cc: DLV's #times for clingo, as a recursive product; the rule comes last.
bool hasTimesAggregate(const ir::Statement& statement);
std::vector<ir::Statement> lowerTimes(const ir::Statement& statement, EmitContext& context);
// MaxintBounds.cc: DLV's 0..#maxint bound on every infix arithmetic result, for clingo.
void boundDlvArithmetic(ir::Statement& statement, const ir::Term& maxint);

// Prints one lowered statement (without its comments, without a final newline).
std::string printStatement(const ir::Statement& statement, EmitContext& context);
std::string printTerm(const ir::Term& term, EmitContext& context);
std::string printLiteral(const ir::Literal& literal, EmitContext& context);

}  // namespace humanav::backend::detail
