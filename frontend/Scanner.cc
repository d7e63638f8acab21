#include "frontend/Scanner.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "frontend/Parser.h"

namespace humanav::frontend {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
bool isIdentChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

bool startsWithWord(std::string_view text, std::uint32_t pos, std::string_view word) {
  if (text.substr(pos, word.size()) != word) return false;
  std::size_t after = pos + word.size();
  return after >= text.size() || !isIdentChar(text[after]);
}

// Length of a valid UTF-8 sequence at `i`, or 0 when it is malformed.
std::size_t utf8Length(std::string_view text, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  unsigned char c = byte(i);
  std::size_t length;
  std::uint32_t min_value;
  std::uint32_t value;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) {
    length = 2;
    min_value = 0x80;
    value = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    length = 3;
    min_value = 0x800;
    value = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    length = 4;
    min_value = 0x10000;
    value = c & 0x07;
  } else
    return 0;
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    value = (value << 6) | (byte(i + k) & 0x3F);
  }
  if (value < min_value || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return 0;
  return length;
}

}  // namespace

bool validateText(std::string_view text, FileId file, DiagnosticEngine& diagnostics) {
  for (std::size_t i = 0; i < text.size();) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      // Only NUL marks binary data: DLV2's own tests put other control bytes into strings.
      if (c == 0) {
        auto offset = static_cast<std::uint32_t>(i);
        diagnostics
            .report(DiagId::BinaryInput, SourceRange{file, offset, offset + 1},
                    "the input contains a NUL byte; expected ASP source text (is this a binary file?)")
            .note("give humanav a text file holding ASP rules");
        return false;
      }
      ++i;
      continue;
    }
    std::size_t length = utf8Length(text, i);
    if (length == 0) {
      auto offset = static_cast<std::uint32_t>(i);
      diagnostics
          .report(DiagId::InvalidUtf8, SourceRange{file, offset, offset + 1},
                  fmt::format("byte 0x{:02X} is not valid UTF-8; expected a UTF-8 encoded file", c))
          .note("convert the file to UTF-8 (e.g. with iconv) or remove the byte");
      return false;
    }
    i += length;
  }
  return true;
}

StatementScanner::StatementScanner(std::string_view text, FileId file, Dialect dialect, DiagnosticEngine& diagnostics,
                                   ScannerLimits limits)
    : text_(text), file_(file), dialect_(dialect), diagnostics_(diagnostics), limits_(limits) {
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // a UTF-8 byte order mark is not code
}

bool StatementScanner::blockCommentsEnabled() const {
  // DLV and DLV2 only have line comments: there `%*` starts a line comment.
  return dialect_ != Dialect::Dlv && dialect_ != Dialect::Dlv2;
}

void StatementScanner::warnPercentStarReadAsLineComment(std::uint32_t at) {
  // Once per buffer: every '%*' after an unclosed one is unclosed too. A file named as DLV or DLV2
  // (.dl, .dlv, .asp) is read their way as a matter of course.
  if (warned_percent_star_) return;
  warned_percent_star_ = true;
  std::optional<Dialect> named = dialectOfFileName(diagnostics_.sources().buffer(file_).name);
  if (named == Dialect::Dlv || named == Dialect::Dlv2) return;
  diagnostics_
      .report(DiagId::PercentStarLineComment, range(at, at + 2),
              "in clingo '%*' opens a block comment, and this one is never closed (clingo refuses the file: "
              "'lexer error, unexpected <EOF>'); because of it --from auto read the file the DLV way here, where '%*' "
              "starts a line comment and the lines after it are code")
      .note(
          "if it is a comment, write '%' (a line comment in every dialect) or close it with '*%'; pass --from dlv "
          "to read the file as DLV, or --from clingo to have it refused")
      .fix(range(at, at + 2), "%");
}

bool StatementScanner::skipBlockComment() {
  // clingo's block comments nest.
  std::uint32_t depth = 0;
  std::uint32_t p = pos_;
  const auto n = static_cast<std::uint32_t>(text_.size());
  while (p + 1 < n) {
    if (text_[p] == '%' && text_[p + 1] == '*') {
      ++depth;
      p += 2;
      continue;
    }
    if (text_[p] == '*' && text_[p + 1] == '%') {
      p += 2;
      if (--depth == 0) {
        pos_ = p;
        return true;
      }
      continue;
    }
    ++p;
  }
  return false;
}

