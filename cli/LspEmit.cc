#include "cli/LspEmit.h"

#include <cctype>

#include "backend/Emitter.h"
#include "cli/QuietSession.h"
#include "frontend/Parser.h"

namespace humanav::cli::lsp {

namespace {

// "line:column: message" of the first error, for a code action's or a log line's reason.
std::string firstError(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources) {
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != Severity::Error && d.severity != Severity::Fatal) continue;
    PresumedLocation where = sources.presumedBegin(d.range);
    std::string at = where.valid() ? std::to_string(where.line) + ":" + std::to_string(where.column) + ": " : "";
    return at + d.message;
  }
  return "the program cannot be emitted";
}

// Words joined by single spaces: how a comment is compared, since the emitter may re-flow a block
// comment onto one line.
std::string words(std::string_view text) {
  std::string out;
  bool space = false;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

}  // namespace

EmittedDocument emitDocument(const std::string& name, const std::string& text, Dialect from, Dialect target) {
  EmittedDocument result;
  QuietSession quiet(from);
  Session& session = quiet.session;
  CollectingDiagnosticConsumer collected;
  session.diagnostics().addConsumer(&collected);
  FileId file = session.sources().addBuffer(name, text);
  ir::Program program;
  std::optional<ParsedFile> parsed = session.parse(file, std::nullopt, program);
  if (!parsed || session.diagnostics().hasErrors()) {
    session.finish();
    result.problem = firstError(collected.diagnostics, session.sources());
    return result;
  }
  result.was_reply = parsed->was_reply;
  // As `fix` without --to: the dialect the program was read as, else the one its features fit.
  result.target = target != Dialect::Auto            ? target
                  : program.dialect != Dialect::Auto ? program.dialect
                                                     : frontend::inferDialect(program.features, name).dialect;
  backend::EmitOptions options;
  options.target = result.target;
  options.keep_comments = true;
  backend::EmitResult emitted = backend::emit(program, options, session.diagnostics());
  bool failed = !emitted.ok || session.diagnostics().hasErrors();
  session.finish();
  if (failed) {
    result.problem = firstError(collected.diagnostics, session.sources());
    return result;
  }
  result.ok = true;
  result.text = std::move(emitted.text);
  result.dlv_options = std::move(emitted.dlv_options);
  return result;
}

std::vector<std::string> commentsOf(const std::string& text) {
  std::vector<std::string> comments;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"') {
      for (++i; i < text.size() && text[i] != '"' && text[i] != '\n'; ++i)
        if (text[i] == '\\') ++i;
      continue;
    }
    if (text[i] != '%') continue;
    std::size_t end = text.find('\n', i);
    if (end == std::string::npos) end = text.size();
    std::size_t body = i + 1, body_end = end;
    if (i + 1 < text.size() && text[i + 1] == '*') {
      std::size_t close = text.find("*%", i + 2);
      if (close != std::string::npos) {
        body = i + 2;
        body_end = close;
        end = close + 1;
      }
    }
    std::string comment = words(std::string_view(text).substr(body, body_end - body));
    if (!comment.empty()) comments.push_back(std::move(comment));
    i = end;
  }
  return comments;
}

EmittedDocument formatDocument(const std::string& name, const std::string& text, Dialect from) {
  EmittedDocument result = emitDocument(name, text, from, Dialect::Auto);
  if (!result.ok) {
    result.problem = "the document has errors (" + result.problem + "): formatting would drop what does not parse";
    return result;
  }
  if (result.was_reply) {
    result.ok = false;
    result.problem =
        "the document is an LLM reply: formatting would drop its prose (the 'fix all' and 'emit as' "
        "actions write its code)";
    return result;
  }
  // The emitter keeps the comments in their order, so each is looked for after the one before:
  // one pass over the text, not one per comment (a file of 100 000 comments took 21 s).
  std::string formatted = words(result.text);
  std::size_t at = 0;
  for (const std::string& comment : commentsOf(text)) {
    std::size_t found = formatted.find(comment, at);
    if (found != std::string::npos) {
      at = found + comment.size();
      continue;
    }
    result.ok = false;
    result.problem = "the emitter would drop the comment '" + comment.substr(0, 60) +
                     (comment.size() > 60 ? "..." : "") + "': the document is left as it is, so that no text is lost";
    return result;
  }
  return result;
}

}  // namespace humanav::cli::lsp
