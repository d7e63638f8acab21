#include "frontend/Parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "frontend/Arithmetic.h"
#include "frontend/DialectAdvice.h"
#include "frontend/FastPath.h"
#include "frontend/Scanner.h"
#include "frontend/StatementParser.h"
#include "ir/InputFile.h"

namespace humanav::frontend {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxIncludeDepth = 32;
// Recovery tries to cut a failed statement at this many line breaks at most, and only in
// statements up to this size (each try parses the statement again; keeps errors cheap).
constexpr std::size_t kMaxRecoveryCuts = 16;
constexpr std::size_t kMaxRecoveryBytes = std::size_t{64} * 1024;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string_view trimRight(std::string_view s) {
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

// A line that could be a complete statement missing its '.' ends like a term or an atom does.
bool endsLikeStatement(std::string_view s) {
  if (s.empty()) return false;
  char c = s.back();
  return std::isalnum(static_cast<unsigned char>(c)) || c == ')' || c == '"' || c == '}' || c == ']' || c == '_';
}

class FileParseRun {
 public:
  FileParseRun(SourceManager& sources, DiagnosticEngine& diagnostics, const ParseOptions& options,
               const StatementSink& sink)
      : sources_(sources), diagnostics_(diagnostics), options_(options), sink_(sink), arithmetic_(diagnostics) {
    parser_.setStringEscapes(options.dialect != Dialect::Dlv2);
  }

  void parseFile(FileId file) {
    std::string_view text = sources_.text(file);
    if (!validateText(text, file, diagnostics_)) return;
    parser_.setBufferEnd(static_cast<std::uint32_t>(text.size()));
    ScannerLimits limits{options_.max_nesting, options_.max_statement_bytes};
    StatementScanner scanner(text, file, options_.dialect, diagnostics_, limits);
    ScannedStatement scanned;
    std::size_t seen = 0;
    while (scanner.next(scanned)) {
      ++seen;
      switch (scanned.kind) {
        case ScannedStatement::Kind::Refused: break;
        case ScannedStatement::Kind::Script: handleScript(file, scanned); break;
        case ScannedStatement::Kind::Statement:
        case ScannedStatement::Kind::Incomplete: handleStatement(file, scanned); break;
      }
    }
    if (include_stack_.empty()) end_comments_ = scanner.endComments();
    if (seen == 0) {
      diagnostics_
          .report(DiagId::EmptyInput, SourceRange{file, 0, 0},
                  text.empty() ? "the input is empty; expected ASP rules or facts"
                               : "the input holds only comments and white space; expected ASP rules or facts")
          .note("write at least one fact, rule or directive, each ending with '.'");
    }
  }

  const FeatureSet& features() const { return features_; }
  const std::vector<FeatureUse>& firstUses() const { return first_uses_; }
  std::size_t statements() const { return statements_; }
  const std::vector<std::string>& endComments() const { return end_comments_; }

 private:
  // ---------------------------------------------------------------- statements

  void handleStatement(FileId file, const ScannedStatement& scanned) {
    std::string_view text = scanned.text;
    if (scanned.kind == ScannedStatement::Kind::Statement) {
      if (auto fact = parseSimpleFact(text, file, scanned.begin)) {
        fact->range = SourceRange{file, scanned.begin, scanned.end};
        deliver(std::move(*fact), scanned, {});
        return;
      }
      if (auto rule = parseSimpleRule(text, file, scanned.begin)) {
        rule->statement.range = SourceRange{file, scanned.begin, scanned.end};
        deliver(std::move(rule->statement), scanned, std::move(rule->uses));
        return;
      }
      if (parser_.parse(text, file, scanned.begin, scanned.non_ascii)) {
        build(file, scanned, SourceRange{file, scanned.begin, scanned.end});
        return;
      }
      SyntaxProblem first = parser_.problem();
      if (recoverByCutting(file, scanned, text, scanned.begin, true)) return;
      if (recoverBySkipping(file, scanned, first)) return;
      reportSyntaxError(file, scanned, first);
      return;
    }
    // The buffer ended before the statement's '.': the commonest cause is a forgotten '.'.
    std::string_view body = trimRight(text);
    std::string repaired = std::string(body) + ".";
    if (parser_.parse(repaired, file, scanned.begin, scanned.non_ascii)) {
      reportMissingPeriod(file, scanned.begin + static_cast<std::uint32_t>(body.size()));
      build(file, scanned, SourceRange{file, scanned.begin, scanned.begin + static_cast<std::uint32_t>(body.size())});
      return;
    }
    SyntaxProblem first = parser_.problem();
    if (recoverByCutting(file, scanned, text, scanned.begin, false)) return;
    if (first.at_end) {
      // Nothing else wrong was found: the statement is only incomplete.
      std::uint32_t end = scanned.begin + static_cast<std::uint32_t>(body.size());
      auto& d = diagnostics_.report(DiagId::MissingPeriod, SourceRange{file, end > 0 ? end - 1 : 0, end},
                                    "the file ends inside this statement; expected the rest of it and its final '.'");
      d.note("complete the statement and end it with '.'");
      return;
    }
    reportSyntaxError(file, scanned, first);
  }

  // A statement that does not parse may be two statements, the first lacking its '.'. Tries the
  // line breaks inside it: if the text before one parses with a '.' added and the text after it
  // parses too, reports [missing-period] at the end of the first part and keeps both.
  bool recoverByCutting(FileId file, const ScannedStatement& scanned, std::string_view text, std::uint32_t base,
                        bool terminated) {
    if (text.size() > kMaxRecoveryBytes) return false;
    std::size_t tries = 0;
    for (std::uint32_t line_break : scanned.line_breaks) {
      if (line_break < base) continue;
      if (++tries > kMaxRecoveryCuts) break;
      std::uint32_t cut = line_break - base;
      if (cut >= text.size()) break;
      std::string_view head = trimRight(text.substr(0, cut));
      if (!endsLikeStatement(head)) continue;
      std::string repaired_head = std::string(head) + ".";
      if (!parser_.parse(repaired_head, file, base, scanned.non_ascii)) continue;
      std::string_view rest_view = text.substr(cut);
      std::string rest = terminated ? std::string(rest_view) : std::string(trimRight(rest_view)) + ".";
      if (trimRight(rest_view).find_first_not_of(" \t\r\n\f\v") == std::string_view::npos) continue;
      std::uint32_t rest_base = base + cut;
      if (!parser_.parse(rest, file, rest_base, scanned.non_ascii)) continue;
      // Both parts parse: commit. Parse the head again (the parser keeps only the last tree).
      std::uint32_t head_end = base + static_cast<std::uint32_t>(head.size());
      reportMissingPeriod(file, head_end);
      parser_.parse(repaired_head, file, base, scanned.non_ascii);
      build(file, scanned, SourceRange{file, base, head_end});
      // The rest starts at its first non-space character.
      std::size_t skip = rest_view.find_first_not_of(" \t\r\n\f\v");
      std::uint32_t rest_begin = rest_base + static_cast<std::uint32_t>(skip);
      std::string trimmed_rest = rest.substr(skip);
      parser_.parse(trimmed_rest, file, rest_begin, scanned.non_ascii);
      if (!terminated)
        reportMissingPeriod(file, rest_begin + static_cast<std::uint32_t>(trimRight(rest_view.substr(skip)).size()));
      ScannedStatement rest_statement;
      rest_statement.block_comment = scanned.block_comment;
      std::uint32_t rest_end =
          terminated ? scanned.end : rest_begin + static_cast<std::uint32_t>(trimRight(rest_view.substr(skip)).size());
      build(file, rest_statement, SourceRange{file, rest_begin, rest_end});
      return true;
    }
    return false;
  }

  // A broken statement may swallow the good one after it when the scanner finds no '.' between
  // them (e.g. an unclosed parenthesis). If the text after a line break parses on its own, reports
  // the first error before that break and keeps the statement after it.
  bool recoverBySkipping(FileId file, const ScannedStatement& scanned, const SyntaxProblem& first) {
    if (scanned.text.size() > kMaxRecoveryBytes) return false;
    std::size_t tries = 0;
    for (std::uint32_t line_break : scanned.line_breaks) {
      if (++tries > kMaxRecoveryCuts) break;
      std::string_view rest = scanned.text.substr(line_break - scanned.begin);
      std::size_t skip = rest.find_first_not_of(" \t\r\n\f\v");
      if (skip == std::string_view::npos) break;
      std::uint32_t rest_begin = line_break + static_cast<std::uint32_t>(skip);
      if (!parser_.parse(rest.substr(skip), file, rest_begin, scanned.non_ascii)) continue;
      // Report the error inside the part that was cut off: at the cut when it ran past it.
      SyntaxProblem problem = first;
      if (problem.range.begin >= line_break || problem.at_end) {
        std::string_view head = trimRight(scanned.text.substr(0, line_break - scanned.begin));
        std::uint32_t end = scanned.begin + static_cast<std::uint32_t>(head.size());
        problem.range = SourceRange{file, end > 0 ? end - 1 : 0, end};
        problem.message = "this statement is incomplete (an unclosed bracket or a missing part?)";
        problem.note = "complete the statement and end it with '.'";
      }
      reportSyntaxError(file, scanned, problem);
      ScannedStatement rest_statement;
      build(file, rest_statement, SourceRange{file, rest_begin, scanned.end});
      return true;
    }
    return false;
  }

  void reportMissingPeriod(FileId file, std::uint32_t end) {
    auto& d = diagnostics_.report(DiagId::MissingPeriod, SourceRange{file, end > 0 ? end - 1 : 0, end},
                                  "expected '.' at the end of this statement");
    d.note("every fact, rule and directive ends with '.'");
    d.fix(SourceRange{file, end, end}, ".");
  }

  void reportSyntaxError(FileId file, const ScannedStatement& scanned, const SyntaxProblem& problem) {
    // Theory atoms (clingo) and external atoms (DLV2) both start with '&name': name them.
    std::string_view text = scanned.text;
    for (std::size_t i = 0; i + 1 < text.size(); ++i) {
      if (text[i] == '&' && std::islower(static_cast<unsigned char>(text[i + 1]))) {
        std::size_t j = i + 1;
        while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
        auto begin = scanned.begin + static_cast<std::uint32_t>(i);
        diagnostics_
            .report(DiagId::TheoryUnsupported, SourceRange{file, begin, scanned.begin + static_cast<std::uint32_t>(j)},
                    fmt::format("'{}' is a theory atom (clingo) or an external atom (DLV2); neither is supported",
                                text.substr(i, j - i)))
            .note("express the condition with ordinary atoms, or give the data as facts");
        return;
      }
    }
    if (std::size_t dollar = text.find('$'); dollar != std::string_view::npos) {
      auto begin = scanned.begin + static_cast<std::uint32_t>(dollar);
      diagnostics_
          .report(DiagId::TheoryUnsupported, SourceRange{file, begin, begin + 1},
                  "'$' constraint variables (clingo's CSP syntax, '$x $= 1') are not supported")
          .note("write the constraint over ordinary atoms and integer terms");
      return;
    }
    if (scanned.non_ascii && reportLookalikes(file, scanned)) return;
    if (!problem.names_expected && reportUnbalanced(file, scanned, problem)) return;
    auto& d = diagnostics_.report(DiagId::SyntaxError, problem.range, problem.message);
    if (!problem.note.empty()) d.note(problem.note);
  }

  // Word processors and models write typographic characters for ASCII ones: ':–' for ':-', '“a”'
  // for '"a"', '≤' for '<='. ASP reads none of them, so the statement cannot parse; name the first
  // one and give the ASCII text of every one in the statement (not inside strings or comments).
  bool reportLookalikes(FileId file, const ScannedStatement& scanned) {
    struct Lookalike {
      std::string_view bytes;
      std::string_view ascii;
      std::string_view name;
    };
    static constexpr std::array<Lookalike, 12> kLookalikes = {{
        {"\u201C", "\"", "left double quotation mark"},
        {"\u201D", "\"", "right double quotation mark"},
        {"\u201E", "\"", "double low-9 quotation mark"},
        {"\u2033", "\"", "double prime"},
        {"\u2010", "-", "hyphen"},
        {"\u2011", "-", "non-breaking hyphen"},
        {"\u2013", "-", "en dash"},
        {"\u2014", "-", "em dash"},
        {"\u2212", "-", "minus sign"},
        {"\u2264", "<=", "less-than or equal to"},
        {"\u2265", ">=", "greater-than or equal to"},
        {"\u2260", "!=", "not equal to"},
    }};
    std::string_view text = scanned.text;
    std::optional<std::size_t> first;
    const Lookalike* first_kind = nullptr;
    std::vector<std::pair<SourceRange, std::string_view>> replacements;
    bool in_string = false;       // an ASCII string
    bool in_typographic = false;  // a string opened by a typographic quote
    for (std::size_t i = 0; i < text.size(); ++i) {
      char c = text[i];
      if (in_string) {
        if (c == '\\')
          ++i;
        else if (c == '"')
          in_string = false;
        continue;
      }
      if (c == '"' && !in_typographic) {
        in_string = true;
        continue;
      }
      if (c == '%' && !in_typographic) {
        while (i < text.size() && text[i] != '\n') ++i;
        continue;
      }
      if (static_cast<unsigned char>(c) < 0x80) continue;
      for (const Lookalike& lookalike : kLookalikes) {
        if (text.substr(i, lookalike.bytes.size()) != lookalike.bytes) continue;
        bool quote = lookalike.ascii == "\"";
        if (in_typographic && !quote) break;  // text inside the string the quotes meant
        if (quote) in_typographic = !in_typographic;
        auto begin = scanned.begin + static_cast<std::uint32_t>(i);
        replacements.emplace_back(SourceRange{file, begin, begin + static_cast<std::uint32_t>(lookalike.bytes.size())},
                                  lookalike.ascii);
        if (!first) {
          first = i;
          first_kind = &lookalike;
        }
        i += lookalike.bytes.size() - 1;
        break;
      }
    }
    if (!first) return false;
    auto& d = diagnostics_.report(DiagId::SyntaxError, replacements.front().first,
                                  fmt::format("unexpected character '{}' ({}); ASP is written in ASCII: write '{}'",
                                              first_kind->bytes, first_kind->name, first_kind->ascii));
    d.note("typographic quotes, dashes and comparison signs come from a word processor or a model's formatting");
    for (const auto& [where, ascii] : replacements) d.fix(where, std::string(ascii));
    return true;
  }

  // When the parser cannot say what it expected, an unbalanced bracket usually is the reason.
  bool reportUnbalanced(FileId file, const ScannedStatement& scanned, const SyntaxProblem& problem) {
    std::vector<std::uint32_t> open;
    std::string_view text = scanned.text;
    auto closing = [](char c) { return c == '(' ? ')' : c == '[' ? ']' : '}'; };
    for (std::uint32_t i = 0; i < text.size(); ++i) {
      char c = text[i];
      if (c == '"') {
        for (++i; i < text.size() && text[i] != '"'; ++i)
          if (text[i] == '\\') ++i;
        continue;
      }
      if (c == '(' || c == '[' || c == '{') open.push_back(i);
      if (c == ')' || c == ']' || c == '}') {
        if (open.empty() || closing(text[open.back()]) != c) {
          auto at = scanned.begin + i;
          diagnostics_
              .report(DiagId::SyntaxError, SourceRange{file, at, at + 1},
                      fmt::format("unexpected '{}' without a matching opening bracket", c))
              .note("remove it, or add the opening bracket it closes");
          return true;
        }
        open.pop_back();
      }
    }
    if (open.empty()) return false;
    auto at = scanned.begin + open.back();
    auto where = sources_.presumed(file, at);
    auto& d = diagnostics_.report(DiagId::SyntaxError, problem.range,
                                  fmt::format("unexpected {}: the '{}' at {}:{} is never closed; expected '{}'",
                                              problem.at_end ? std::string("end of statement")
                                                             : "'" + std::string(sources_.text(problem.range)) + "'",
                                              text[open.back()], where.line, where.column, closing(text[open.back()])));
    d.note(fmt::format("close it with '{}'", closing(text[open.back()])), SourceRange{file, at, at + 1});
    return true;
  }

  void build(FileId, const ScannedStatement& scanned, SourceRange range) {
    BuiltStatement built = parser_.build(range, diagnostics_);
    for (auto& statement : built.statements) deliver(std::move(statement), scanned, built.uses);
  }

  void handleScript(FileId file, const ScannedStatement& scanned) {
    SourceRange range{file, scanned.begin, scanned.end};
    if (!options_.allow_scripts) {
      diagnostics_
          .report(DiagId::ScriptRefused, scanned.script_header,
                  fmt::format("'#script{}' is refused: a script runs arbitrary code",
                              scanned.script_language.empty() ? std::string()
                                                              : " (" + std::string(scanned.script_language) + ")"))
          .note("pass --allow-scripts to keep the block (humanav never runs it while checking)");
      return;
    }
    ir::Script script;
    script.language = Symbol::intern(scanned.script_language);
    script.code = std::string(scanned.script_code);
    ir::Statement statement;
    statement.kind = ir::StatementKind::Script;
    statement.data = std::move(script);
    statement.range = range;
    std::vector<FeatureUse> uses{{Feature::Script, scanned.script_header}};
    statement.features.add(Feature::Script);
    deliver(std::move(statement), scanned, std::move(uses));
  }

  // Records features, checks them against an explicit dialect, handles #include, and hands the
  // statement to the sink.
  void deliver(ir::Statement statement, const ScannedStatement& scanned, std::vector<FeatureUse> uses) {
    if (scanned.block_comment) {
      statement.features.add(Feature::BlockComment);
      uses.push_back({Feature::BlockComment, statement.range});
    }
    // `%@...` is a DLV2 annotation; for every other dialect it is only a comment.
    if (scanned.annotation && (options_.dialect == Dialect::Auto || options_.dialect == Dialect::Dlv2)) {
      statement.features.add(Feature::Annotation);
      uses.push_back({Feature::Annotation, statement.range});
    }
    statement.comments = scanned.comments;
    statement.trailing_comments = scanned.trailing_comments;
    checkDialect(uses);
    statement.feature_uses = uses;
    for (const auto& u : uses)
      if (!features_.has(u.feature)) first_uses_.push_back(u);
    features_.merge(statement.features);
    if (statement.kind == ir::StatementKind::Include && !statement.as<ir::Include>().system) {
      handleInclude(std::move(statement));
      return;
    }
    if (!options_.allow_scripts && refuseExternalCalls(statement)) return;
    // Ground arithmetic that would wrap, crash or hang clingo never reaches the sink.
    if (!arithmetic_.check(statement)) return;
    ++statements_;
    sink_(std::move(statement));
  }

  // `@f(...)` calls a function of a #script. Without scripts clingo evaluates it as undefined, so the
  // literal holding it is false: `:- p, @check(1) = 1.` would vanish silently. Refused, located,
  // like #script itself. Returns whether the statement holds one.
  bool refuseExternalCalls(const ir::Statement& statement) {
    bool found = false;
    std::function<void(const ir::Term&)> visit = [&](const ir::Term& t) {
      if (t.kind == ir::TermKind::External) {
        found = true;
        diagnostics_
            .report(DiagId::ScriptRefused, t.range,
                    fmt::format("the external function call '@{}(...)' is refused: it runs script code", t.name.str()))
            .note(
                "without a #script, clingo makes '@f(...)' undefined and the literal holding it false, so the "
                "statement would silently never apply; compute the value with rules, or pass --allow-scripts "
                "with the #script that defines it");
        return;  // its arguments are not looked at: the statement is refused already
      }
      for (const ir::Term& a : t.args) visit(a);
    };
    ir::forEachTerm(statement, visit);
    return found;
  }

  void checkDialect(const std::vector<FeatureUse>& uses) {
    if (options_.dialect == Dialect::Auto) return;
    for (const auto& u : uses) {
      if (frontendSupports(options_.dialect, u.feature)) continue;
      auto& d = diagnostics_.report(
          DiagId::DialectFeature, u.range,
          fmt::format("{} is not {} syntax", featureName(u.feature), dialectDisplayName(options_.dialect)));
      d.note(dialectAdvice(u.feature, options_.dialect));
    }
  }

  // ---------------------------------------------------------------- #include

  void handleInclude(ir::Statement statement) {
    const auto& include = statement.as<ir::Include>();
    SourceRange where = statement.range;
    auto refuse = [&](std::string message, std::string note) {
      diagnostics_.report(DiagId::IncludeRefused, where, std::move(message)).note(std::move(note));
    };
    if (options_.include_paths.empty()) {
      refuse(fmt::format("'#include \"{}\"' is refused: included files are read only from allowed directories",
                         include.path),
             "pass --include-path DIR to allow files inside DIR");
      return;
    }
    std::error_code error;
    std::vector<fs::path> roots;
    for (const auto& dir : options_.include_paths) {
      fs::path root = fs::weakly_canonical(fs::path(dir), error);
      if (!error) roots.push_back(root);
    }
    std::vector<fs::path> candidates;
    fs::path requested(include.path);
    if (requested.is_absolute()) {
      candidates.push_back(requested);
    } else {
      fs::path including(sources_.buffer(where.file).name);
      if (including.has_parent_path()) candidates.push_back(including.parent_path() / requested);
      for (const auto& root : roots) candidates.push_back(root / requested);
    }
    std::optional<fs::path> resolved;
    for (const auto& candidate : candidates) {
      fs::path canonical = fs::weakly_canonical(candidate, error);
      if (error || !fs::is_regular_file(canonical, error)) continue;
      bool inside = std::any_of(roots.begin(), roots.end(), [&](const fs::path& root) {
        auto [root_end, unused] = std::mismatch(root.begin(), root.end(), canonical.begin(), canonical.end());
        (void)unused;
        return root_end == root.end();
      });
      if (inside) {
        resolved = canonical;
        break;
      }
    }
    if (!resolved) {
      refuse(
          fmt::format("'#include \"{}\"' is refused: the file is not inside an --include-path directory", include.path),
          "move the file into an allowed directory or pass its directory with --include-path");
      return;
    }
    if (!options_.resolve_includes) {
      ++statements_;
      sink_(std::move(statement));
      return;
    }
    std::string key = resolved->string();
    if (std::find(include_stack_.begin(), include_stack_.end(), key) != include_stack_.end()) {
      refuse(fmt::format("'#include \"{}\"' would include '{}' again (an include cycle)", include.path, key),
             "remove the #include that closes the cycle");
      return;
    }
    if (include_stack_.size() >= kMaxIncludeDepth) {
      diagnostics_
          .report(DiagId::LimitExceeded, where,
                  fmt::format("#include is nested deeper than {} files", kMaxIncludeDepth))
          .note("flatten the includes");
      return;
    }
    ReadResult content = readInputFile(key, "the included file");
    if (!content.ok()) {
      diagnostics_
          .report(content.status == ReadStatus::TooLarge ? DiagId::LimitExceeded : DiagId::IoError, where,
                  content.message)
          .note("check that the file exists, is a regular file and is readable");
      return;
    }
    FileId included = sources_.addBuffer(key, std::move(content.text), sources_.buffer(where.file).origin);
    include_stack_.push_back(key);
    parseFile(included);
    include_stack_.pop_back();
    parser_.setBufferEnd(static_cast<std::uint32_t>(sources_.text(where.file).size()));
  }

  SourceManager& sources_;
  DiagnosticEngine& diagnostics_;
  const ParseOptions& options_;
  const StatementSink& sink_;
  StatementParser parser_;
  ArithmeticChecker arithmetic_;
  FeatureSet features_;
  std::vector<FeatureUse> first_uses_;
  std::vector<std::string> include_stack_;
  std::vector<std::string> end_comments_;  // of the top-level buffer
  std::size_t statements_ = 0;
};

}  // namespace

ParseSummary parseBuffer(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                         const ParseOptions& options, const StatementSink& sink) {
  std::size_t errors_before = diagnostics.errorCount();
  FileParseRun run(sources, diagnostics, options, sink);
  run.parseFile(file);

  ParseSummary summary;
  summary.statements = run.statements();
  summary.end_comments = run.endComments();
  summary.dialect = options.dialect;
  if (options.dialect == Dialect::Auto) {
    DialectGuess guess = inferDialect(run.features(), sources.buffer(file).name);
    summary.dialect = guess.dialect;
    if (!guess.reason.empty()) {
      // Point at the first construct that decided it.
      SourceRange where{file, 0, 0};
      for (const auto& use : run.firstUses())
        if (!frontendSupports(Dialect::Clingo, use.feature) || !frontendSupports(Dialect::Dlv, use.feature)) {
          if (frontendSupports(guess.dialect, use.feature)) {
            where = use.range;
            break;
          }
        }
      diagnostics
          .report(
              DiagId::DialectInferred, where,
              fmt::format("--from auto: reading the input as {}: {}", dialectDisplayName(guess.dialect), guess.reason))
          .note(fmt::format("pass --from {} to choose the dialect explicitly", dialectName(guess.dialect)));
    }
  }
  summary.ok = diagnostics.errorCount() == errors_before;
  return summary;
}

ir::Program parseProgram(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                         const ParseOptions& options, ParseSummary* summary) {
  ir::Program program;
  ParseSummary result = parseBuffer(file, sources, diagnostics, options, [&](ir::Statement&& statement) {
    program.features.merge(statement.features);
    program.statements.push_back(std::move(statement));
  });
  program.dialect = result.dialect;
  program.end_comments = result.end_comments;
  if (summary) *summary = result;
  return program;
}

}  // namespace humanav::frontend
