// TreeBuilder: terms.
#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>

#include "frontend/TreeBuilder.h"

namespace humanav::frontend {

std::vector<ir::Term> TreeBuilder::buildTerms(P::TermsContext* ctx) {
  std::vector<ir::Term> terms;
  for (auto* t : ctx->term()) terms.push_back(buildTerm(t));
  return terms;
}

ir::Term TreeBuilder::binary(ir::BinaryOp op, P::TermContext* lhs, P::TermContext* rhs, SourceRange where) {
  ir::Term l = buildTerm(lhs);
  ir::Term r = buildTerm(rhs);
  return ir::Term::binary(op, std::move(l), std::move(r), where);
}

ir::Term TreeBuilder::buildTerm(P::TermContext* ctx) {
  SourceRange where = range(ctx);
  if (auto* c = dynamic_cast<P::SimpleTermContext*>(ctx)) return buildPrimaryTerm(c->primaryTerm());
  if (auto* c = dynamic_cast<P::UnaryMinusTermContext*>(ctx)) {
    use(Feature::NegativeInteger, where);
    ir::Term operand = buildTerm(c->term());
    // `-3` is the integer -3, as clingo reads it.
    if (operand.kind == ir::TermKind::Integer && operand.value != std::numeric_limits<std::int64_t>::min())
      return ir::Term::integer(-operand.value, where);
    return ir::Term::unary(ir::UnaryOp::Minus, std::move(operand), where);
  }
  if (auto* c = dynamic_cast<P::BitNotTermContext*>(ctx)) {
    use(Feature::Bitwise, where);
    return ir::Term::unary(ir::UnaryOp::BitNot, buildTerm(c->term()), where);
  }
  if (auto* c = dynamic_cast<P::PowerTermContext*>(ctx)) {
    use(Feature::Power, where);
    return binary(ir::BinaryOp::Pow, c->term(0), c->term(1), where);
  }
  if (auto* c = dynamic_cast<P::MultiplicativeTermContext*>(ctx)) {
    ir::BinaryOp op = c->STAR() ? ir::BinaryOp::Mul : c->SLASH() ? ir::BinaryOp::Div : ir::BinaryOp::Mod;
    use(op == ir::BinaryOp::Mod ? Feature::ModuloInfix : Feature::ArithmeticInfix, where);
    return binary(op, c->term(0), c->term(1), where);
  }
  if (auto* c = dynamic_cast<P::AdditiveTermContext*>(ctx)) {
    use(Feature::ArithmeticInfix, where);
    return binary(c->PLUS() ? ir::BinaryOp::Add : ir::BinaryOp::Sub, c->term(0), c->term(1), where);
  }
  if (auto* c = dynamic_cast<P::BitAndTermContext*>(ctx)) {
    use(Feature::Bitwise, where);
    return binary(ir::BinaryOp::BitAnd, c->term(0), c->term(1), where);
  }
  if (auto* c = dynamic_cast<P::BitXorTermContext*>(ctx)) {
    use(Feature::Bitwise, where);
    return binary(ir::BinaryOp::BitXor, c->term(0), c->term(1), where);
  }
  if (auto* c = dynamic_cast<P::BitOrTermContext*>(ctx)) {
    use(Feature::Bitwise, where);
    return binary(ir::BinaryOp::BitOr, c->term(0), c->term(1), where);
  }
  auto* c = dynamic_cast<P::IntervalTermContext*>(ctx);
  use(Feature::Interval, where);
  ir::Term lo = buildTerm(c->term(0));
  ir::Term hi = buildTerm(c->term(1));
  if (lo.kind != ir::TermKind::Integer || hi.kind != ir::TermKind::Integer) use(Feature::IntervalSymbolic, where);
  return ir::Term::interval(std::move(lo), std::move(hi), where);
}

ir::Term TreeBuilder::buildPrimaryTerm(P::PrimaryTermContext* ctx) {
  SourceRange where = range(ctx);
  if (auto* c = dynamic_cast<P::NumberTermContext*>(ctx)) return buildNumber(c->number());
  if (auto* c = dynamic_cast<P::StringTermContext*>(ctx)) return buildString(c->STRING());
  if (auto* c = dynamic_cast<P::VariableTermContext*>(ctx)) {
    std::string name = c->VARIABLE()->getText();
    if (name.front() == '_' || name.find('\'') != std::string::npos) use(Feature::PrimedIdentifier, where);
    return ir::Term::variable(Symbol::intern(name), where);
  }
  if (dynamic_cast<P::AnonymousTermContext*>(ctx)) return ir::Term::anonymous(where);
  if (dynamic_cast<P::InfimumTermContext*>(ctx)) {
    use(Feature::InfSup, where);
    return makeTerm(ir::TermKind::Infimum, where);
  }
  if (dynamic_cast<P::SupremumTermContext*>(ctx)) {
    use(Feature::InfSup, where);
    return makeTerm(ir::TermKind::Supremum, where);
  }
  if (dynamic_cast<P::MaxintTermContext*>(ctx)) {
    use(Feature::MaxInt, where);
    return makeTerm(ir::TermKind::MaxInt, where);
  }
  if (auto* c = dynamic_cast<P::FunctionTermContext*>(ctx)) {
    Symbol name = buildIdentifier(c->identifier());
    if (!c->LPAREN()) return ir::Term::constant(name, where);
    use(Feature::FunctionTerm, where);
    if (!c->argumentPool())
      drop(DiagId::SyntaxError, where, fmt::format("'{}()' has empty parentheses; expected an argument", name.str()),
           fmt::format("write '{}' for a constant", name.str()));
    return ir::Term::function(name, buildArguments(c->argumentPool(), where), where);
  }
  if (auto* c = dynamic_cast<P::Dlv2FunctionTermContext*>(ctx)) {
    use(Feature::PredicateVariableOrString, where);
    use(Feature::FunctionTerm, where);
    Symbol name = Symbol::intern(c->children[0]->getText());
    if (!c->argumentPool())
      drop(DiagId::SyntaxError, where, fmt::format("'{}()' has empty parentheses; expected an argument", name.str()));
    return ir::Term::function(name, buildArguments(c->argumentPool(), where), where);
  }
  if (auto* c = dynamic_cast<P::ExternalTermContext*>(ctx)) {
    use(Feature::ExternalFunction, where);
    ir::Term t = makeTerm(ir::TermKind::External, where);
    t.name = buildIdentifier(c->identifier());
    if (c->argumentPool()) t.args = buildArguments(c->argumentPool(), where);
    return t;
  }
  if (auto* c = dynamic_cast<P::ParenthesizedTermContext*>(ctx)) return buildParenthesized(c, where);
  if (auto* c = dynamic_cast<P::AbsoluteTermContext*>(ctx)) {
    use(Feature::AbsoluteValue, where);
    return ir::Term::unary(ir::UnaryOp::Absolute, buildTerm(c->term()), where);
  }
  auto* list = dynamic_cast<P::ListTermContext*>(ctx);
  (void)list;
  drop(DiagId::PrologSyntax, where,
       "lists like '[H|T]' are Prolog (and DLV2) syntax that clingo, ASP-Core-2 and humanav do not support",
       "write a function term instead, e.g. cons(H,T) and nil, or one fact per element");
}

ir::Term TreeBuilder::buildParenthesized(P::ParenthesizedTermContext* c, SourceRange where) {
  auto* pool = c->argumentPool();
  if (!pool) {
    use(Feature::Tuple, where);
    return makeTerm(ir::TermKind::Tuple, where);  // ()
  }
  auto alternatives = pool->terms();
  auto tuple = [&](P::TermsContext* terms, bool force) {
    std::vector<ir::Term> items = buildTerms(terms);
    if (items.size() == 1 && !force) return std::move(items[0]);  // (t) is just t
    use(Feature::Tuple, where);
    ir::Term t = makeTerm(ir::TermKind::Tuple, range(terms));
    t.args = std::move(items);
    return t;
  };
  if (alternatives.size() == 1) {
    ir::Term t = tuple(alternatives[0], c->COMMA() != nullptr);  // (a,) is a 1-tuple
    if (t.kind == ir::TermKind::Tuple) t.range = where;
    return t;
  }
  use(Feature::Pool, where);
  ir::Term result = makeTerm(ir::TermKind::Pool, where);
  for (auto* alternative : alternatives) result.args.push_back(tuple(alternative, false));
  return result;
}

ir::Term TreeBuilder::buildNumber(P::NumberContext* ctx) {
  SourceRange where = range(ctx);
  std::string text = ctx->getText();
  int radix = 10;
  std::string_view digits = text;
  switch (ctx->start->getType()) {
    case AspLexer::HEX_NUMBER:
      radix = 16;
      digits.remove_prefix(2);
      break;
    case AspLexer::OCT_NUMBER:
      radix = 8;
      digits.remove_prefix(2);
      break;
    case AspLexer::BIN_NUMBER:
      radix = 2;
      digits.remove_prefix(2);
      break;
    default: break;
  }
  if (radix != 10) use(Feature::NonDecimalNumber, where);
  std::int64_t value = 0;
  auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value, radix);
  if (error != std::errc() || end != digits.data() + digits.size()) {
    // Beyond 64 bits, and so beyond clingo's 32: the same mistake as 2147483648, said the same way
    // (clingo 5.4.1 keeps the low 32 bits: 9223372036854775808 is read as 0).
    std::uint32_t wrapped = 0;
    for (char digit : digits) {
      int d = std::isdigit(static_cast<unsigned char>(digit)) ? digit - '0' : (std::tolower(digit) - 'a' + 10);
      wrapped = wrapped * static_cast<std::uint32_t>(radix) + static_cast<std::uint32_t>(d);
    }
    drop(DiagId::IntegerOutOfRange, where,
         fmt::format("the integer {} is outside clingo's 32-bit integers [{}, {}]", text,
                     std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()),
         fmt::format("clingo would silently read it as {}; use a number inside the range",
                     static_cast<std::int32_t>(wrapped)));
  }
  return ir::Term::integer(value, where);
}

ir::Term TreeBuilder::buildString(TerminalNode* node) {
  SourceRange where = range(node);
  std::string raw = node->getText();
  std::string_view inner = std::string_view(raw).substr(1, raw.size() - 2);
  std::string value;
  value.reserve(inner.size());
  for (std::size_t i = 0; i < inner.size(); ++i) {
    if (inner[i] == '\\' && i + 1 < inner.size() && p_.string_escapes) {
      use(Feature::StringEscape, where);
      char next = inner[++i];
      value += next == 'n' ? '\n' : next == 't' ? '\t' : next;
      continue;
    }
    value += inner[i];
  }
  return ir::Term::string(Symbol::intern(value), where);
}

Symbol TreeBuilder::buildIdentifier(P::IdentifierContext* ctx) {
  std::string name = ctx->getText();
  if (name.front() == '_' || name.front() == '\'' || name.find('\'') != std::string::npos)
    use(Feature::PrimedIdentifier, range(ctx));
  return Symbol::intern(name);
}

}  // namespace humanav::frontend
