// Parses ONE statement with the ANTLR grammar and builds its IR (internal to frontend/; no ANTLR
// type appears here). SLL prediction first, full LL only when SLL fails. The ANTLR objects are
// made on the first parse, so a program read entirely by frontend/FastPath.h never builds them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::frontend {

// The first syntax error of a failed parse, not yet reported (recovery may try another cut).
struct SyntaxProblem {
  SourceRange range;
  std::string message;
  std::string note;
  bool at_end = false;          // the statement ended where more was expected
  bool names_expected = false;  // the message says what was expected
};

// Where a dialect feature was used, for [dialect-feature] and the [dialect-inferred] note.
using FeatureUse = ir::FeatureUse;

struct BuiltStatement {
  // Empty when the statement was refused (diagnosed). More than one when a pool over several
  // arguments (`p(1,2;3,4)`) was expanded, as clingo does, into one statement per alternative.
  std::vector<ir::Statement> statements;
  std::vector<FeatureUse> uses;  // first use of each feature in the statement
};

class StatementParser {
 public:
  StatementParser();
  ~StatementParser();
  StatementParser(const StatementParser&) = delete;
  StatementParser& operator=(const StatementParser&) = delete;

  // Parses the text of one statement that starts at byte `base` of buffer `file`. `text` may be a
  // repaired copy (e.g. with a '.' appended); offsets beyond the buffer are clamped by the caller.
  // Returns false on a syntax error; problem() then describes the first one.
  bool parse(std::string_view text, FileId file, std::uint32_t base, bool non_ascii);
  const SyntaxProblem& problem() const;

  // Builds the IR of the last successful parse; construct-level errors (Prolog-isms, gringo 3
  // leftovers, refused constructs) are reported through `diagnostics`.
  BuiltStatement build(SourceRange statement_range, DiagnosticEngine& diagnostics);

  // DLV2 strings have no escapes: a backslash is kept as written.
  void setStringEscapes(bool enabled);

  // The size of the buffer being parsed: ranges are clamped to it.
  void setBufferEnd(std::uint32_t end);

  // How many statements needed the full LL prediction (for benchmarks and tests).
  std::size_t llFallbacks() const;

  struct Impl;  // the ANTLR objects, defined in StatementParser.cc

 private:
  // The ANTLR session is made on the first parse(): building the lexer and parser (their ATN, the
  // first time in a process) costs more than parsing a whole constraint file on the fast path.
  Impl& session();
  std::unique_ptr<Impl> impl_;
  bool string_escapes_ = true;
  std::uint32_t buffer_end_ = ~std::uint32_t{0};
};

}  // namespace humanav::frontend
