// The ANTLR session behind StatementParser: lexer, parser, error strategies and the first-error
// listener (internal to frontend/: it names ANTLR types; only frontend's .cc files include it).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "AspLexer.h"
#include "AspParser.h"
#include "antlr4-runtime.h"
#include "frontend/StatementParser.h"

namespace humanav::frontend {

using humanav_grammar::AspLexer;
using P = humanav_grammar::AspParser;

// Thrown by the builder after it reported why a statement cannot be kept; never leaves frontend/.
struct StatementDropped {};

// Keeps the first syntax error of a parse.
class FirstErrorListener : public antlr4::BaseErrorListener {
 public:
  void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending, std::size_t, std::size_t,
                   const std::string&, std::exception_ptr) override {
    if (seen) return;
    seen = true;
    offending_type = offending ? offending->getType() : antlr4::Token::EOF;
    offending_start = offending ? offending->getStartIndex() : 0;
    offending_stop = offending ? offending->getStopIndex() : 0;
    offending_text = offending ? offending->getText() : "";
    expected.clear();
    if (auto* parser = dynamic_cast<antlr4::Parser*>(recognizer)) {
      try {
        for (auto type : parser->getExpectedTokens().toList()) expected.push_back(static_cast<std::size_t>(type));
      } catch (...) {
        expected.clear();  // the expected set is only a hint
      }
    }
  }
  void clear() {
    seen = false;
    expected.clear();
  }

  bool seen = false;
  std::size_t offending_type = 0;
  std::size_t offending_start = 0;
  std::size_t offending_stop = 0;
  std::string offending_text;
  std::vector<std::size_t> expected;
};

struct StatementParser::Impl {
  antlr4::ANTLRInputStream input;
  AspLexer lexer{&input};
  antlr4::CommonTokenStream tokens{&lexer};
  P parser{&tokens};
  std::shared_ptr<antlr4::BailErrorStrategy> bail = std::make_shared<antlr4::BailErrorStrategy>();
  std::shared_ptr<antlr4::DefaultErrorStrategy> recovering = std::make_shared<antlr4::DefaultErrorStrategy>();
  FirstErrorListener listener;
  P::SingleStatementContext* tree = nullptr;
  std::vector<std::uint32_t> byte_of;  // code point index -> byte offset; empty for ASCII text
  std::string text;                    // the statement text as parsed
  FileId file = kInvalidFile;
  std::uint32_t base = 0;
  SyntaxProblem problem;
  std::size_t ll_fallbacks = 0;
  bool string_escapes = true;
  std::uint32_t buffer_end = std::numeric_limits<std::uint32_t>::max();

  Impl() {
    lexer.removeErrorListeners();
    parser.removeErrorListeners();
    parser.addErrorListener(&listener);
  }

  std::uint32_t byteAt(std::size_t index) const {
    if (byte_of.empty()) return static_cast<std::uint32_t>(std::min(index, text.size()));
    return byte_of[std::min(index, byte_of.size() - 1)];
  }
  // Clamped to the buffer: a repaired text (with a '.' appended) reaches past the buffer's end.
  SourceRange tokenRange(std::size_t start, std::size_t stop) const {
    std::uint32_t begin = std::min(base + byteAt(start), buffer_end);
    std::uint32_t end = std::min(base + byteAt(stop + 1), buffer_end);
    return SourceRange{file, begin, std::max(begin, end)};
  }
  void describeProblem();
};

}  // namespace humanav::frontend
