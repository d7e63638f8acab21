#include "frontend/FastPath.h"

#include <charconv>

namespace humanav::frontend {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
bool isLower(char c) { return c >= 'a' && c <= 'z'; }
bool isWordChar(char c) { return isLower(c) || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

class FactScanner {
 public:
  FactScanner(std::string_view text, FileId file, std::uint32_t base) : text_(text), file_(file), base_(base) {}

  std::optional<ir::Statement> run() {
    skipSpace();
    std::uint32_t atom_begin = pos_;
    std::string_view name;
    if (!identifier(name)) return std::nullopt;
    ir::Atom atom;
    atom.predicate = Symbol::intern(name);
    std::uint32_t atom_end = pos_;
    skipSpace();
    if (peek() == '(') {
      ++pos_;
      while (true) {
        skipSpace();
        if (!argument(atom.args)) return std::nullopt;
        skipSpace();
        if (peek() == ',') {
          ++pos_;
          continue;
        }
        if (peek() == ')') {
          ++pos_;
          break;
        }
        return std::nullopt;
      }
      atom_end = pos_;
    }
    skipSpace();
    if (peek() != '.') return std::nullopt;
    ++pos_;
    skipSpace();
    if (pos_ != text_.size()) return std::nullopt;

    atom.range = range(atom_begin, atom_end);
    ir::Literal literal;
    literal.kind = ir::LiteralKind::Atom;
    literal.atom = std::move(atom);
    literal.range = range(atom_begin, atom_end);
    ir::Rule rule;
    rule.head.kind = ir::HeadKind::Disjunction;
    rule.head.range = literal.range;
    rule.head.disjuncts.push_back(std::move(literal));
    ir::Statement statement;
    statement.kind = ir::StatementKind::Rule;
    statement.data = std::move(rule);
    return statement;
  }

 private:
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  }
  SourceRange range(std::uint32_t begin, std::uint32_t end) const {
    return SourceRange{file_, base_ + begin, base_ + end};
  }

  // [a-z][A-Za-z0-9_]*, but not the keyword `not` (primes and leading '_' go to the grammar).
  bool identifier(std::string_view& out) {
    std::uint32_t begin = pos_;
    if (!isLower(peek())) return false;
    while (pos_ < text_.size() && isWordChar(text_[pos_])) ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '\'') return false;
    out = text_.substr(begin, pos_ - begin);
    return out != "not";
  }

  bool argument(std::vector<ir::Term>& args) {
    std::uint32_t begin = pos_;
    char c = peek();
    if (isDigit(c)) {
      while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_;
      if (pos_ < text_.size() && (isWordChar(text_[pos_]) || text_[pos_] == '.')) return false;  // 0x1F, 1..3
      std::int64_t value = 0;
      auto [end, error] = std::from_chars(text_.data() + begin, text_.data() + pos_, value);
      if (error != std::errc() || value > 2147483647) return false;  // the grammar reports it, located
      args.push_back(ir::Term::integer(value, range(begin, pos_)));
      return true;
    }
    if (c == '"') {
      ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\' || text_[pos_] == '\n' || text_[pos_] == '\r') return false;
        ++pos_;
      }
      if (pos_ >= text_.size()) return false;
      ++pos_;
      args.push_back(ir::Term::string(Symbol::intern(text_.substr(begin + 1, pos_ - begin - 2)), range(begin, pos_)));
      return true;
    }
    std::string_view name;
    if (!identifier(name)) return false;
    std::uint32_t end = pos_;
    skipSpace();
    if (peek() == '(') return false;  // a function term: the grammar builds it
    args.push_back(ir::Term::constant(Symbol::intern(name), range(begin, end)));
    return true;
  }

  std::string_view text_;
  FileId file_;
  std::uint32_t base_;
  std::uint32_t pos_ = 0;
};

}  // namespace

std::optional<ir::Statement> parseSimpleFact(std::string_view text, FileId file, std::uint32_t base) {
  return FactScanner(text, file, base).run();
}

}  // namespace humanav::frontend
