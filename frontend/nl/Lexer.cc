#include "frontend/nl/Lexer.h"

#include <cctype>

namespace humanav::frontend::instruction {

namespace {

bool isLetter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::vector<Token> lex(std::string_view text) {
  std::vector<Token> out;
  std::size_t i = 0;
  bool line_start = true;
  while (i < text.size()) {
    char c = text[i];
    if (c == '\n') {
      line_start = true;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    if (c == '%' && line_start) {  // a comment line (instruction files)
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    line_start = false;
    Token token;
    token.begin = static_cast<std::uint32_t>(i);
    if (isLetter(c)) {
      std::size_t j = i + 1;
      while (j < text.size() && (isLetter(text[j]) ||
                                 ((text[j] == '-' || text[j] == '\'') && j + 1 < text.size() && isLetter(text[j + 1]))))
        ++j;
      token.kind = Tok::Word;
      for (std::size_t k = i; k < j; ++k)
        token.text += static_cast<char>(std::tolower(static_cast<unsigned char>(text[k])));
      i = j;
    } else if (isDigit(c)) {
      std::size_t j = i;
      std::int64_t value = 0;
      while (j < text.size() && isDigit(text[j])) {
        value = value * 10 + (text[j] - '0');
        if (value > kNumberCap) value = kNumberCap;
        ++j;
      }
      token.kind = Tok::Number;
      token.value = value;
      // 1st, 2nd, 3rd, 4th (any of the four suffixes is accepted: "2th" still says "second").
      if (j + 1 < text.size() + 1 && j + 2 <= text.size()) {
        std::string suffix;
        suffix += static_cast<char>(std::tolower(static_cast<unsigned char>(text[j])));
        suffix += static_cast<char>(std::tolower(static_cast<unsigned char>(text[j + 1])));
        bool word_ends = j + 2 == text.size() || !isLetter(text[j + 2]);
        if (word_ends && (suffix == "st" || suffix == "nd" || suffix == "rd" || suffix == "th")) {
          token.ordinal = true;
          j += 2;
        }
      }
      token.text = std::string(text.substr(i, j - i));
      i = j;
    } else if (c == ',' || c == ';' || c == '.' || c == '!' || c == '?' || c == ':') {
      token.kind = c == ',' ? Tok::Comma : (c == ';' || c == ':') ? Tok::Semicolon : Tok::Period;
      token.text = std::string(1, c);
      ++i;
    } else {
      // One character (a whole UTF-8 sequence counts as one).
      std::size_t j = i + 1;
      if (static_cast<unsigned char>(c) >= 0xC0)
        while (j < text.size() && (static_cast<unsigned char>(text[j]) & 0xC0) == 0x80) ++j;
      token.kind = Tok::Other;
      token.text = std::string(text.substr(i, j - i));
      i = j;
    }
    token.end = static_cast<std::uint32_t>(i);
    out.push_back(std::move(token));
  }
  Token end;
  end.kind = Tok::End;
  end.begin = end.end = static_cast<std::uint32_t>(text.size());
  out.push_back(end);
  return out;
}

}  // namespace humanav::frontend::instruction
