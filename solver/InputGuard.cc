#include "solver/InputGuard.h"

#include <fmt/format.h>

namespace humanav::solver {
namespace {

class DirectiveScanner {
 public:
  explicit DirectiveScanner(std::string_view text) : text_(text) {}

  std::vector<DirectiveHit> run() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        advanceNewline();
      } else if (startsWith("%*")) {
        skipBlockComment();
      } else if (c == '%' || startsWith("#!")) {
        skipLineComment();
      } else if (c == '"') {
        skipString();
      } else if (c == '#') {
        scanKeyword();
      } else {
        advance(1);
      }
    }
    return std::move(hits_);
  }

 private:
  bool startsWith(std::string_view prefix) const { return text_.substr(pos_).starts_with(prefix); }

  void advance(std::size_t bytes) {
    pos_ += bytes;
    column_ += static_cast<std::uint32_t>(bytes);
  }
  void advanceNewline() {
    ++pos_;
    ++line_;
    column_ = 1;
  }

  // A line comment ends at the newline (which the caller's state then consumes).
  void skipLineComment() {
    while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
  }

  // clingo counts nesting, and a `%` inside a block comment starts a line comment in which `*%`
  // does not close anything.
  void skipBlockComment() {
    int depth = 1;
    advance(2);
    while (pos_ < text_.size() && depth > 0) {
      if (text_[pos_] == '\n') {
        advanceNewline();
      } else if (startsWith("*%")) {
        --depth;
        advance(2);
      } else if (startsWith("%*")) {
        ++depth;
        advance(2);
      } else if (text_[pos_] == '%') {
        skipLineComment();
      } else {
        advance(1);
      }
    }
  }

  // STRING = "\"" ([^\\"\n] | "\\\"" | "\\\\" | "\\n")* "\"". When the quote starts no valid
  // string, clingo reports a lexer error for the quote alone and lexes on from the next byte.
  void skipString() {
    std::size_t end = pos_ + 1;
    while (end < text_.size()) {
      const char c = text_[end];
      if (c == '"') {
        advance(end + 1 - pos_);
        return;
      }
      if (c == '\n') break;
      if (c == '\\') {
        if (end + 1 < text_.size() && (text_[end + 1] == '"' || text_[end + 1] == '\\' || text_[end + 1] == 'n')) {
          end += 2;
          continue;
        }
        break;
      }
      ++end;
    }
    advance(1);
  }

  static bool isKeywordChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  }
  static bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

  // PYTHON = "#script" WS* "(" WS* "python" WS* ")", LUA likewise; returns the head's length or 0.
  std::size_t scriptHeadLength() const {
    std::size_t at = pos_ + 7;  // after "#script"
    auto blanks = [&] {
      while (at < text_.size() && isBlank(text_[at])) ++at;
    };
    blanks();
    if (at >= text_.size() || text_[at] != '(') return 0;
    ++at;
    blanks();
    const std::string_view rest = text_.substr(at);
    if (rest.starts_with("python")) {
      at += 6;
    } else if (rest.starts_with("lua")) {
      at += 3;
    } else {
      return 0;
    }
    blanks();
    if (at >= text_.size() || text_[at] != ')') return 0;
    return at + 1 - pos_;
  }

  // Inside a script everything up to the first "#end" is code for the script's language.
  void skipScriptBody() {
    while (pos_ < text_.size() && !startsWith("#end")) {
      if (text_[pos_] == '\n') {
        advanceNewline();
      } else {
        advance(1);
      }
    }
    if (pos_ < text_.size()) advance(4);
  }

  void record(DirectiveKind kind, std::size_t length) {
    hits_.push_back(
        DirectiveHit{kind, static_cast<std::uint32_t>(pos_), static_cast<std::uint32_t>(length), line_, column_});
  }

  // KEYWORD = "#" [a-zA-Z0-9_]*; the fixed directives win only when they are the longest match,
  // so "#includes" is an unknown keyword, not an include.
  void scanKeyword() {
    std::size_t end = pos_ + 1;
    while (end < text_.size() && isKeywordChar(text_[end])) ++end;
    const std::string_view keyword = text_.substr(pos_, end - pos_);
    if (keyword == "#include") {
      record(DirectiveKind::Include, keyword.size());
      advance(keyword.size());
      return;
    }
    if (keyword == "#script") {
      if (const std::size_t head = scriptHeadLength(); head > 0) {
        record(DirectiveKind::Script, head);
        advance(head);
        skipScriptBody();
        return;
      }
      // A malformed head is a lexer error in clingo; it is still an attempt to run a script.
      record(DirectiveKind::Script, keyword.size());
    }
    advance(keyword.size());
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t column_ = 1;
  std::vector<DirectiveHit> hits_;
};

}  // namespace

std::vector<DirectiveHit> findDirectives(std::string_view text) { return DirectiveScanner(text).run(); }

bool refuseUnsafeDirectives(const std::string& text, const backend::SourceMap* map, bool allow_scripts,
                            DiagnosticEngine& diagnostics) {
  if (text.find('\0') != std::string::npos) {
    diagnostics.report(DiagId::SolverError, {},
                       "the text handed to the solver contains a NUL byte; clingo would ignore everything after it");
    return false;
  }
  bool refused = false;
  for (const DirectiveHit& hit : findDirectives(text)) {
    SourceRange range = map ? map->lookup(hit.line) : SourceRange{};
    std::string where = range.valid()
                            ? std::string{}
                            : fmt::format(" (line {}, column {} of the solver's input)", hit.line, hit.column);
    if (hit.kind == DirectiveKind::Include) {
      diagnostics.report(DiagId::IncludeRefused, range,
                         "#include is refused in text handed to the solver" + where +
                             "; the frontend resolves the includes that --include-path allows");
      refused = true;
    } else if (!allow_scripts) {
      diagnostics.report(DiagId::ScriptRefused, range,
                         "#script is refused" + where + "; scripts run only with --allow-scripts");
      refused = true;
    }
  }
  return !refused;
}

}  // namespace humanav::solver