bool StatementScanner::skipSpaceAndComments(ScannedStatement& out) {
  const auto n = static_cast<std::uint32_t>(text_.size());
  // A comment is "directly above" a statement when it starts its own line and no blank line
  // separates it from the statement. A comment after code on the same line belongs to that code.
  bool line_has_code = pos_ > 0 && text_[pos_ - 1] != '\n';
  std::uint32_t newlines_since_comment = 0;
  while (pos_ < n) {
    char c = text_[pos_];
    if (c == '\n') {
      line_has_code = false;
      if (++newlines_since_comment >= 2) out.comments.clear();
      ++pos_;
      continue;
    }
    if (isSpace(c)) {
      ++pos_;
      continue;
    }
    if (c == '#' && pos_ + 1 < n && text_[pos_ + 1] == '!' && (pos_ == 0 || text_[pos_ - 1] == '\n')) {
      while (pos_ < n && text_[pos_] != '\n') ++pos_;  // clingo: a `#!` line (a shebang) is a comment
      continue;
    }
    if (c != '%') {
      end_comments_.clear();  // a statement follows: these comments were not the last ones
      return true;
    }
    std::uint32_t start = pos_;
    if (pos_ + 1 < n && text_[pos_ + 1] == '*' && blockCommentsEnabled()) {
      if (skipBlockComment()) {
        out.block_comment = true;
        if (line_has_code) {
          out.comments.clear();
        } else {
          // On its own line, kept as line comments (every dialect has those): emit and fix must not
          // lose its text. The lines of `%* ... *%` without the markers, trimmed.
          std::string_view inner = text_.substr(start + 2, pos_ - start - 4);
          for (std::size_t from = 0; from <= inner.size();) {
            std::size_t eol = std::min(inner.find('\n', from), inner.size());
            std::string line(trim(inner.substr(from, eol - from)));
            if (!line.empty() || (from > 0 && eol < inner.size())) {
              out.comments.push_back(line);
              end_comments_.push_back(std::move(line));
            }
            from = eol + 1;
          }
        }
        newlines_since_comment = 0;
        line_has_code = true;
        continue;
      }
      if (dialect_ != Dialect::Auto) {
        diagnostics_
            .report(DiagId::UnterminatedComment, range(start, start + 2),
                    "block comment '%*' is never closed; expected '*%' before the end of the file")
            .note("close the comment with '*%', or start each comment line with '%' only");
        pos_ = n;
        return false;
      }
      // --from auto: an unclosed '%*' is read the DLV2 way, as a line comment.
      warnPercentStarReadAsLineComment(start);
    }
    std::uint32_t eol = pos_;
    while (eol < n && text_[eol] != '\n') ++eol;
    if (pos_ + 1 < n && text_[pos_ + 1] == '@') {
      out.annotation = true;
    } else if (!line_has_code) {
      out.comments.emplace_back(trim(text_.substr(pos_ + 1, eol - pos_ - 1)));
      end_comments_.push_back(out.comments.back());
      newlines_since_comment = 0;
    }
    pos_ = eol;
  }
  return false;
}

void StatementScanner::blank(ScannedStatement&, std::uint32_t from, std::uint32_t to) {
  blanks_.emplace_back(from, to);  // applied once the statement's end is known
}

bool StatementScanner::scanScript(ScannedStatement& out, std::uint32_t start) {
  const auto n = static_cast<std::uint32_t>(text_.size());
  out.kind = ScannedStatement::Kind::Script;
  std::uint32_t p = start + 7;  // after "#script"
  while (p < n && isSpace(text_[p])) ++p;
  std::uint32_t header_end = p;
  if (p < n && text_[p] == '(') {
    std::uint32_t close = p;
    while (close < n && text_[close] != ')' && text_[close] != '\n') ++close;
    if (close < n && text_[close] == ')') {
      out.script_language = trim(text_.substr(p + 1, close - p - 1));
      header_end = close + 1;
    }
  }
  out.script_header = range(start, header_end);
  // The block ends at "#end" followed by optional space and '.'.
  std::size_t search = header_end;
  while (true) {
    std::size_t found = text_.find("#end", search);
    if (found == std::string_view::npos) {
      diagnostics_
          .report(DiagId::SyntaxError, out.script_header,
                  "'#script' block is never closed; expected '#end.' before the end of the file")
          .note("end the script block with a line '#end.'");
      out.kind = ScannedStatement::Kind::Refused;
      out.begin = start;
      out.end = n;
      pos_ = n;
      return true;
    }
    std::size_t q = found + 4;
    while (q < n && isSpace(text_[q])) ++q;
    if (q < n && text_[q] == '.') {
      out.script_code = text_.substr(header_end, found - header_end);
      out.begin = start;
      out.end = static_cast<std::uint32_t>(q + 1);
      out.text = text_.substr(start, out.end - start);
      pos_ = out.end;
      return true;
    }
    search = found + 4;
  }
}

