// The statement scanner: cuts a buffer into statements before any of them reaches ANTLR. It knows
// strings, the dialect's comments, `#script ... #end.` blocks and the `.` that ends a statement, and
// it measures nesting so that ANTLR never sees input deep enough to recurse dangerously.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Dialect.h"

namespace humanav::frontend {

struct ScannerLimits {
  std::size_t max_nesting = 1000;
  std::size_t max_statement_bytes = 1u << 20;
};

struct ScannedStatement {
  enum class Kind : std::uint8_t {
    Statement,   // ends with its '.' (or '?' for a query, or ']' after a weak constraint)
    Incomplete,  // the buffer ended before the statement's terminator
    Script,      // #script (lang) ... #end.
    Refused,     // over a limit or broken (already diagnosed); skip it
  };
  Kind kind = Kind::Statement;
  std::uint32_t begin = 0;  // byte offsets into the buffer
  std::uint32_t end = 0;
  // The statement's text with comments blanked out (same length, so offsets are unchanged).
  // Points into the buffer when the statement holds no comment, otherwise into `storage`.
  std::string_view text;
  std::string storage;
  std::vector<std::string> comments;  // `%` lines directly above, without the `%`
  // `%` line comments after code inside the statement and the one after its end on its last line,
  // in order, without the `%` (`p :- q. % why` gives " why").
  std::vector<std::string> trailing_comments;
  std::vector<std::uint32_t> line_breaks;  // offsets of newlines outside strings and comments (for recovery)
  bool block_comment = false;              // a `%* ... *%` comment was seen before or inside it
  bool annotation = false;                 // a DLV2 `%@` annotation was seen before it
  bool non_ascii = false;                  // holds bytes >= 0x80 (ANTLR counts code points)
  // For Script: the language and the code between the header and `#end.`.
  std::string_view script_language;
  std::string_view script_code;
  SourceRange script_header;
};

class StatementScanner {
 public:
  StatementScanner(std::string_view text, FileId file, Dialect dialect, DiagnosticEngine& diagnostics,
                   ScannerLimits limits);
  // Fills `out` with the next statement; false at the end of the buffer.
  bool next(ScannedStatement& out);
  // After next() returned false: the `%` comment lines after the last statement (blank lines
  // between them do not matter), without the `%`.
  const std::vector<std::string>& endComments() const { return end_comments_; }

 private:
  bool skipSpaceAndComments(ScannedStatement& out);
  bool scanScript(ScannedStatement& out, std::uint32_t start);
  // Skips a block comment starting at pos_ (at "%*"); false if it is unterminated.
  bool skipBlockComment();
  bool blockCommentsEnabled() const;
  // --from auto reads an unclosed '%*' as DLV does (a line comment): [percent-star-line-comment].
  void warnPercentStarReadAsLineComment(std::uint32_t at);
  void blank(ScannedStatement& out, std::uint32_t from, std::uint32_t to);
  SourceRange range(std::uint32_t begin, std::uint32_t end) const { return SourceRange{file_, begin, end}; }

  std::string_view text_;
  FileId file_;
  Dialect dialect_;
  DiagnosticEngine& diagnostics_;
  ScannerLimits limits_;
  std::uint32_t pos_ = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> blanks_;  // comment ranges inside the statement
  std::vector<std::string> end_comments_;                        // own-line comments since the last statement
  bool warned_percent_star_ = false;
};

// Checks that the buffer is text: reports [binary-input] for NUL bytes and [invalid-utf8] for the
// first malformed UTF-8 sequence (with its location). Returns false when the buffer must not be parsed.
bool validateText(std::string_view text, FileId file, DiagnosticEngine& diagnostics);

}  // namespace humanav::frontend
