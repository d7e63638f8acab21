#include "ir/ProgramText.h"

#include <cstdio>
#include <limits>

namespace humanav::ir::programtext {
namespace {

bool isLower(char c) { return c >= 'a' && c <= 'z'; }
bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

void setWhy(std::string* why, std::string text) {
  if (why) *why = std::move(text);
}

std::string hexByte(unsigned char c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "\\x%02x", c);
  return buffer;
}

}  // namespace

std::optional<std::string> quoteString(std::string_view value, StringStyle style, std::string* why) {
  std::string out = "\"";
  out.reserve(value.size() + 2);
  for (char c : value) {
    auto byte = static_cast<unsigned char>(c);
    if (byte == 0) {
      setWhy(why, "a string cannot hold a NUL byte (clingo would cut it there)");
      return std::nullopt;
    }
    if (style == StringStyle::NoEscapes) {
      if (c == '"' || c == '\\' || byte < 0x20 || byte == 0x7f) {
        setWhy(why, "DLV, DLV2 and ASP-Core-2 strings have no escapes: a quote, a backslash or a control byte (" +
                        hexByte(byte) + ") cannot be written");
        return std::nullopt;
      }
      out += c;
      continue;
    }
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;  // clingo's lexer takes every other byte inside a string literally
    }
  }
  out += '"';
  return out;
}

bool isConstantName(std::string_view text) {
  if (text.empty() || text.size() > kMaxNameBytes || !isLower(text[0])) return false;
  for (char c : text)
    if (!isLower(c) && !isUpper(c) && !isDigit(c) && c != '_') return false;
  return text != "not";
}

std::optional<std::string> landmarkProblem(std::string_view text) {
  if (text.empty()) return "a landmark name cannot be empty";
  if (text.size() > kMaxNameBytes)
    return "a landmark name has at most " + std::to_string(kMaxNameBytes) + " bytes, this one has " +
           std::to_string(text.size());
  if (!isLower(text[0])) return "a landmark name starts with a lowercase letter a-z";
  for (char c : text)
    if (!isLower(c) && !isDigit(c) && c != '_')
      return "a landmark name holds only lowercase letters a-z, digits and '_', not '" +
             displayValue(std::string_view(&c, 1)) + "'";
  if (text == "not") return "'not' is a keyword, not a landmark name";
  return std::nullopt;
}

std::string normaliseLandmark(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c == ' ' || c == '-')
      c = '_';
    else if (isUpper(c))
      c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

std::string_view landmarkRule() {
  return "a landmark name is a lowercase letter followed by lowercase letters, digits and '_' "
         "(such as gas_station), at most 64 bytes";
}

std::optional<std::string> sortValueProblem(Sort sort, const Term& term, std::int64_t horizon) {
  if (!term.isGround()) return "a value must be ground";
  if (sort == Sort::Landmark) {
    if (term.kind == TermKind::String) return "a landmark is a name such as gas_station, not a string";
    if (term.kind != TermKind::Constant) return std::string(landmarkRule());
    return landmarkProblem(term.name.str());
  }
  if (!sortAdmits(sort, term, horizon))
    return "not a " + std::string(sortName(sort)) + " (" + std::string(sortDescription(sort)) + ")";
  return std::nullopt;
}

std::optional<std::string> groundTermText(const Term& term, std::string* why) {
  switch (term.kind) {
    case TermKind::Integer:
      if (term.value < std::numeric_limits<std::int32_t>::min() ||
          term.value > std::numeric_limits<std::int32_t>::max()) {
        setWhy(why, "the integer " + std::to_string(term.value) + " does not fit clingo's 32 bits");
        return std::nullopt;
      }
      return std::to_string(term.value);
    case TermKind::Constant:
      if (!isConstantName(term.name.str())) {
        setWhy(why, "'" + displayValue(term.name.str()) + "' is not a constant name ([a-z][A-Za-z0-9_]*)");
        return std::nullopt;
      }
      return std::string(term.name.str());
    case TermKind::String: return quoteString(term.name.str(), StringStyle::Clingo, why);
    case TermKind::Function: {
      if (term.args.empty()) {
        Term constant = Term::constant(term.name);
        return groundTermText(constant, why);
      }
      return groundAtomText(term.name.str(), term.args, why);
    }
    default: setWhy(why, "only integers, names and strings can be written as values"); return std::nullopt;
  }
}

std::optional<std::string> groundAtomText(std::string_view predicate, std::span<const Term> args, std::string* why) {
  if (!isConstantName(predicate)) {
    setWhy(why, "'" + displayValue(predicate) + "' is not a predicate name");
    return std::nullopt;
  }
  std::string out(predicate);
  if (args.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::optional<std::string> text = groundTermText(args[i], why);
    if (!text) return std::nullopt;
    if (i) out += ',';
    out += *text;
  }
  out += ')';
  return out;
}

std::string displayValue(std::string_view text, std::size_t max_bytes) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_bytes) {
      out += "...";
      break;
    }
    auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x20 || byte == 0x7f)
      out += byte == '\n' ? std::string("\\n") : hexByte(byte);
    else if (byte == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
             static_cast<unsigned char>(text[i + 1]) <= 0x9f)
      out += hexByte(static_cast<unsigned char>(text[++i]));  // a C1 control (U+0080..U+009F)
    else
      out += text[i];
  }
  return out;
}

}  // namespace humanav::ir::programtext