bool StatementScanner::next(ScannedStatement& out) {
  out.kind = ScannedStatement::Kind::Statement;
  out.storage.clear();
  out.comments.clear();
  out.trailing_comments.clear();
  out.line_breaks.clear();
  out.block_comment = out.annotation = out.non_ascii = false;
  out.script_language = out.script_code = {};
  out.script_header = {};
  if (!skipSpaceAndComments(out)) return false;

  const auto n = static_cast<std::uint32_t>(text_.size());
  const std::uint32_t start = pos_;
  out.begin = start;
  if (startsWithWord(text_, start, "#script")) return scanScript(out, start);

  const bool escapes = dialect_ != Dialect::Dlv2;  // DLV2 strings have no escapes
  const bool bracket_tail = text_.substr(start, 2) == ":~" || startsWithWord(text_, start, "#heuristic") ||
                            startsWithWord(text_, start, "#external") || startsWithWord(text_, start, "#const");
  std::size_t depth = 0;
  // Prefix operators ('-', '~', '|X|') and the right-associative '**' nest without brackets; they
  // count against the same limit so that the parser never recurses too deeply.
  std::size_t prefix_run = 0;
  std::size_t powers = 0;
  // Binary operators chained in one term (`1+1+...+1`) need no brackets either, and the term the
  // builder makes of them is as deep as the chain: every pass that walks it recurses once per
  // operator, so the chain counts against the nesting limit. Counted per bracket level, from the
  // last ',', ';', ':' or comparison.
  const std::size_t max_chain = limits_.max_nesting;
  std::vector<std::size_t> chain(1, 0);
  std::size_t chained = 0;  // the sum of `chain` over the open levels
  bool refused = false;
  auto overLimit = [&](std::uint32_t at, std::string_view what) {
    if (refused) return;
    diagnostics_
        .report(DiagId::LimitExceeded, range(at, at + 1),
                fmt::format("{} nested deeper than the limit of {} levels (max_nesting)", what, limits_.max_nesting))
        .note("split the term into smaller parts, or raise the limit if the input is trusted");
    refused = true;
  };
  bool terminated = false;
  std::uint32_t p = start;
  while (p < n) {
    char c = text_[p];
    if (static_cast<unsigned char>(c) >= 0x80) out.non_ascii = true;
    if (c == '"') {
      std::uint32_t quote = p++;
      bool closed = false;
      while (p < n && text_[p] != '\n') {
        if (static_cast<unsigned char>(text_[p]) >= 0x80) out.non_ascii = true;
        if (text_[p] == '\\' && escapes && p + 1 < n && text_[p + 1] != '\n') {
          p += 2;
          continue;
        }
        if (text_[p] == '"') {
          closed = true;
          break;
        }
        ++p;
      }
      if (!closed) {
        diagnostics_
            .report(DiagId::UnterminatedString, range(quote, quote + 1),
                    "string literal is never closed; expected '\"' before the end of the line")
            .note("close the string with '\"' on the same line (write \\\" for a quote inside it)");
        refused = true;
        break;  // the statement ends with the line: the next line starts afresh
      }
      ++p;
      continue;
    }
    if (c == '%') {
      std::uint32_t comment_start = p;
      if (p + 1 < n && text_[p + 1] == '*' && blockCommentsEnabled()) {
        pos_ = p;
        if (skipBlockComment()) {
          out.block_comment = true;
          blank(out, comment_start, pos_);
          p = pos_;
          continue;
        }
        if (dialect_ != Dialect::Auto) {
          diagnostics_
              .report(DiagId::UnterminatedComment, range(comment_start, comment_start + 2),
                      "block comment '%*' is never closed; expected '*%' before the end of the file")
              .note("close the comment with '*%', or start each comment line with '%' only");
          out.kind = ScannedStatement::Kind::Refused;
          out.end = n;
          out.text = text_.substr(out.begin);
          blanks_.clear();
          pos_ = n;
          return true;
        }
        warnPercentStarReadAsLineComment(comment_start);
      }
      while (p < n && text_[p] != '\n') ++p;
      blank(out, comment_start, p);
      out.trailing_comments.emplace_back(trim(text_.substr(comment_start + 1, p - comment_start - 1)));
      continue;
    }
    if (c == '-' || c == '~' || c == '|') {
      if (++prefix_run > limits_.max_nesting) overLimit(p, "prefix operators are");
    } else if (!isSpace(c)) {
      prefix_run = 0;
    }
    if (c == '*' && p + 1 < n && text_[p + 1] == '*' && ++powers > limits_.max_nesting) overLimit(p, "'**' is");
    // The chains of the enclosing bracket levels add up: `(1+...+1)+...+1` is as deep as both.
    // `chained` (the sum over the open levels) bounds the depth of the term being read.
    const std::size_t level = std::min(depth, chain.size() - 1);
    if (c == '+' || c == '-' || c == '*' || c == '/' || c == '\\' || c == '&' || c == '^') {
      ++chain[level];
      if (++chained > max_chain && !refused) {
        diagnostics_
            .report(DiagId::LimitExceeded, range(p, p + 1),
                    fmt::format("a term of more than {} operators in a row (max_nesting)", max_chain))
            .note(
                "split the term into smaller parts (an auxiliary variable per part), or raise the limit if the "
                "input is trusted");
        refused = true;
      }
    } else if (c == ',' || c == ';' || c == ':' || c == '<' || c == '>' || c == '=' || c == '!') {
      chained -= chain[level];
      chain[level] = 0;
    }
    if (c == '(' || c == '[' || c == '{') {
      if (++depth > limits_.max_nesting) overLimit(p, "brackets are");
      if (depth < chain.size()) {
        chain[depth] = 0;
      } else if (depth <= limits_.max_nesting) {
        chain.push_back(0);
      }
    } else if (c == ')' || c == ']' || c == '}') {
      if (depth > 0) {
        // A closed group is an operand of the enclosing chain, as deep as its own chain: its count
        // moves to the enclosing level (a sum, not the maximum: a bound, never an underestimate).
        if (level > 0) chain[level - 1] += chain[level];
        chain[level] = 0;
        --depth;
      }
    } else if (c == '.') {
      if (p + 1 < n && text_[p + 1] == '.') {
        p += 2;
        continue;
      }
      bool space_after = p + 1 >= n || isSpace(text_[p + 1]) || text_[p + 1] == '%';
      if (depth == 0 || space_after) {
        ++p;
        terminated = true;
        break;
      }
    } else if (c == '?' && depth == 0) {
      std::uint32_t q = p + 1;
      while (q < n && (text_[q] == ' ' || text_[q] == '\t' || text_[q] == '\r')) ++q;
      if (q >= n || text_[q] == '\n' || text_[q] == '%') {
        ++p;
        terminated = true;
        break;
      }
    } else if (c == '\n') {
      out.line_breaks.push_back(p);
    }
    ++p;
    if (p - start > limits_.max_statement_bytes && !refused) {
      diagnostics_
          .report(DiagId::LimitExceeded, range(start, start + 1),
                  fmt::format("this statement is longer than the limit of {} bytes (max_statement_bytes)",
                              limits_.max_statement_bytes))
          .note("split it into several statements, or check for a missing '.'");
      refused = true;
    }
  }
  if (terminated && bracket_tail) {
    // `:~ body. [W@L]`, `#heuristic a. [1,level]`, `#external a. [true]`, `#const c=1. [default]`
    std::uint32_t q = p;
    while (q < n && isSpace(text_[q])) ++q;
    if (q < n && text_[q] == '[') {
      std::uint32_t close = q;
      while (close < n && text_[close] != ']' && text_[close] != '.' && close - q < 4096) ++close;
      if (close < n && text_[close] == ']') p = close + 1;
    }
  }
  out.end = p;
  pos_ = p;
  if (terminated) {
    // A `%` line comment after the statement on its last line belongs to it (`p :- q. % why`); it
    // is left in the buffer, where the next call skips it as a comment after code.
    std::uint32_t q = p;
    while (q < n && (text_[q] == ' ' || text_[q] == '\t' || text_[q] == '\r')) ++q;
    bool block = q + 1 < n && text_[q + 1] == '*' && blockCommentsEnabled();
    // `%@` is a DLV2 annotation (of the next statement) where DLV2 may be meant; elsewhere a comment.
    bool annotation = q + 1 < n && text_[q + 1] == '@' && (dialect_ == Dialect::Auto || dialect_ == Dialect::Dlv2);
    if (q < n && text_[q] == '%' && !block && !annotation) {
      std::uint32_t eol = q;
      while (eol < n && text_[eol] != '\n') ++eol;
      out.trailing_comments.emplace_back(trim(text_.substr(q + 1, eol - q - 1)));
    }
  }
  if (!blanks_.empty()) {
    out.storage.assign(text_.substr(out.begin, out.end - out.begin));
    for (auto [from, to] : blanks_)
      for (std::uint32_t i = from; i < to && i < out.end; ++i)
        if (out.storage[i - out.begin] != '\n') out.storage[i - out.begin] = ' ';
    blanks_.clear();
    out.text = out.storage;
  } else {
    out.text = text_.substr(out.begin, out.end - out.begin);
  }
  if (refused)
    out.kind = ScannedStatement::Kind::Refused;
  else if (!terminated) {
    if (trim(out.text).empty()) return false;
    out.kind = ScannedStatement::Kind::Incomplete;
  }
  return true;
}

}  // namespace humanav::frontend
