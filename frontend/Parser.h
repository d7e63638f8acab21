// The ASP frontend: text in any supported dialect -> IR. ANTLR types never appear in this header.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::frontend {

struct ParseOptions {
  Dialect dialect = Dialect::Auto;         // --from
  bool allow_scripts = false;              // --allow-scripts: keep #script blocks instead of refusing them
  std::vector<std::string> include_paths;  // --include-path: #include is refused outside these
  bool resolve_includes = true;            // read allowed #include files and parse them in place
  // Deeper nesting is refused with [limit-exceeded]. ANTLR recurses a few frames per level: 200
  // levels stay far inside an 8 MiB stack even under AddressSanitizer (1000 did not).
  std::size_t max_nesting = 200;
  std::size_t max_statement_bytes = 1u << 20;  // a longer statement is refused with [limit-exceeded]
};

struct ParseSummary {
  Dialect dialect = Dialect::Auto;  // the dialect the text was read as (what auto chose)
  std::size_t statements = 0;
  bool ok = true;                         // no errors
  std::vector<std::string> end_comments;  // the `%` comment lines after the buffer's last statement
};

// Receives statements one at a time, in source order, so that large inputs need not be kept.
using StatementSink = std::function<void(ir::Statement&&)>;

// Parses one buffer statement by statement. Every syntax error is reported (with recovery),
// never thrown; the process is never aborted.
ParseSummary parseBuffer(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                         const ParseOptions& options, const StatementSink& sink);

// Convenience: collects the statements into a Program.
ir::Program parseProgram(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                         const ParseOptions& options, ParseSummary* summary = nullptr);

// Chooses a dialect from the features a program used (for --from auto), with the reason.
struct DialectGuess {
  Dialect dialect = Dialect::Clingo;
  std::string reason;         // e.g. "uses disjunction 'v' and #maxint (DLV)"
  bool by_file_name = false;  // the file name broke a tie
};
// `file_name` breaks a tie between dialects that fit equally well: `.lp` clingo, `.dl`/`.dlv` DLV,
// `.asp` DLV2 (the note then says so).
DialectGuess inferDialect(const FeatureSet& features, std::string_view file_name = {});
// The dialect a file name suggests, if any.
std::optional<Dialect> dialectOfFileName(std::string_view file_name);

}  // namespace humanav::frontend
