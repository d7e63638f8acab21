// The wording of a syntax error: what was found, what was expected (the tokens ANTLR expected,
// filtered and named as a person reads them) and the note that suggests the fix.
#include <fmt/format.h>

#include <algorithm>

#include "frontend/StatementParserImpl.h"

namespace humanav::frontend {

namespace {

std::string tokenDisplay(const antlr4::dfa::Vocabulary& vocabulary, std::size_t type) {
  switch (type) {
    case antlr4::Token::EOF: return "the end of the statement";
    case AspLexer::IDENT: return "an identifier";
    case AspLexer::VARIABLE: return "a variable";
    case AspLexer::NUMBER: return "a number";
    case AspLexer::STRING: return "a string";
    case AspLexer::ANONYMOUS: return "'_'";
    default: break;
  }
  std::string literal = vocabulary.getLiteralName(type);
  if (!literal.empty()) return literal;
  return vocabulary.getDisplayName(type);
}

}  // namespace

void StatementParser::Impl::describeProblem() {
  const auto& vocabulary = parser.getVocabulary();
  problem = SyntaxProblem{};
  problem.at_end = listener.offending_type == antlr4::Token::EOF;
  if (problem.at_end) {
    std::size_t end_index = byte_of.empty() ? text.size() : byte_of.size() - 1;
    std::uint32_t end = std::min(base + byteAt(end_index), buffer_end);
    problem.range = SourceRange{file, end, end};
  } else {
    problem.range = tokenRange(listener.offending_start, listener.offending_stop);
  }
  std::string expected;
  std::vector<std::size_t> shown;
  for (auto type : listener.expected)
    if (type != AspLexer::PROLOG_LE && type != AspLexer::PROLOG_NE && type != AspLexer::PROLOG_NOT &&
        type != AspLexer::PROLOG_ARITH_EQ && type != AspLexer::PROLOG_ARITH_NE && type != AspLexer::BANG &&
        type != AspLexer::AVG && type != AspLexer::EVEN && type != AspLexer::ODD && type != AspLexer::EXISTS)
      shown.push_back(type);
  // 'v' and 'is' are identifiers wherever an identifier may stand: "expected 'v', 'is' or an
  // identifier" (after '#const') would suggest writing one of them.
  if (std::find(shown.begin(), shown.end(), AspLexer::IDENT) != shown.end())
    std::erase_if(shown, [](std::size_t type) { return type == AspLexer::VEL || type == AspLexer::IS; });
  if (shown.size() > 6) {
    // Too many to list (every operator may continue a term): name what closes the construct.
    std::vector<std::size_t> closing;
    for (auto type : shown)
      if (type == AspLexer::RPAREN || type == AspLexer::RBRACE || type == AspLexer::RBRACK || type == AspLexer::DOT ||
          type == AspLexer::CONS)
        closing.push_back(type);
    shown = std::move(closing);
    if (!shown.empty()) shown.push_back(0);  // marks "or an operator"
  }
  if (!shown.empty() && shown.size() <= 6) {
    for (std::size_t i = 0; i < shown.size(); ++i) {
      if (i > 0) expected += i + 1 == shown.size() ? " or " : ", ";
      expected += shown[i] == 0 ? std::string("an operator") : tokenDisplay(vocabulary, shown[i]);
    }
  }
  problem.names_expected = !expected.empty();
  if (problem.at_end) {
    problem.message =
        expected.empty() ? "unexpected end of statement" : "unexpected end of statement, expected " + expected;
    problem.note = "the statement is incomplete; finish it before its final '.'";
  } else if (listener.offending_type == AspLexer::UNKNOWN_CHAR) {
    problem.message = fmt::format("unexpected character '{}'{}", listener.offending_text,
                                  expected.empty() ? "" : ", expected " + expected);
    problem.note = "ASP does not use this character outside strings and comments; remove it";
  } else {
    problem.message =
        fmt::format("unexpected {}{}",
                    listener.offending_type == AspLexer::IDENT || listener.offending_type == AspLexer::VARIABLE ||
                            listener.offending_type == AspLexer::NUMBER
                        ? fmt::format("{} '{}'",
                                      listener.offending_type == AspLexer::IDENT      ? "identifier"
                                      : listener.offending_type == AspLexer::VARIABLE ? "variable"
                                                                                      : "number",
                                      listener.offending_text)
                        : fmt::format("'{}'", listener.offending_text),
                    expected.empty() ? "" : ", expected " + expected);
    problem.note =
        expected.empty() ? "check the statement against the ASP syntax near this point" : "write " + expected + " here";
  }
}

}  // namespace humanav::frontend
