#include "frontend/nl/Lexer.h"

#include <cctype>

namespace humanav::frontend::instruction {

namespace {

bool isLetter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

// The length of a dash that separates clauses at `i`: an em or en dash (U+2014, U+2013), or an
// ASCII '-' or '--' with white space (or the end) on both sides; 0 otherwise ('u-turn' is a word).
std::size_t dashLength(std::string_view text, std::size_t i) {
  if (text.substr(i, 3) == "\u2014" || text.substr(i, 3) == "\u2013") return 3;
  if (text[i] != '-') return 0;
  std::size_t length = text.substr(i, 2) == "--" ? 2 : 1;
  auto space = [&](std::size_t at) { return std::isspace(static_cast<unsigned char>(text[at])) != 0; };
  bool before = i == 0 || space(i - 1);
  bool after = i + length == text.size() || space(i + length);
  return before && after ? length : 0;
}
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
    } else if (std::size_t dash = dashLength(text, i); dash > 0) {
      // "turn left — then go straight", "turn left - then right": a dash between clauses is a comma.
      token.kind = Tok::Comma;
      token.text = std::string(text.substr(i, dash));
      i += dash;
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
