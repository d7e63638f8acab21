// TreeBuilder: statements, heads and the builder's support.
#include "frontend/TreeBuilder.h"

#include <fmt/format.h>

#include <charconv>
#include <limits>

#include "ir/Unpool.h"

namespace humanav::frontend {

BuiltStatement TreeBuilder::run(P::SingleStatementContext* tree, SourceRange statement_range) {
  statement_range_ = statement_range;
  BuiltStatement result;
  try {
    ir::Statement statement = buildStatement(tree->statement());
    statement.range = statement_range;
    statement.features = features_;
    if (argument_pools_.empty())
      result.statements.push_back(std::move(statement));
    else
      result.statements = expandArgumentPools(statement);
  } catch (const StatementDropped&) {
  }
  result.uses = std::move(uses_);
  return result;
}

SourceRange TreeBuilder::range(ParserRuleContext* ctx) const {
  if (!ctx || !ctx->start) return statement_range_;
  std::size_t start = ctx->start->getStartIndex();
  std::size_t stop =
      ctx->stop && ctx->stop->getTokenIndex() >= ctx->start->getTokenIndex() ? ctx->stop->getStopIndex() : start - 1;
  return p_.tokenRange(start, stop);
}

SourceRange TreeBuilder::range(TerminalNode* node) const {
  auto* token = node->getSymbol();
  return p_.tokenRange(token->getStartIndex(), token->getStopIndex());
}

SourceRange TreeBuilder::range(antlr4::Token* token) const {
  return p_.tokenRange(token->getStartIndex(), token->getStopIndex());
}

std::string_view TreeBuilder::sourceText(SourceRange r) const {
  std::size_t begin = r.begin - p_.base;
  std::size_t end = r.end - p_.base;
  if (begin > p_.text.size()) return {};
  return std::string_view(p_.text).substr(begin, end - begin);
}

void TreeBuilder::use(Feature feature, SourceRange where) {
  if (features_.has(feature)) return;
  features_.add(feature);
  uses_.push_back(FeatureUse{feature, where});
}

void TreeBuilder::drop(DiagId id, SourceRange where, std::string message, std::string note) {
  auto& d = diagnostics_.report(id, where, std::move(message));
  if (!note.empty()) d.note(std::move(note));
  throw StatementDropped{};
}

Diagnostic& TreeBuilder::report(DiagId id, SourceRange where, std::string message) {
  return diagnostics_.report(id, where, std::move(message));
}

ir::Term TreeBuilder::makeTerm(ir::TermKind kind, SourceRange r) {
  ir::Term t;
  t.kind = kind;
  t.range = r;
  return t;
}

ir::Statement TreeBuilder::make(ir::StatementKind kind, ir::StatementData data) {
  ir::Statement s;
  s.kind = kind;
  s.data = std::move(data);
  return s;
}

ir::Statement TreeBuilder::buildStatement(P::StatementContext* ctx) {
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

ir::Statement TreeBuilder::buildWeak(P::WeakStatementContext* c) {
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

ir::Statement TreeBuilder::buildQuery(P::QueryStatementContext* c) {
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

ir::Head TreeBuilder::buildHead(P::HeadContext* ctx) {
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

void TreeBuilder::buildDisjunction(P::DisjunctionContext* ctx, ir::Head& head) {
  for (auto* separator : ctx->disjunctionSeparator()) buildDisjunctionSeparator(separator);
  for (auto* literal : ctx->headLiteral()) head.disjuncts.push_back(buildHeadLiteral(literal));
}

void TreeBuilder::buildDisjunctionSeparator(P::DisjunctionSeparatorContext* ctx) {
  if (ctx->BAR())
    use(Feature::DisjunctionBar, range(ctx));
  else if (ctx->SEMICOLON())
    use(Feature::DisjunctionSemicolon, range(ctx));
  else if (ctx->COMMA())
    use(Feature::DisjunctionComma, range(ctx));
  else
    use(Feature::DisjunctionV, range(ctx));
}

ir::Literal TreeBuilder::buildHeadLiteral(P::HeadLiteralContext* ctx) {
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

std::optional<ir::Guard> TreeBuilder::buildLeftGuard(P::LeftGuardContext* ctx) {
  if (!ctx) return std::nullopt;
  ir::Guard guard;
  guard.term = buildTerm(ctx->term());
  guard.op = ctx->comparisonOperator() ? buildComparisonOperator(ctx->comparisonOperator()) : ir::CompareOp::Le;
  return guard;
}

std::optional<ir::Guard> TreeBuilder::buildRightGuard(P::RightGuardContext* ctx) {
  if (!ctx) return std::nullopt;
  ir::Guard guard;
  guard.term = buildTerm(ctx->term());
  guard.op = ctx->comparisonOperator() ? buildComparisonOperator(ctx->comparisonOperator()) : ir::CompareOp::Le;
  return guard;
}

void TreeBuilder::buildChoice(P::ChoiceContext* ctx, ir::Head& head) {
  use(Feature::ChoiceRule, range(ctx));
  head.left = buildLeftGuard(ctx->leftGuard());
  head.right = buildRightGuard(ctx->rightGuard());
  if (head.left || head.right) use(Feature::ChoiceBounds, range(ctx));
  if (ctx->choiceElements()) head.choices = buildChoiceElements(ctx->choiceElements());
}

std::vector<ir::ChoiceElement> TreeBuilder::buildChoiceElements(P::ChoiceElementsContext* ctx) {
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

ir::ChoiceElement TreeBuilder::buildChoiceElement(P::ChoiceElementContext* ctx) {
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

void TreeBuilder::buildHeadAggregate(P::HeadAggregateContext* ctx, ir::Head& head) {
  use(Feature::HeadAggregate, range(ctx));
  head.function = buildAggregateFunction(ctx->aggregateFunction());
  head.left = buildLeftGuard(ctx->leftGuard());
  head.right = buildRightGuard(ctx->rightGuard());
  if (auto* elements = ctx->headAggregateElements())
    for (auto* e : elements->headAggregateElement())
      head.head_aggregate_elements.push_back(buildHeadAggregateElement(e));
}

ir::HeadAggregateElement TreeBuilder::buildHeadAggregateElement(P::HeadAggregateElementContext* ctx) {
  ir::HeadAggregateElement element;
  element.range = range(ctx);
  if (ctx->terms()) element.tuple = buildTerms(ctx->terms());
  element.literal = buildLiteral(ctx->literal());
  if (ctx->conditionList()) element.condition = buildConditionList(ctx->conditionList());
  return element;
}

std::vector<ir::Statement> TreeBuilder::expandArgumentPools(const ir::Statement& statement) {
  auto marked = [&](const ir::Term& pool, bool whole_arguments) {
    if (whole_arguments)
      for (const SourceRange& r : argument_pools_)
        if (r.begin == pool.range.begin && r.end == pool.range.end) return ir::PoolExpansion::Arguments;
    return ir::PoolExpansion::Keep;
  };
  ir::UnpoolResult unpooled = ir::unpool(statement, marked);
  switch (unpooled.status) {
    case ir::UnpoolResult::Status::Ok: break;
    case ir::UnpoolResult::Status::TooLarge:
      drop(DiagId::LimitExceeded, statement_range_,
           fmt::format("the pools in this statement expand to more than {} rules", ir::kMaxUnpooledStatements),
           "split the statement into several ones");
    case ir::UnpoolResult::Status::Unsupported:
      drop(DiagId::UnsupportedConstruct, statement_range_,
           fmt::format("a pool over several arguments like 'p(1,2;3,4)' is not supported in a {}",
                       ir::statementKindName(statement.kind)),
           "write one statement per alternative");
  }
  return std::move(unpooled.statements);
}

}  // namespace humanav::frontend
