#include "frontend/FastPath.h"

#include <charconv>

namespace humanav::frontend {
namespace {

// The lexer's white space (WS in grammar/AspLexer.g4): '\v' is not in it, so it goes to the grammar.
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'; }
bool isLower(char c) { return c >= 'a' && c <= 'z'; }
bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool isWordChar(char c) { return isLower(c) || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The reading position in one statement's text, which starts at byte `base` of `file`: what both
// readers below share.
class Cursor {
 protected:
  Cursor(std::string_view text, FileId file, std::uint32_t base) : text_(text), file_(file), base_(base) {}

  char peek(std::uint32_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  }
  SourceRange range(std::uint32_t begin, std::uint32_t end) const {
    return SourceRange{file_, base_ + begin, base_ + end};
  }

  std::string_view text_;
  FileId file_;
  std::uint32_t base_;
  std::uint32_t pos_ = 0;
};

class FactScanner : Cursor {
 public:
  FactScanner(std::string_view text, FileId file, std::uint32_t base) : Cursor(text, file, base) {}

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
};

// Reads `[head] :- l1, ..., ln.` token by token, as grammar/AspLexer.g4 would split it, and builds
// what TreeBuilder builds for it. Every method returns false (nothing built) at the first thing it
// does not know; the grammar then reads the statement from the start.
class RuleReader : Cursor {
 public:
  RuleReader(std::string_view text, FileId file, std::uint32_t base) : Cursor(text, file, base) {}

  std::optional<FastStatement> run() {
    ir::Rule rule;
    skipSpace();
    if (atConstraintSign()) {
      rule.head.kind = ir::HeadKind::None;
      rule.head.range = range(pos_, pos_ + 2);
      pos_ += 2;
    } else {
      ir::Literal head;
      if (!atom(head.atom)) return std::nullopt;
      head.kind = ir::LiteralKind::Atom;
      head.range = head.atom.range;
      rule.head.kind = ir::HeadKind::Disjunction;
      rule.head.range = head.range;
      rule.head.disjuncts.push_back(std::move(head));
      skipSpace();
      if (!atConstraintSign()) return std::nullopt;
      pos_ += 2;
    }
    while (true) {
      skipSpace();
      ir::Literal literal;
      if (!bodyLiteral(literal)) return std::nullopt;
      rule.body.push_back(std::move(literal));
      skipSpace();
      if (peek() != ',') break;
      ++pos_;
    }
    if (peek() != '.') return std::nullopt;
    ++pos_;
    skipSpace();
    if (pos_ != text_.size()) return std::nullopt;

    FastStatement result;
    result.statement.kind = ir::StatementKind::Rule;
    result.statement.data = std::move(rule);
    result.statement.features = features_;
    result.uses = std::move(uses_);
    return result;
  }

 private:
  bool atConstraintSign() const { return peek() == ':' && peek(1) == '-'; }
  // What TreeBuilder::use does: the first use of each feature is recorded.
  void use(Feature feature, SourceRange where) {
    if (features_.has(feature)) return;
    features_.add(feature);
    uses_.push_back(ir::FeatureUse{feature, where});
  }

  // [a-z][A-Za-z0-9_]* without a prime; `not`, `v` and `is` are keywords of the lexer.
  bool identifier(std::string_view& out) {
    std::uint32_t begin = pos_;
    if (!isLower(peek())) return false;
    while (pos_ < text_.size() && isWordChar(text_[pos_])) ++pos_;
    if (peek() == '\'') return false;
    out = text_.substr(begin, pos_ - begin);
    return out != "not" && out != "v" && out != "is";
  }

  // Whether a '(' follows after white space (a function term, or DLV2's `F(1)`): left to the grammar.
  bool parenthesisFollows() {
    std::uint32_t saved = pos_;
    skipSpace();
    bool found = peek() == '(';
    pos_ = saved;
    return found;
  }

  // A variable [A-Z][A-Za-z0-9_]* or a decimal integer up to 2^31-1; a lower-case constant too
  // when `constants` (in atom arguments, not in comparisons).
  bool term(ir::Term& out, bool constants) {
    std::uint32_t begin = pos_;
    char c = peek();
    if (isDigit(c)) {
      while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_;
      // 0x1F, 3a, 3', and 1..3 are other tokens.
      if (isWordChar(peek()) || peek() == '\'' || (peek() == '.' && peek(1) == '.')) return false;
      std::int64_t value = 0;
      auto [end, error] = std::from_chars(text_.data() + begin, text_.data() + pos_, value);
      if (error != std::errc() || value > 2147483647) return false;  // the grammar reports it, located
      out = ir::Term::integer(value, range(begin, pos_));
      return true;
    }
    if (isUpper(c)) {
      while (pos_ < text_.size() && isWordChar(text_[pos_])) ++pos_;
      if (peek() == '\'' || parenthesisFollows()) return false;
      out = ir::Term::variable(Symbol::intern(text_.substr(begin, pos_ - begin)), range(begin, pos_));
      return true;
    }
    std::string_view name;
    if (!constants || !identifier(name) || parenthesisFollows()) return false;
    out = ir::Term::constant(Symbol::intern(name), range(begin, pos_));
    return true;
  }

  // A term as above, or `a + b` / `a - b` of two variables or integers (no chains, no other
  // operator: their precedence is the grammar's business).
  bool operand(ir::Term& out, bool constants) {
    std::uint32_t begin = pos_;
    if (!term(out, constants)) return false;
    if (out.kind == ir::TermKind::Constant) return true;
    std::uint32_t saved = pos_;
    skipSpace();
    char sign = peek();
    if (sign != '+' && sign != '-') {
      pos_ = saved;
      return true;
    }
    ++pos_;
    skipSpace();
    ir::Term rhs;
    if (!term(rhs, false)) return false;
    SourceRange where = range(begin, rhs.range.end - base_);
    use(Feature::ArithmeticInfix, where);
    out = ir::Term::binary(sign == '+' ? ir::BinaryOp::Add : ir::BinaryOp::Sub, std::move(out), std::move(rhs), where);
    return true;
  }

  // p or p(t1,...,tn), positive, without classical negation; `arithmetic`: `a + b` arguments too.
  bool atom(ir::Atom& out, bool arithmetic = true) {
    std::uint32_t begin = pos_;
    std::string_view name;
    if (!identifier(name)) return false;
    out.predicate = Symbol::intern(name);
    std::uint32_t end = pos_;
    skipSpace();
    if (peek() == '(') {
      ++pos_;
      while (true) {
        skipSpace();
        ir::Term argument;
        if (!(arithmetic ? operand(argument, true) : term(argument, true))) return false;
        out.args.push_back(std::move(argument));
        skipSpace();
        if (peek() == ',') {
          ++pos_;
          continue;
        }
        if (peek() != ')') return false;
        ++pos_;
        break;
      }
      end = pos_;
    }
    out.range = range(begin, end);
    return true;
  }

  // < <= > >= = != ('!=' is recorded as TreeBuilder does; '==', '<>' and the Prolog forms go to the
  // grammar).
  bool comparisonOperator(ir::CompareOp& out) {
    char c = peek();
    char next = peek(1);
    std::uint32_t length = 1;
    switch (c) {
      case '<':
        if (next == '>') return false;
        out = next == '=' ? ir::CompareOp::Le : ir::CompareOp::Lt;
        length = next == '=' ? 2 : 1;
        break;
      case '>':
        out = next == '=' ? ir::CompareOp::Ge : ir::CompareOp::Gt;
        length = next == '=' ? 2 : 1;
        break;
      case '=':
        if (next == '=' || next == '<' || next == ':' || next == '\\') return false;
        out = ir::CompareOp::Eq;
        break;
      case '!':
        if (next != '=') return false;  // '!' alone is the Prolog cut
        out = ir::CompareOp::Ne;
        length = 2;
        use(Feature::NotEqualsBang, range(pos_, pos_ + 2));  // DLV writes '<>'
        break;
      default: return false;
    }
    pos_ += length;
    return true;
  }

  bool bodyLiteral(ir::Literal& out) {
    char c = peek();
    if (c == '#') return aggregate(out);
    if (isUpper(c) || isDigit(c)) {
      out.kind = ir::LiteralKind::Comparison;
      if (!operand(out.comparison.lhs, false)) return false;
      skipSpace();
      if (!comparisonOperator(out.comparison.op)) return false;
      skipSpace();
      if (!operand(out.comparison.rhs, false)) return false;
      out.range = SourceRange::join(out.comparison.lhs.range, out.comparison.rhs.range);
      return true;
    }
    std::uint32_t begin = pos_;
    if (text_.substr(pos_, 3) == "not" && isSpace(peek(3))) {
      pos_ += 3;
      skipSpace();
      out.sign = ir::NafSign::Not;
    }
    out.kind = ir::LiteralKind::Atom;
    if (!atom(out.atom)) return false;  // also `not not`, `not -p`, `not X < 1`
    out.range = out.sign == ir::NafSign::None ? out.atom.range : range(begin, out.atom.range.end - base_);
    return true;
  }

  // #count, #sum, #min or #max {V1,...,Vk : atom} op N
  bool aggregate(ir::Literal& out) {
    struct Function {
      std::string_view name;
      ir::AggregateFunction function;
      Feature feature;
    };
    static constexpr Function kFunctions[] = {
        {"#count", ir::AggregateFunction::Count, Feature::AggregateCount},
        {"#sum", ir::AggregateFunction::Sum, Feature::AggregateSum},
        {"#min", ir::AggregateFunction::Min, Feature::AggregateMin},
        {"#max", ir::AggregateFunction::Max, Feature::AggregateMax},
    };
    std::uint32_t begin = pos_;
    const Function* function = nullptr;
    for (const Function& f : kFunctions)
      if (text_.substr(pos_, f.name.size()) == f.name) function = &f;
    if (!function) return false;
    pos_ += static_cast<std::uint32_t>(function->name.size());
    if (isWordChar(peek()) || peek() == '+') return false;  // #counter, #minimize, #maxint, #sum+
    use(function->feature, range(begin, pos_));
    skipSpace();
    if (peek() != '{') return false;
    ++pos_;
    skipSpace();
    ir::AggregateElement element;
    std::uint32_t element_begin = pos_;
    while (true) {
      ir::Term variable;
      if (!isUpper(peek()) || !term(variable, false)) return false;
      element.tuple.push_back(std::move(variable));
      skipSpace();
      if (peek() == ',') {
        ++pos_;
        skipSpace();
        continue;
      }
      if (peek() != ':' || peek(1) == '-') return false;  // ':-' is another token
      ++pos_;
      break;
    }
    skipSpace();
    ir::Literal condition;
    // TreeBuilder records the guard's features before the elements': an element without arithmetic
    // records none, so source order stays its order.
    if (!atom(condition.atom, false)) return false;
    condition.kind = ir::LiteralKind::Atom;
    condition.range = condition.atom.range;
    element.range = range(element_begin, condition.range.end - base_);
    element.condition.push_back(std::move(condition));
    skipSpace();
    if (peek() != '}') return false;
    ++pos_;
    skipSpace();
    ir::Guard guard;
    if (!comparisonOperator(guard.op)) return false;
    skipSpace();
    if (!isDigit(peek()) || !term(guard.term, false)) return false;
    out.kind = ir::LiteralKind::Aggregate;
    out.range = range(begin, guard.term.range.end - base_);
    out.aggregate.function = function->function;
    out.aggregate.elements.push_back(std::move(element));
    out.aggregate.right = std::move(guard);
    return true;
  }

  FeatureSet features_;
  std::vector<ir::FeatureUse> uses_;
};

}  // namespace

std::optional<ir::Statement> parseSimpleFact(std::string_view text, FileId file, std::uint32_t base) {
  return FactScanner(text, file, base).run();
}

std::optional<FastStatement> parseSimpleRule(std::string_view text, FileId file, std::uint32_t base) {
  return RuleReader(text, file, base).run();
}

}  // namespace humanav::frontend
