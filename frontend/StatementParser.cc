// StatementParser: the ANTLR session (SLL prediction first, full LL only when SLL fails) and the
// entry to the builder. The wording of syntax errors is in SyntaxErrors.cc, the builder in
// TreeBuilder*.cc.
#include "frontend/StatementParser.h"

#include "frontend/StatementParserImpl.h"
#include "frontend/TreeBuilder.h"

namespace humanav::frontend {

StatementParser::StatementParser() = default;
StatementParser::~StatementParser() = default;

const SyntaxProblem& StatementParser::problem() const {
  static const SyntaxProblem none;
  return impl_ ? impl_->problem : none;
}
std::size_t StatementParser::llFallbacks() const { return impl_ ? impl_->ll_fallbacks : 0; }

void StatementParser::setStringEscapes(bool enabled) {
  string_escapes_ = enabled;
  if (impl_) impl_->string_escapes = enabled;
}

void StatementParser::setBufferEnd(std::uint32_t end) {
  buffer_end_ = end;
  if (impl_) impl_->buffer_end = end;
}

StatementParser::Impl& StatementParser::session() {
  if (!impl_) {
    impl_ = std::make_unique<Impl>();
    impl_->string_escapes = string_escapes_;
    impl_->buffer_end = buffer_end_;
  }
  return *impl_;
}

bool StatementParser::parse(std::string_view text, FileId file, std::uint32_t base, bool non_ascii) {
  Impl& m = session();
  m.text.assign(text);
  m.file = file;
  m.base = base;
  m.byte_of.clear();
  if (non_ascii) {
    // ANTLR indexes code points; diagnostics need byte offsets.
    for (std::uint32_t i = 0; i < m.text.size(); ++i)
      if ((static_cast<unsigned char>(m.text[i]) & 0xC0) != 0x80) m.byte_of.push_back(i);
    m.byte_of.push_back(static_cast<std::uint32_t>(m.text.size()));
  }
  m.input.load(m.text);
  m.lexer.setInputStream(&m.input);
  m.tokens.setTokenSource(&m.lexer);
  m.parser.setTokenStream(&m.tokens);
  m.listener.clear();

  // Fast SLL prediction with bail-out; almost every statement parses here.
  m.parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
  m.parser.setErrorHandler(m.bail);
  try {
    m.tree = m.parser.singleStatement();
    if (!m.listener.seen) return true;
  } catch (const antlr4::ParseCancellationException&) {
  } catch (const antlr4::RecognitionException&) {
  }
  // Full LL with the standard strategy: exact on what SLL cannot decide, and it names the error.
  ++m.ll_fallbacks;
  m.listener.clear();
  m.tokens.seek(0);
  m.parser.reset();
  m.parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::LL);
  m.parser.setErrorHandler(m.recovering);
  try {
    m.tree = m.parser.singleStatement();
  } catch (const std::exception&) {
    if (!m.listener.seen) {
      m.listener.seen = true;
      m.listener.offending_type = antlr4::Token::EOF;
      m.listener.offending_start = m.listener.offending_stop = text.size();
    }
  }
  if (!m.listener.seen) return true;
  m.tree = nullptr;
  m.describeProblem();
  return false;
}

BuiltStatement StatementParser::build(SourceRange statement_range, DiagnosticEngine& diagnostics) {
  if (!impl_ || !impl_->tree) return {};
  TreeBuilder builder(*impl_, diagnostics);
  return builder.run(impl_->tree, statement_range);
}

}  // namespace humanav::frontend
