// The lexer of the instruction compiler (frontend/nl/Instruction.h): words (lower-cased, with their
// byte range), numbers, ordinals ("2nd", "second"), punctuation. Internal to frontend/nl/.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Source.h"

namespace humanav::frontend::instruction {

enum class Tok : std::uint8_t { Word, Number, Comma, Semicolon, Period, Other, End };

struct Token {
  Tok kind = Tok::End;
  std::string text;                  // lower-cased word or the characters as written
  std::int64_t value = 0;            // Number: its value (capped); words that are numbers too: see numberWord
  bool ordinal = false;              // Number written "2nd", or an ordinal word ("second")
  std::uint32_t begin = 0, end = 0;  // byte offsets in the buffer
};

// Splits `text`: letters (with inner hyphens and apostrophes) form words, digits numbers (a suffix
// st/nd/rd/th makes an ordinal), ',', ';', '.', '!', '?' and ':' are punctuation, anything else
// (quotes, brackets, non-ASCII) is one Other token per character. Lines whose first non-blank
// character is '%' are comments. The last token is End.
std::vector<Token> lex(std::string_view text);

inline constexpr std::int64_t kNumberCap = 1000000;  // longer numbers lex as this (then refused)

}  // namespace humanav::frontend::instruction
