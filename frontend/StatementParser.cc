#include "frontend/StatementParser.h"

#include <fmt/format.h>

#include <charconv>
#include <limits>

#include "AspLexer.h"
#include "AspParser.h"
#include "antlr4-runtime.h"

namespace humanav::frontend {

using humanav_grammar::AspLexer;
using P = humanav_grammar::AspParser;

namespace {

// Thrown by the builder after it reported why a statement cannot be kept; never leaves this file.
struct StatementDropped {};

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

}  // namespace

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

StatementParser::StatementParser() : impl_(std::make_unique<Impl>()) {}
StatementParser::~StatementParser() = default;
const SyntaxProblem& StatementParser::problem() const { return impl_->problem; }
std::size_t StatementParser::llFallbacks() const { return impl_->ll_fallbacks; }
void StatementParser::setStringEscapes(bool enabled) { impl_->string_escapes = enabled; }
void StatementParser::setBufferEnd(std::uint32_t end) { impl_->buffer_end = end; }

bool StatementParser::parse(std::string_view text, FileId file, std::uint32_t base, bool non_ascii) {
  Impl& m = *impl_;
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

// ------------------------------------------------------------------------------------------------
// The typed builder: one method per grammar rule, parse tree -> ir::Statement.

namespace {

using antlr4::ParserRuleContext;
using antlr4::tree::TerminalNode;

class Builder {
 public:
  Builder(const StatementParser::Impl& parser, DiagnosticEngine& diagnostics) : p_(parser), diagnostics_(diagnostics) {}

  BuiltStatement run(P::SingleStatementContext* tree, SourceRange statement_range) {
    statement_range_ = statement_range;
    BuiltStatement result;
    try {
      ir::Statement statement = buildStatement(tree->statement());
      statement.range = statement_range;
      statement.features = features_;
      if (argument_pools_.empty())
        result.statements.push_back(std::move(statement));
      else
        result.statements = unpoolStatement(std::move(statement));
    } catch (const StatementDropped&) {
    }
    result.uses = std::move(uses_);
    return result;
  }

 private:
  // ---------------------------------------------------------------- support

  SourceRange range(ParserRuleContext* ctx) const {
    if (!ctx || !ctx->start) return statement_range_;
    std::size_t start = ctx->start->getStartIndex();
    std::size_t stop =
        ctx->stop && ctx->stop->getTokenIndex() >= ctx->start->getTokenIndex() ? ctx->stop->getStopIndex() : start - 1;
    return p_.tokenRange(start, stop);
  }
  SourceRange range(TerminalNode* node) const {
    auto* token = node->getSymbol();
    return p_.tokenRange(token->getStartIndex(), token->getStopIndex());
  }
  SourceRange range(antlr4::Token* token) const { return p_.tokenRange(token->getStartIndex(), token->getStopIndex()); }
  std::string_view sourceText(SourceRange r) const {
    std::size_t begin = r.begin - p_.base;
    std::size_t end = r.end - p_.base;
    if (begin > p_.text.size()) return {};
    return std::string_view(p_.text).substr(begin, end - begin);
  }

  void use(Feature feature, SourceRange where) {
    if (features_.has(feature)) return;
    features_.add(feature);
    uses_.push_back(FeatureUse{feature, where});
  }

  [[noreturn]] void drop(DiagId id, SourceRange where, std::string message, std::string note = {}) {
    auto& d = diagnostics_.report(id, where, std::move(message));
    if (!note.empty()) d.note(std::move(note));
    throw StatementDropped{};
  }
  Diagnostic& report(DiagId id, SourceRange where, std::string message) {
    return diagnostics_.report(id, where, std::move(message));
  }

  static ir::Term makeTerm(ir::TermKind kind, SourceRange r) {
    ir::Term t;
    t.kind = kind;
    t.range = r;
    return t;
  }

  // ---------------------------------------------------------------- statements

  ir::Statement make(ir::StatementKind kind, ir::StatementData data) {
    ir::Statement s;
    s.kind = kind;
    s.data = std::move(data);
    return s;
  }

  ir::Statement buildStatement(P::StatementContext* ctx) {
    if (auto* c = dynamic_cast<P::ConstraintStatementContext*>(ctx)) {
      ir::Rule rule;
      rule.head.kind = ir::HeadKind::None;
      rule.head.range = range(c->CONS());
      if (c->body()) rule.body = buildBody(c->body());
      return make(ir::StatementKind::Rule, std::move(rule));
    }
    if (auto* c = dynamic_cast<P::RuleStatementContext*>(ctx)) {
      ir::Rule rule;
      rule.head = buildHead(c->head());
      if (c->body()) rule.body = buildBody(c->body());
      return make(ir::StatementKind::Rule, std::move(rule));
    }
    if (auto* c = dynamic_cast<P::WeakStatementContext*>(ctx)) return buildWeak(c);
    if (auto* c = dynamic_cast<P::QueryStatementContext*>(ctx)) return buildQuery(c);
    if (auto* c = dynamic_cast<P::DirectiveStatementContext*>(ctx)) return buildDirective(c->directive());
    if (auto* c = dynamic_cast<P::PrologDeclarationContext*>(ctx)) {
      std::string word(c->identifier()->getText());
      auto& d = report(DiagId::PrologSyntax, statement_range_,
                       fmt::format("':- {} ...' is a Prolog declaration; ASP has no declarations", word));
      d.note("remove the statement (in clingo, '#defined p/n.' says that a predicate may have no rules)");
      d.fix(statement_range_, "");
      throw StatementDropped{};
    }
    drop(DiagId::SyntaxError, statement_range_, "unrecognised statement");
  }

  ir::Statement buildWeak(P::WeakStatementContext* c) {
    ir::WeakConstraint weak;
    if (c->body()) weak.body = buildBody(c->body());
    weak.weight = ir::Term::integer(1, range(c->WCONS()));
    auto* weight = c->weakWeight();
    if (!weight) {
      weak.dlv_style = true;  // DLV: `:~ b.` has weight 1 at level 1
      use(Feature::WeakColon, range(c->WCONS()));
    } else if (auto* at = dynamic_cast<P::WeightAtLevelContext*>(weight)) {
      use(Feature::WeakAt, range(at));
      weak.weight = buildTerm(at->term(0));
      if (at->term(1)) weak.level = buildTerm(at->term(1));
      if (at->terms()) {
        weak.terms = buildTerms(at->terms());
        use(Feature::WeakTerms, range(at->terms()));
      }
    } else if (auto* colon = dynamic_cast<P::WeightColonLevelContext*>(weight)) {
      use(Feature::WeakColon, range(colon));
      weak.dlv_style = true;
      // [W:L], [W:], [:L]
      ir::Term* slot = &weak.weight;
      for (auto* child : colon->children) {
        if (auto* term = dynamic_cast<P::TermContext*>(child)) {
          if (slot == &weak.weight)
            weak.weight = buildTerm(term);
          else
            weak.level = buildTerm(term);
        } else if (auto* node = dynamic_cast<TerminalNode*>(child);
                   node && node->getSymbol()->getType() == AspLexer::COLON) {
          slot = nullptr;
        }
      }
    }
    return make(ir::StatementKind::WeakConstraint, std::move(weak));
  }

  ir::Statement buildQuery(P::QueryStatementContext* c) {
    use(Feature::Query, range(c->QUERY()));
    std::vector<ir::Literal> body = buildBody(c->body());
    if (body.size() != 1 || body[0].kind != ir::LiteralKind::Atom || body[0].sign != ir::NafSign::None ||
        body[0].conditional)
      drop(DiagId::UnsupportedConstruct, range(c->body()),
           "a query must be a single positive atom like 'p(X)?'; conjunctive or negated queries are not supported",
           "add a rule 'q(X) :- a(X), not b(X).' and query 'q(X)?'");
    ir::Query query;
    query.atom = std::move(body[0].atom);
    return make(ir::StatementKind::Query, std::move(query));
  }

  // ---------------------------------------------------------------- heads

  ir::Head buildHead(P::HeadContext* ctx) {
    ir::Head head;
    head.range = range(ctx);
    if (auto* c = dynamic_cast<P::DisjunctiveHeadContext*>(ctx)) {
      head.kind = ir::HeadKind::Disjunction;
      buildDisjunction(c->disjunction(), head);
    } else if (auto* c = dynamic_cast<P::ChoiceHeadContext*>(ctx)) {
      head.kind = ir::HeadKind::Choice;
      buildChoice(c->choice(), head);
    } else if (auto* c = dynamic_cast<P::AggregateHeadContext*>(ctx)) {
      head.kind = ir::HeadKind::Aggregate;
      buildHeadAggregate(c->headAggregate(), head);
    }
    return head;
  }

  void buildDisjunction(P::DisjunctionContext* ctx, ir::Head& head) {
    for (auto* separator : ctx->disjunctionSeparator()) buildDisjunctionSeparator(separator);
    for (auto* literal : ctx->headLiteral()) head.disjuncts.push_back(buildHeadLiteral(literal));
  }

  void buildDisjunctionSeparator(P::DisjunctionSeparatorContext* ctx) {
    if (ctx->BAR())
      use(Feature::DisjunctionBar, range(ctx));
    else if (ctx->SEMICOLON())
      use(Feature::DisjunctionSemicolon, range(ctx));
    else
      use(Feature::DisjunctionV, range(ctx));
  }

  ir::Literal buildHeadLiteral(P::HeadLiteralContext* ctx) {
    if (ctx->existentials())
      drop(DiagId::UnsupportedConstruct, range(ctx->existentials()),
           "the DLV2 existential quantifier '\\E' is not supported",
           "write the rule without '\\E': introduce the value with a function term, e.g. father(f(X),X) :- person(X).");
    ir::Literal literal = buildLiteral(ctx->literal());
    if (dynamic_cast<P::PrologIsLiteralContext*>(ctx->literal())) throw StatementDropped{};  // reported
    if (ctx->naf()) {
      literal.sign = buildNaf(ctx->naf());  // clingo: `not a :- b.` and `not not a :- b.`
      literal.range = SourceRange::join(range(ctx->naf()), literal.range);
    }
    // clingo reads a comparison head `X < 3 :- p(X).` as the constraint `:- p(X), not X < 3.`;
    // the dialect check refuses it for the dialects without it. A DLV built-in is never a head.
    if (literal.kind == ir::LiteralKind::Comparison) use(Feature::ComparisonHead, range(ctx->literal()));
    if (literal.kind == ir::LiteralKind::Builtin)
      drop(DiagId::SyntaxError, range(ctx->literal()),
           "a DLV built-in like '#succ(X,Y)' or '+(X,Y,Z)' cannot be the head of a rule; expected an atom",
           "move the built-in into the body, after ':-'");
    if (ctx->COLON()) {
      literal.conditional = true;
      use(Feature::ConditionalHead, range(ctx));
      if (ctx->conditionList()) literal.condition = buildConditionList(ctx->conditionList());
      literal.range = range(ctx);
    }
    return literal;
  }

  std::optional<ir::Guard> buildLeftGuard(P::LeftGuardContext* ctx) {
    if (!ctx) return std::nullopt;
    ir::Guard guard;
    guard.term = buildTerm(ctx->term());
    guard.op = ctx->comparisonOperator() ? buildComparisonOperator(ctx->comparisonOperator()) : ir::CompareOp::Le;
    return guard;
  }
  std::optional<ir::Guard> buildRightGuard(P::RightGuardContext* ctx) {
    if (!ctx) return std::nullopt;
    ir::Guard guard;
    guard.term = buildTerm(ctx->term());
    guard.op = ctx->comparisonOperator() ? buildComparisonOperator(ctx->comparisonOperator()) : ir::CompareOp::Le;
    return guard;
  }

  void buildChoice(P::ChoiceContext* ctx, ir::Head& head) {
    use(Feature::ChoiceRule, range(ctx));
    head.left = buildLeftGuard(ctx->leftGuard());
    head.right = buildRightGuard(ctx->rightGuard());
    if (head.left || head.right) use(Feature::ChoiceBounds, range(ctx));
    if (ctx->choiceElements()) head.choices = buildChoiceElements(ctx->choiceElements());
  }

  std::vector<ir::ChoiceElement> buildChoiceElements(P::ChoiceElementsContext* ctx) {
    std::vector<ir::ChoiceElement> elements;
    if (auto* c = dynamic_cast<P::ChoiceElementsSemicolonContext*>(ctx)) {
      for (auto* e : c->choiceElement()) elements.push_back(buildChoiceElement(e));
    } else if (auto* c = dynamic_cast<P::ChoiceElementsCommaContext*>(ctx)) {
      auto& d = report(DiagId::Gringo3Syntax, range(c->COMMA(0)),
                       "elements of a choice are separated by ';' in clingo 5 and ASP-Core-2, not by ',' (gringo 3)");
      d.note("write {a; b} instead of {a, b}");
      for (auto* comma : c->COMMA()) d.fix(range(comma), ";");
      for (auto* e : c->choiceElement()) elements.push_back(buildChoiceElement(e));
    }
    return elements;
  }

  ir::ChoiceElement buildChoiceElement(P::ChoiceElementContext* ctx) {
    ir::ChoiceElement element;
    element.range = range(ctx);
    if (auto* comparison = ctx->choiceComparison()) {
      use(Feature::ComparisonHead, range(comparison));
      element.comparison = ir::Comparison{buildComparisonOperator(comparison->comparisonOperator()),
                                          buildTerm(comparison->term(0)), buildTerm(comparison->term(1))};
    } else {
      element.atom = buildClassicalAtom(ctx->classicalAtom());
    }
    if (ctx->COLON()) {
      use(Feature::ChoiceCondition, range(ctx));
      if (ctx->conditionList()) element.condition = buildConditionList(ctx->conditionList());
    }
    return element;
  }

  void buildHeadAggregate(P::HeadAggregateContext* ctx, ir::Head& head) {
    use(Feature::HeadAggregate, range(ctx));
    head.function = buildAggregateFunction(ctx->aggregateFunction());
    head.left = buildLeftGuard(ctx->leftGuard());
    head.right = buildRightGuard(ctx->rightGuard());
    if (auto* elements = ctx->headAggregateElements())
      for (auto* e : elements->headAggregateElement())
        head.head_aggregate_elements.push_back(buildHeadAggregateElement(e));
  }

  ir::HeadAggregateElement buildHeadAggregateElement(P::HeadAggregateElementContext* ctx) {
    ir::HeadAggregateElement element;
    element.range = range(ctx);
    if (ctx->terms()) element.tuple = buildTerms(ctx->terms());
    element.literal = buildLiteral(ctx->literal());
    if (ctx->conditionList()) element.condition = buildConditionList(ctx->conditionList());
    return element;
  }

  // ---------------------------------------------------------------- bodies

  std::vector<ir::Literal> buildBody(P::BodyContext* ctx) {
    for (auto* separator : ctx->bodySeparator())
      if (separator->SEMICOLON()) use(Feature::BodySemicolon, range(separator));
    std::vector<ir::Literal> body;
    for (auto* element : ctx->bodyElement()) body.push_back(buildBodyElement(element));
    return body;
  }

  ir::Literal buildBodyElement(P::BodyElementContext* ctx) {
    if (auto* c = dynamic_cast<P::CutBodyElementContext*>(ctx))
      drop(DiagId::PrologSyntax, range(c), "'!' is the Prolog cut; ASP has no cut (rules are not executed in order)",
           "remove the '!' and the ',' next to it; to exclude cases, add a constraint ':- ...' instead");
    if (auto* c = dynamic_cast<P::AggregateBodyElementContext*>(ctx)) {
      ir::Literal literal;
      literal.kind = ir::LiteralKind::Aggregate;
      literal.aggregate = buildAggregate(c->aggregate());
      literal.sign = c->naf() ? buildNaf(c->naf()) : ir::NafSign::None;
      literal.range = range(c);
      return literal;
    }
    auto* c = dynamic_cast<P::LiteralBodyElementContext*>(ctx);
    ir::Literal literal = buildLiteral(c->literal());
    if (c->naf()) {
      literal.sign = buildNaf(c->naf());
      literal.range = SourceRange::join(range(c->naf()), literal.range);
    }
    if (c->COLON()) {
      use(Feature::ConditionalBody, range(c));
      literal.conditional = true;
      if (c->conditionList()) literal.condition = buildConditionList(c->conditionList());
      literal.range = range(c);
    }
    return literal;
  }

  std::vector<ir::Literal> buildConditionList(P::ConditionListContext* ctx) {
    std::vector<ir::Literal> literals;
    for (auto* c : ctx->conditionLiteral()) literals.push_back(buildConditionLiteral(c));
    return literals;
  }

  ir::Literal buildConditionLiteral(P::ConditionLiteralContext* ctx) {
    ir::Literal literal = buildLiteral(ctx->literal());
    if (ctx->naf()) {
      literal.sign = buildNaf(ctx->naf());
      literal.range = range(ctx);
    }
    return literal;
  }

  ir::NafSign buildNaf(P::NafContext* ctx) {
    if (dynamic_cast<P::DoubleNegationContext*>(ctx)) {
      use(Feature::DoubleNegation, range(ctx));
      return ir::NafSign::NotNot;
    }
    if (auto* c = dynamic_cast<P::PrologNegationContext*>(ctx)) {
      SourceRange where = range(c);
      // "\+a" needs a space after "not"; "\+ a" already has one.
      std::size_t after = where.end - p_.base;
      bool space_follows = after < p_.text.size() && (p_.text[after] == ' ' || p_.text[after] == '\t');
      auto& d = report(DiagId::PrologSyntax, where, "'\\+' is Prolog negation; ASP writes default negation as 'not'");
      d.note("write 'not p(X)' instead of '\\+ p(X)'");
      d.fix(where, space_follows ? "not" : "not ");
      return ir::NafSign::Not;
    }
    return ir::NafSign::Not;
  }

  ir::Literal buildLiteral(P::LiteralContext* ctx) {
    ir::Literal literal;
    literal.range = range(ctx);
    if (auto* c = dynamic_cast<P::AtomLiteralContext*>(ctx)) {
      literal.kind = ir::LiteralKind::Atom;
      literal.atom = buildClassicalAtom(c->classicalAtom());
    } else if (auto* c = dynamic_cast<P::ComparisonLiteralContext*>(ctx)) {
      literal.kind = ir::LiteralKind::Comparison;
      literal.comparison.lhs = buildTerm(c->term(0));
      literal.comparison.op = buildComparisonOperator(c->comparisonOperator());
      literal.comparison.rhs = buildTerm(c->term(1));
    } else if (auto* c = dynamic_cast<P::PrologIsLiteralContext*>(ctx)) {
      SourceRange where = range(c->IS());
      auto& d = report(DiagId::PrologSyntax, where,
                       fmt::format("'is' is Prolog arithmetic; ASP compares with '=': write '{} = {}'",
                                   sourceText(range(c->term(0))), sourceText(range(c->term(1)))));
      d.note("in ASP, 'X = Y+1' binds X to the value of Y+1");
      d.fix(where, "=");
      literal.kind = ir::LiteralKind::Comparison;
      literal.comparison.lhs = buildTerm(c->term(0));
      literal.comparison.op = ir::CompareOp::Eq;
      literal.comparison.rhs = buildTerm(c->term(1));
    } else if (auto* c = dynamic_cast<P::PrefixComparisonLiteralContext*>(ctx)) {
      use(Feature::PrefixComparison, literal.range);  // DLV: `<(X,Y)` is `X < Y`
      literal.kind = ir::LiteralKind::Comparison;
      literal.comparison.op = buildComparisonOperator(c->comparisonOperator());
      literal.comparison.lhs = buildTerm(c->term(0));
      literal.comparison.rhs = buildTerm(c->term(1));
    } else if (auto* c = dynamic_cast<P::BuiltinLiteralContext*>(ctx)) {
      literal.kind = ir::LiteralKind::Builtin;
      literal.builtin = buildBuiltinAtom(c->builtinAtom());
    } else if (dynamic_cast<P::TrueLiteralContext*>(ctx)) {
      use(Feature::TrueFalse, literal.range);
      literal.kind = ir::LiteralKind::Boolean;
      literal.boolean = true;
    } else if (dynamic_cast<P::FalseLiteralContext*>(ctx)) {
      use(Feature::TrueFalse, literal.range);
      literal.kind = ir::LiteralKind::Boolean;
      literal.boolean = false;
    }
    return literal;
  }

  ir::Atom buildClassicalAtom(P::ClassicalAtomContext* ctx) {
    ir::Atom atom;
    atom.range = range(ctx);
    if (ctx->MINUS()) {
      atom.classical_negation = true;
      use(Feature::ClassicalNegation, atom.range);
    }
    atom.predicate = buildAtomName(ctx->atomName());
    if (ctx->LPAREN()) {
      if (ctx->argumentPool()) {
        in_atom_arguments_ = true;
        auto* pool = ctx->argumentPool();
        // Only the atom's own argument list may be a pool of argument lists.
        if (pool->terms().size() > 1)
          atom.args = buildArguments(pool, atom.range);
        else {
          in_atom_arguments_ = false;
          atom.args = buildTerms(pool->terms(0));
        }
        in_atom_arguments_ = false;
      } else
        drop(DiagId::SyntaxError, atom.range,
             fmt::format("'{}()' has empty parentheses; expected at least one argument", atom.predicate.str()),
             fmt::format("write '{}' for an atom without arguments", atom.predicate.str()));
    }
    return atom;
  }

  Symbol buildAtomName(P::AtomNameContext* ctx) {
    if (ctx->identifier()) return buildIdentifier(ctx->identifier());
    // DLV2: a variable or a string names a predicate; kept as written (quotes included).
    use(Feature::PredicateVariableOrString, range(ctx));
    return Symbol::intern(ctx->getText());
  }

  // The arguments of an atom or function term. `p(1;2)` pools one argument position; a pool of
  // several arguments (`p(1,2;3,4)`) has no per-position form in the IR.
  std::vector<ir::Term> buildArguments(P::ArgumentPoolContext* ctx, SourceRange owner) {
    auto alternatives = ctx->terms();
    if (alternatives.size() == 1) return buildTerms(alternatives[0]);
    use(Feature::Pool, range(ctx));
    ir::Term pool = makeTerm(ir::TermKind::Pool, range(ctx));
    bool several = false;
    for (auto* alternative : alternatives) several = several || alternative->term().size() != 1;
    for (auto* alternative : alternatives) {
      if (!several) {
        pool.args.push_back(buildTerm(alternative->term(0)));
        continue;
      }
      // Each alternative is a whole argument list; kept as a tuple until unpoolStatement().
      ir::Term tuple = makeTerm(ir::TermKind::Tuple, range(alternative));
      bool atom_level = in_atom_arguments_;
      in_atom_arguments_ = false;
      tuple.args = buildTerms(alternative);
      in_atom_arguments_ = atom_level;
      pool.args.push_back(std::move(tuple));
    }
    if (several) {
      if (!in_atom_arguments_)
        drop(DiagId::UnsupportedConstruct, owner,
             "a pool over several arguments of a function term like 'f(1,2;3,4)' is not supported",
             "write one term per alternative, or pool a single argument: f(1;3)");
      argument_pools_.push_back(pool.range);
    }
    return {std::move(pool)};
  }

  ir::Builtin buildBuiltinAtom(P::BuiltinAtomContext* ctx) {
    ir::Builtin builtin;
    auto* name = ctx->builtinName();
    SourceRange where = range(ctx);
    std::size_t min_arity = 3, max_arity = 3;
    switch (name->start->getType()) {
      case AspLexer::INT_BUILTIN:
        builtin.kind = ir::BuiltinKind::Int;
        min_arity = max_arity = 1;
        use(Feature::IntBuiltin, where);
        break;
      case AspLexer::SUCC:
        builtin.kind = ir::BuiltinKind::Succ;
        min_arity = max_arity = 2;
        use(Feature::SuccPrec, where);
        break;
      case AspLexer::PREC:
        builtin.kind = ir::BuiltinKind::Prec;
        min_arity = max_arity = 2;
        use(Feature::SuccPrec, where);
        break;
      case AspLexer::MOD_BUILTIN:
        builtin.kind = ir::BuiltinKind::Mod;
        use(Feature::ModBuiltin, where);
        break;
      case AspLexer::ABSDIFF:
        builtin.kind = ir::BuiltinKind::Absdiff;
        use(Feature::AbsdiffBuiltin, where);
        break;
      case AspLexer::RAND:
        builtin.kind = ir::BuiltinKind::Rand;
        min_arity = 1;
        use(Feature::RandBuiltin, where);
        break;
      case AspLexer::PLUS:
        builtin.kind = ir::BuiltinKind::Plus;
        use(Feature::ArithmeticPredicate, where);
        break;
      default:
        builtin.kind = ir::BuiltinKind::Times;
        use(Feature::ArithmeticPredicate, where);
        break;
    }
    builtin.args = buildTerms(ctx->terms());
    if (builtin.args.size() < min_arity || builtin.args.size() > max_arity)
      drop(DiagId::SyntaxError, where,
           fmt::format("'{}' takes {} argument{}, not {}", name->getText(), max_arity, max_arity == 1 ? "" : "s",
                       builtin.args.size()),
           "see the DLV manual: #int(X), #succ(X,Y), #prec(X,Y), #mod(X,Y,Z), #absdiff(X,Y,Z), +(X,Y,Z), *(X,Y,Z)");
    return builtin;
  }

  ir::CompareOp buildComparisonOperator(P::ComparisonOperatorContext* ctx) {
    SourceRange where = range(ctx);
    auto prolog = [&](std::string_view written, std::string_view replacement, ir::CompareOp op) {
      auto& d = report(DiagId::PrologSyntax, where,
                       fmt::format("'{}' is Prolog; ASP writes this comparison as '{}'", written, replacement));
      d.note(fmt::format("replace '{}' with '{}'", written, replacement));
      d.fix(where, std::string(replacement));
      return op;
    };
    switch (ctx->start->getType()) {
      case AspLexer::EQ: return ir::CompareOp::Eq;
      case AspLexer::EQ2: use(Feature::EqualsDouble, where); return ir::CompareOp::Eq;
      case AspLexer::NEQ_BANG: use(Feature::NotEqualsBang, where); return ir::CompareOp::Ne;
      case AspLexer::NEQ_DIAMOND: use(Feature::NotEqualsDiamond, where); return ir::CompareOp::Ne;
      case AspLexer::LT: return ir::CompareOp::Lt;
      case AspLexer::LE: return ir::CompareOp::Le;
      case AspLexer::GT: return ir::CompareOp::Gt;
      case AspLexer::GE: return ir::CompareOp::Ge;
      case AspLexer::PROLOG_LE: return prolog("=<", "<=", ir::CompareOp::Le);
      case AspLexer::PROLOG_NE: return prolog("\\=", "!=", ir::CompareOp::Ne);
      case AspLexer::PROLOG_ARITH_EQ: return prolog("=:=", "=", ir::CompareOp::Eq);
      default: return prolog("=\\=", "!=", ir::CompareOp::Ne);
    }
  }

  // ---------------------------------------------------------------- aggregates

  ir::AggregateFunction buildAggregateFunction(P::AggregateFunctionContext* ctx) {
    SourceRange where = range(ctx);
    switch (ctx->start->getType()) {
      case AspLexer::COUNT: use(Feature::AggregateCount, where); return ir::AggregateFunction::Count;
      case AspLexer::SUM: use(Feature::AggregateSum, where); return ir::AggregateFunction::Sum;
      case AspLexer::SUM_PLUS: use(Feature::AggregateSumPlus, where); return ir::AggregateFunction::SumPlus;
      case AspLexer::MIN: use(Feature::AggregateMin, where); return ir::AggregateFunction::Min;
      case AspLexer::MAX: use(Feature::AggregateMax, where); return ir::AggregateFunction::Max;
      case AspLexer::TIMES: use(Feature::AggregateTimes, where); return ir::AggregateFunction::Times;
      default:
        drop(DiagId::Gringo3Syntax, where,
             fmt::format("'{}' is a gringo 3 aggregate that clingo 5, DLV and ASP-Core-2 do not have", ctx->getText()),
             ctx->start->getType() == AspLexer::AVG
                 ? "compute the average from '#sum' and '#count': S = #sum{...}, N = #count{...}, A = S/N"
                 : "count with '#count{...}' and test the parity with '\\': N = #count{...}, N\\2 = 0");
    }
  }

  void aggregateGuards(ir::Aggregate& aggregate, SourceRange where) {
    if (aggregate.left && aggregate.right) use(Feature::AggregateTwoGuards, where);
    auto assignment = [](const std::optional<ir::Guard>& g) {
      return g && g->op == ir::CompareOp::Eq && g->term.kind == ir::TermKind::Variable;
    };
    if (assignment(aggregate.left) || assignment(aggregate.right)) use(Feature::AggregateAssignment, where);
  }

  ir::Aggregate buildAggregate(P::AggregateContext* ctx) {
    ir::Aggregate aggregate;
    SourceRange where = range(ctx);
    if (auto* c = dynamic_cast<P::FunctionAggregateContext*>(ctx)) {
      aggregate.function = buildAggregateFunction(c->aggregateFunction());
      aggregate.left = buildLeftGuard(c->leftGuard());
      aggregate.right = buildRightGuard(c->rightGuard());
      if (auto* elements = c->aggregateElements()) {
        for (auto* e : elements->aggregateElement()) aggregate.elements.push_back(buildAggregateElement(e));
        if (aggregate.elements.size() > 1) use(Feature::AggregateManyElements, range(elements));
      }
    } else if (auto* c = dynamic_cast<P::BareAggregateContext*>(ctx)) {
      // clingo: `{ a : c }` in a body counts the true elements.
      use(Feature::AggregateBareBraces, where);
      aggregate.function = ir::AggregateFunction::Count;
      aggregate.left = buildLeftGuard(c->leftGuard());
      aggregate.right = buildRightGuard(c->rightGuard());
      if (auto* elements = c->bareAggregateElements()) {
        auto commas = elements->COMMA();
        if (!commas.empty()) {
          auto& d = report(DiagId::Gringo3Syntax, range(commas[0]),
                           "elements of '{...}' are separated by ';' in clingo 5, not by ',' (gringo 3)");
          d.note("write {a; b} instead of {a, b}");
          for (auto* comma : commas) d.fix(range(comma), ";");
        }
        for (auto* e : elements->bareAggregateElement()) aggregate.elements.push_back(buildBareAggregateElement(e));
        if (aggregate.elements.size() > 1) use(Feature::AggregateManyElements, range(elements));
      }
    } else if (auto* c = dynamic_cast<P::Gringo3AggregateContext*>(ctx)) {
      reportGringo3Weighted(c->aggregateFunction()->getText(), c->gringo3Elements(),
                            SourceRange::join(range(c->aggregateFunction()), range(c->RBRACK())), "");
      throw StatementDropped{};
    }
    if (!aggregate.left && !aggregate.right)
      drop(DiagId::SyntaxError, where, "an aggregate in a body needs a comparison, e.g. '#count{...} > 0'",
           "compare the aggregate with a bound: 'N = #count{...}', '#count{...} >= 1', ...");
    aggregateGuards(aggregate, where);
    return aggregate;
  }

  // `{ l : c }` counts the literal l: the element's tuple is the atom as a term, its condition
  // the literal itself and then c (an atom and its negation are never both true, so the tuple
  // needs no sign).
  ir::AggregateElement buildBareAggregateElement(P::BareAggregateElementContext* ctx) {
    ir::AggregateElement element;
    element.range = range(ctx);
    ir::Atom atom = buildClassicalAtom(ctx->classicalAtom());
    ir::Term tuple = atom.args.empty() ? ir::Term::constant(atom.predicate, atom.range)
                                       : ir::Term::function(atom.predicate, atom.args, atom.range);
    if (!atom.args.empty()) use(Feature::FunctionTerm, atom.range);
    if (atom.classical_negation) tuple = ir::Term::unary(ir::UnaryOp::Minus, std::move(tuple), atom.range);
    element.tuple.push_back(std::move(tuple));
    ir::Literal literal;
    literal.kind = ir::LiteralKind::Atom;
    literal.atom = std::move(atom);
    literal.range = literal.atom.range;
    if (ctx->naf()) {
      literal.sign = buildNaf(ctx->naf());
      literal.range = SourceRange::join(range(ctx->naf()), literal.range);
    }
    element.condition.push_back(std::move(literal));
    if (ctx->conditionList())
      for (auto& extra : buildConditionList(ctx->conditionList())) element.condition.push_back(std::move(extra));
    return element;
  }

  // `#sum[a=2, b]` (gringo 3) -> `#sum{2,a : a; 1,b : b}`, offered as a fix-it when every element is
  // a plain atom (then the replacement is mechanical).
  void reportGringo3Weighted(std::string_view function, P::Gringo3ElementsContext* elements, SourceRange where,
                             std::string_view suffix) {
    std::string replacement = std::string(function) + "{";
    bool mechanical = true;
    bool weighted = function != "#count";
    SourceRange bracket = where;
    if (elements) {
      bool first = true;
      for (auto* e : elements->gringo3Element()) {
        std::string literal(sourceText(range(e->literal())));
        std::string weight = e->term() ? std::string(sourceText(range(e->term()))) : "1";
        if (e->naf() || !dynamic_cast<P::AtomLiteralContext*>(e->literal())) mechanical = false;
        replacement += first ? "" : "; ";
        replacement += weighted ? weight + "," + literal + " : " + literal : literal + " : " + literal;
        first = false;
      }
    }
    replacement += "}";
    replacement += suffix;
    auto& d = report(DiagId::Gringo3Syntax, where,
                     fmt::format("'{}[...]' is gringo 3 syntax; clingo 5 writes aggregates with braces: '{}'", function,
                                 mechanical ? replacement : std::string(function) + "{W,X : p(X,W)}"));
    d.note("in clingo 5 each element is 'terms : condition' and elements are separated by ';'");
    if (mechanical) d.fix(bracket, replacement);
  }

  ir::AggregateElement buildAggregateElement(P::AggregateElementContext* ctx) {
    ir::AggregateElement element;
    element.range = range(ctx);
    if (ctx->terms()) {
      element.tuple = buildTerms(ctx->terms());
      for (const auto& t : element.tuple)
        if (t.kind != ir::TermKind::Variable && t.kind != ir::TermKind::Anonymous) {
          use(Feature::AggregateNonVariableTerms, t.range);
          break;
        }
    }
    if (ctx->conditionList()) element.condition = buildConditionList(ctx->conditionList());
    return element;
  }

  // ---------------------------------------------------------------- terms

  std::vector<ir::Term> buildTerms(P::TermsContext* ctx) {
    std::vector<ir::Term> terms;
    for (auto* t : ctx->term()) terms.push_back(buildTerm(t));
    return terms;
  }

  ir::Term binary(ir::BinaryOp op, P::TermContext* lhs, P::TermContext* rhs, SourceRange where) {
    ir::Term l = buildTerm(lhs);
    ir::Term r = buildTerm(rhs);
    return ir::Term::binary(op, std::move(l), std::move(r), where);
  }

  ir::Term buildTerm(P::TermContext* ctx) {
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

  ir::Term buildPrimaryTerm(P::PrimaryTermContext* ctx) {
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

  ir::Term buildParenthesized(P::ParenthesizedTermContext* c, SourceRange where) {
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

  ir::Term buildNumber(P::NumberContext* ctx) {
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
    if (error != std::errc() || end != digits.data() + digits.size())
      drop(DiagId::LimitExceeded, where,
           fmt::format("the integer {} is too large; expected at most {}", text,
                       std::numeric_limits<std::int64_t>::max()),
           "use a smaller number (clingo computes with 32-bit integers)");
    return ir::Term::integer(value, where);
  }

  ir::Term buildString(TerminalNode* node) {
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

  Symbol buildIdentifier(P::IdentifierContext* ctx) {
    std::string name = ctx->getText();
    if (name.front() == '_' || name.front() == '\'' || name.find('\'') != std::string::npos)
      use(Feature::PrimedIdentifier, range(ctx));
    return Symbol::intern(name);
  }

  // ---------------------------------------------------------------- directives

  ir::SignatureDecl buildPredicateSignature(P::PredicateSignatureContext* ctx) {
    ir::SignatureDecl signature;
    signature.classical_negation = ctx->MINUS() != nullptr;
    signature.predicate = buildIdentifier(ctx->identifier());
    std::string arity = ctx->NUMBER()->getText();
    std::from_chars(arity.data(), arity.data() + arity.size(), signature.arity);
    return signature;
  }

  std::vector<ir::Literal> optionalBody(P::BodyContext* ctx) {
    return ctx ? buildBody(ctx) : std::vector<ir::Literal>{};
  }

  ir::Statement buildDirective(P::DirectiveContext* ctx) {
    SourceRange where = range(ctx);
    if (dynamic_cast<P::ShowAllDirectiveContext*>(ctx)) {
      use(Feature::ShowAll, where);
      return make(ir::StatementKind::Show, ir::Show{});
    }
    if (auto* c = dynamic_cast<P::ShowSignatureDirectiveContext*>(ctx)) {
      use(Feature::ShowSignature, where);
      auto signature = buildPredicateSignature(c->predicateSignature());
      ir::Show show;
      show.kind = ir::ShowKind::Signature;
      show.predicate = signature.predicate;
      show.arity = signature.arity;
      show.classical_negation = signature.classical_negation;
      return make(ir::StatementKind::Show, std::move(show));
    }
    if (auto* c = dynamic_cast<P::ShowTermDirectiveContext*>(ctx)) {
      use(Feature::ShowTerm, where);
      ir::Show show;
      show.kind = ir::ShowKind::Term;
      show.term = buildTerm(c->term());
      show.body = optionalBody(c->body());
      return make(ir::StatementKind::Show, std::move(show));
    }
    if (auto* c = dynamic_cast<P::ConstDirectiveContext*>(ctx)) {
      use(Feature::Const, where);
      ir::Const constant;
      constant.name = buildIdentifier(c->identifier(0));
      constant.value = buildTerm(c->term());
      if (c->identifier(1)) {
        std::string modifier = c->identifier(1)->getText();
        if (modifier == "default")
          constant.modifier = ir::ConstModifier::Default;
        else if (modifier == "override")
          constant.modifier = ir::ConstModifier::Override;
        else
          drop(DiagId::SyntaxError, range(c->identifier(1)),
               fmt::format("unknown #const modifier '{}'; expected 'default' or 'override'", modifier));
      }
      return make(ir::StatementKind::Const, std::move(constant));
    }
    if (auto* c = dynamic_cast<P::MaxintDirectiveContext*>(ctx)) {
      use(Feature::MaxInt, where);
      ir::MaxIntDecl decl;
      std::string text = c->NUMBER()->getText();
      auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), decl.value);
      if (error != std::errc())
        drop(DiagId::LimitExceeded, range(c->NUMBER()), fmt::format("#maxint {} is too large", text));
      return make(ir::StatementKind::MaxInt, decl);
    }
    if (auto* c = dynamic_cast<P::IncludeDirectiveContext*>(ctx)) {
      use(Feature::Include, where);
      ir::Include include;
      if (c->STRING())
        include.path = buildString(c->STRING()).name.str();
      else {
        include.path = c->identifier()->getText();
        include.system = true;
      }
      return make(ir::StatementKind::Include, std::move(include));
    }
    if (auto* c = dynamic_cast<P::ProgramDirectiveContext*>(ctx)) {
      use(Feature::ProgramDirective, where);
      ir::ProgramPart part;
      auto identifiers = c->identifier();
      part.name = buildIdentifier(identifiers[0]);
      for (std::size_t i = 1; i < identifiers.size(); ++i) part.params.push_back(buildIdentifier(identifiers[i]));
      return make(ir::StatementKind::Program, std::move(part));
    }
    if (auto* c = dynamic_cast<P::ExternalDirectiveContext*>(ctx)) {
      use(Feature::External, where);
      ir::ExternalDecl external;
      external.atom = buildClassicalAtom(c->classicalAtom());
      external.body = optionalBody(c->body());
      if (c->term()) external.value = buildTerm(c->term());
      return make(ir::StatementKind::External, std::move(external));
    }
    if (auto* c = dynamic_cast<P::OptimizeDirectiveContext*>(ctx)) {
      use(Feature::Minimize, where);
      ir::Optimize optimize;
      optimize.maximize = c->MAXIMIZE() != nullptr;
      if (auto* elements = c->optimizeElements())
        for (auto* e : elements->optimizeElement()) optimize.elements.push_back(buildOptimizeElement(e));
      return make(ir::StatementKind::Optimize, std::move(optimize));
    }
    if (auto* c = dynamic_cast<P::HeuristicDirectiveContext*>(ctx)) {
      use(Feature::Heuristic, where);
      ir::HeuristicDecl heuristic;
      heuristic.atom = buildClassicalAtom(c->classicalAtom());
      heuristic.body = optionalBody(c->body());
      auto terms = c->term();
      heuristic.weight = buildTerm(terms[0]);
      if (terms.size() == 3) heuristic.priority = buildTerm(terms[1]);
      heuristic.modifier = buildTerm(terms.back());
      return make(ir::StatementKind::Heuristic, std::move(heuristic));
    }
    if (auto* c = dynamic_cast<P::DefinedDirectiveContext*>(ctx)) {
      use(Feature::Defined, where);
      return make(ir::StatementKind::Defined, buildPredicateSignature(c->predicateSignature()));
    }
    if (auto* c = dynamic_cast<P::ProjectSignatureDirectiveContext*>(ctx)) {
      use(Feature::Project, where);
      return make(ir::StatementKind::ProjectSignature, buildPredicateSignature(c->predicateSignature()));
    }
    if (auto* c = dynamic_cast<P::ProjectAtomDirectiveContext*>(ctx)) {
      use(Feature::Project, where);
      ir::ProjectAtom project;
      project.atom = buildClassicalAtom(c->classicalAtom());
      project.body = optionalBody(c->body());
      return make(ir::StatementKind::ProjectAtom, std::move(project));
    }
    if (auto* c = dynamic_cast<P::EdgeDirectiveContext*>(ctx)) {
      use(Feature::Edge, where);
      ir::EdgeDecl edge;
      for (auto* pair : c->edgePair()) edge.edges.emplace_back(buildTerm(pair->term(0)), buildTerm(pair->term(1)));
      edge.body = optionalBody(c->body());
      return make(ir::StatementKind::Edge, std::move(edge));
    }
    if (auto* c = dynamic_cast<P::Gringo3OptimizeDirectiveContext*>(ctx)) {
      std::string function = c->MAXIMIZE() ? "#maximize" : "#minimize";
      reportGringo3Weighted(function, c->gringo3Elements(), SourceRange{where.file, where.begin, where.end - 1}, "");
      throw StatementDropped{};
    }
    if (auto* c = dynamic_cast<P::Gringo3DirectiveContext*>(ctx)) {
      SourceRange keyword = range(c->start);
      switch (c->start->getType()) {
        case AspLexer::HIDE: {
          bool hide_all = c->children.size() == 2;  // "#hide" "."
          auto& d = report(DiagId::Gringo3Syntax, keyword,
                           "'#hide' was removed in clingo 4; say what to show instead with '#show p/n.'");
          d.note(hide_all ? "'#show.' alone hides every atom" : "list the predicates to keep: #show p/2.");
          if (hide_all) d.fix(keyword, "#show");
          throw StatementDropped{};
        }
        case AspLexer::DOMAIN:
          drop(DiagId::Gringo3Syntax, keyword, "'#domain' declarations were removed in clingo 4",
               "add the domain atom to the body of every rule that uses the variable, e.g. p(X) :- d(X), ...");
        default:
          drop(DiagId::Gringo3Syntax, keyword, "'#compute' was removed in clingo 4",
               "choose the number of answer sets on the command line (humanav solve -n N) and write the "
               "statement's literals as constraints");
      }
    }
    if (auto* c = dynamic_cast<P::TheoryDirectiveContext*>(ctx))
      drop(DiagId::TheoryUnsupported, range(c->start), "'#theory' definitions are not supported by humanav",
           "theory atoms need a clingo theory solver; express the constraint in plain ASP");
    auto* c = dynamic_cast<P::UnknownDirectiveContext*>(ctx);
    std::string name = c->HASH_WORD()->getText();
    SourceRange keyword = range(c->HASH_WORD());
    static const char* const kDataSources[] = {
        "#import_sql", "#export_sql", "#import_local_sparql", "#import_remote_sparql",
        "#import",     "#export",     "#propagator"};
    for (const char* source : kDataSources)
      if (name == source)
        drop(DiagId::UnsupportedConstruct, keyword,
             fmt::format("'{}' (a DLV/DLV2 external data source) is not supported", name),
             "load the data as facts instead");
    if (name == "#end") drop(DiagId::SyntaxError, keyword, "'#end.' without a '#script' block before it", "remove it");
    drop(DiagId::SyntaxError, keyword, fmt::format("unknown directive '{}'", name),
         "expected one of #show, #const, #include, #program, #external, #minimize, #maximize, #heuristic, "
         "#defined, #project, #edge, #maxint, or an aggregate (#count, #sum, #min, #max)");
  }

  ir::Optimize::Element buildOptimizeElement(P::OptimizeElementContext* ctx) {
    ir::Optimize::Element element;
    element.range = range(ctx);
    auto terms = ctx->term();
    element.weight = buildTerm(terms[0]);
    if (terms.size() > 1) element.level = buildTerm(terms[1]);
    if (ctx->terms()) element.terms = buildTerms(ctx->terms());
    if (ctx->conditionList()) element.condition = buildConditionList(ctx->conditionList());
    return element;
  }

  // ---------------------------------------------------------------- pools of argument lists
  // clingo reads `p(1,2;3,4)` as "p(1,2) or p(3,4)" wherever the atom stands: a rule with it in its
  // head or body is two rules, a choice or aggregate element with it is two elements. The IR pools
  // single argument positions only, so these pools are expanded here, exactly as gringo does.

  static constexpr std::size_t kMaxUnpooled = 4096;

  bool isArgumentPool(const ir::Atom& atom) const {
    if (atom.args.size() != 1 || atom.args[0].kind != ir::TermKind::Pool) return false;
    for (const auto& r : argument_pools_)
      if (r.begin == atom.args[0].range.begin && r.end == atom.args[0].range.end) return true;
    return false;
  }

  std::vector<ir::Atom> unpoolAtom(const ir::Atom& atom) const {
    if (!isArgumentPool(atom)) return {atom};
    std::vector<ir::Atom> atoms;
    for (const auto& alternative : atom.args[0].args) {
      ir::Atom copy = atom;
      copy.args = alternative.kind == ir::TermKind::Tuple ? alternative.args : std::vector<ir::Term>{alternative};
      atoms.push_back(std::move(copy));
    }
    return atoms;
  }

  // Alternatives of one literal; conditions and aggregate elements are expanded in place.
  std::vector<ir::Literal> unpoolLiteral(const ir::Literal& literal) {
    ir::Literal base = literal;
    if (literal.conditional) {
      std::vector<ir::Literal> result;
      for (auto& condition : unpoolConjunction(literal.condition))
        for (const auto& head : unpoolLiteral(withoutCondition(literal))) {
          ir::Literal copy = head;
          copy.conditional = true;
          copy.condition = condition;
          result.push_back(std::move(copy));
        }
      return result;
    }
    if (literal.kind == ir::LiteralKind::Aggregate) {
      base.aggregate.elements.clear();
      for (const auto& element : literal.aggregate.elements)
        for (auto& condition : unpoolConjunction(element.condition)) {
          ir::AggregateElement copy = element;
          copy.condition = std::move(condition);
          base.aggregate.elements.push_back(std::move(copy));
        }
      return {base};
    }
    if (literal.kind != ir::LiteralKind::Atom) return {literal};
    std::vector<ir::Literal> result;
    for (auto& atom : unpoolAtom(literal.atom)) {
      ir::Literal copy = literal;
      copy.atom = std::move(atom);
      result.push_back(std::move(copy));
    }
    return result;
  }
  static ir::Literal withoutCondition(ir::Literal literal) {
    literal.conditional = false;
    literal.condition.clear();
    return literal;
  }

  // Every combination of the alternatives of a conjunction's literals.
  std::vector<std::vector<ir::Literal>> unpoolConjunction(const std::vector<ir::Literal>& literals) {
    std::vector<std::vector<ir::Literal>> result{{}};
    for (const auto& literal : literals) {
      auto alternatives = unpoolLiteral(literal);
      // A conditional literal's alternatives are all kept: they form a conjunction, not a choice.
      if (literal.conditional || alternatives.size() == 1) {
        for (auto& conjunction : result)
          for (const auto& alternative : alternatives) conjunction.push_back(alternative);
        continue;
      }
      std::vector<std::vector<ir::Literal>> next;
      for (const auto& conjunction : result)
        for (const auto& alternative : alternatives) {
          next.push_back(conjunction);
          next.back().push_back(alternative);
        }
      result = std::move(next);
      if (result.size() > kMaxUnpooled)
        drop(DiagId::LimitExceeded, statement_range_,
             fmt::format("the pools in this statement expand to more than {} rules", kMaxUnpooled),
             "split the statement into several ones");
    }
    return result;
  }

  std::vector<ir::Statement> unpoolStatement(ir::Statement statement) {
    if (statement.kind == ir::StatementKind::WeakConstraint) {
      std::vector<ir::Statement> result;
      for (auto& body : unpoolConjunction(statement.as<ir::WeakConstraint>().body)) {
        ir::Statement copy = statement;
        copy.as<ir::WeakConstraint>().body = std::move(body);
        result.push_back(std::move(copy));
      }
      return result;
    }
    if (statement.kind != ir::StatementKind::Rule)
      drop(DiagId::UnsupportedConstruct, statement_range_,
           fmt::format("a pool over several arguments like 'p(1,2;3,4)' is not supported in a {}",
                       ir::statementKindName(statement.kind)),
           "write one statement per alternative");
    const auto& rule = statement.as<ir::Rule>();
    // Head alternatives: each disjunct (a normal head: one rule per alternative); choice elements.
    std::vector<ir::Head> heads;
    if (rule.head.kind == ir::HeadKind::Disjunction) {
      std::vector<std::vector<ir::Literal>> disjunctions{{}};
      for (const auto& disjunct : rule.head.disjuncts) {
        auto alternatives = unpoolLiteral(disjunct);
        std::vector<std::vector<ir::Literal>> next;
        for (const auto& d : disjunctions)
          for (const auto& alternative : alternatives) {
            next.push_back(d);
            next.back().push_back(alternative);
          }
        disjunctions = std::move(next);
      }
      for (auto& d : disjunctions) {
        ir::Head head = rule.head;
        head.disjuncts = std::move(d);
        heads.push_back(std::move(head));
      }
    } else if (rule.head.kind == ir::HeadKind::Choice) {
      ir::Head head = rule.head;
      head.choices.clear();
      for (const auto& element : rule.head.choices)
        for (auto& atom : unpoolAtom(element.atom))
          for (auto& condition : unpoolConjunction(element.condition)) {
            ir::ChoiceElement copy = element;
            copy.atom = atom;
            copy.condition = std::move(condition);
            head.choices.push_back(std::move(copy));
          }
      heads.push_back(std::move(head));
    } else if (rule.head.kind == ir::HeadKind::Aggregate) {
      ir::Head head = rule.head;
      head.head_aggregate_elements.clear();
      for (const auto& element : rule.head.head_aggregate_elements)
        for (auto& literal : unpoolLiteral(element.literal))
          for (auto& condition : unpoolConjunction(element.condition)) {
            ir::HeadAggregateElement copy = element;
            copy.literal = literal;
            copy.condition = std::move(condition);
            head.head_aggregate_elements.push_back(std::move(copy));
          }
      heads.push_back(std::move(head));
    } else {
      heads.push_back(rule.head);
    }
    std::vector<ir::Statement> result;
    for (auto& body : unpoolConjunction(rule.body))
      for (const auto& head : heads) {
        ir::Statement copy = statement;
        copy.as<ir::Rule>().head = head;
        copy.as<ir::Rule>().body = body;
        result.push_back(std::move(copy));
        if (result.size() > kMaxUnpooled)
          drop(DiagId::LimitExceeded, statement_range_,
               fmt::format("the pools in this statement expand to more than {} rules", kMaxUnpooled),
               "split the statement into several ones");
      }
    return result;
  }

  const StatementParser::Impl& p_;
  DiagnosticEngine& diagnostics_;
  bool in_atom_arguments_ = false;
  std::vector<SourceRange> argument_pools_;
  SourceRange statement_range_;
  FeatureSet features_;
  std::vector<FeatureUse> uses_;
};

}  // namespace

BuiltStatement StatementParser::build(SourceRange statement_range, DiagnosticEngine& diagnostics) {
  if (!impl_->tree) return {};
  Builder builder(*impl_, diagnostics);
  return builder.run(impl_->tree, statement_range);
}

}  // namespace humanav::frontend
