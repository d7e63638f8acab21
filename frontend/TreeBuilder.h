// The typed builder: one method per grammar rule, ANTLR parse tree -> ir::Statement (internal to
// frontend/: it names ANTLR types). Its methods are defined by grammar area: TreeBuilder.cc
// (statements and heads), TreeBuilderBodies.cc (literals and aggregates), TreeBuilderTerms.cc,
// TreeBuilderDirectives.cc.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/StatementParserImpl.h"

namespace humanav::frontend {

using antlr4::ParserRuleContext;
using antlr4::tree::TerminalNode;

class TreeBuilder {
 public:
  TreeBuilder(const StatementParser::Impl& parser, DiagnosticEngine& diagnostics)
      : p_(parser), diagnostics_(diagnostics) {}
  BuiltStatement run(P::SingleStatementContext* tree, SourceRange statement_range);

 private:
  // ---------------------------------------------------------------- support
  SourceRange range(ParserRuleContext* ctx) const;
  SourceRange range(TerminalNode* node) const;
  SourceRange range(antlr4::Token* token) const;
  std::string_view sourceText(SourceRange r) const;
  void use(Feature feature, SourceRange where);
  [[noreturn]] void drop(DiagId id, SourceRange where, std::string message, std::string note = {});
  Diagnostic& report(DiagId id, SourceRange where, std::string message);
  static ir::Term makeTerm(ir::TermKind kind, SourceRange r);

  // ---------------------------------------------------------------- statements
  ir::Statement make(ir::StatementKind kind, ir::StatementData data);
  ir::Statement buildStatement(P::StatementContext* ctx);
  ir::Statement buildWeak(P::WeakStatementContext* c);
  ir::Statement buildQuery(P::QueryStatementContext* c);

  // ---------------------------------------------------------------- heads
  ir::Head buildHead(P::HeadContext* ctx);
  void buildDisjunction(P::DisjunctionContext* ctx, ir::Head& head);
  void buildDisjunctionSeparator(P::DisjunctionSeparatorContext* ctx);
  ir::Literal buildHeadLiteral(P::HeadLiteralContext* ctx);
  std::optional<ir::Guard> buildLeftGuard(P::LeftGuardContext* ctx);
  std::optional<ir::Guard> buildRightGuard(P::RightGuardContext* ctx);
  void buildChoice(P::ChoiceContext* ctx, ir::Head& head);
  std::vector<ir::ChoiceElement> buildChoiceElements(P::ChoiceElementsContext* ctx);
  ir::ChoiceElement buildChoiceElement(P::ChoiceElementContext* ctx);
  void buildHeadAggregate(P::HeadAggregateContext* ctx, ir::Head& head);
  ir::HeadAggregateElement buildHeadAggregateElement(P::HeadAggregateElementContext* ctx);

  // ---------------------------------------------------------------- bodies
  std::vector<ir::Literal> buildBody(P::BodyContext* ctx);
  ir::Literal buildBodyElement(P::BodyElementContext* ctx);
  std::vector<ir::Literal> buildConditionList(P::ConditionListContext* ctx);
  ir::Literal buildConditionLiteral(P::ConditionLiteralContext* ctx);
  ir::NafSign buildNaf(P::NafContext* ctx);
  ir::Literal buildLiteral(P::LiteralContext* ctx);
  ir::Atom buildClassicalAtom(P::ClassicalAtomContext* ctx);
  Symbol buildAtomName(P::AtomNameContext* ctx);
  std::vector<ir::Term> buildArguments(P::ArgumentPoolContext* ctx, SourceRange owner);
  ir::Builtin buildBuiltinAtom(P::BuiltinAtomContext* ctx);
  ir::CompareOp buildComparisonOperator(P::ComparisonOperatorContext* ctx);

  // ---------------------------------------------------------------- aggregates
  ir::AggregateFunction buildAggregateFunction(P::AggregateFunctionContext* ctx);
  void aggregateGuards(ir::Aggregate& aggregate, SourceRange where);
  ir::Aggregate buildAggregate(P::AggregateContext* ctx);
  ir::AggregateElement buildBareAggregateElement(P::BareAggregateElementContext* ctx);
  void reportGringo3Weighted(std::string_view function, P::Gringo3ElementsContext* elements, SourceRange where,
                             std::string_view suffix);
  ir::AggregateElement buildAggregateElement(P::AggregateElementContext* ctx);

  // ---------------------------------------------------------------- terms
  std::vector<ir::Term> buildTerms(P::TermsContext* ctx);
  ir::Term binary(ir::BinaryOp op, P::TermContext* lhs, P::TermContext* rhs, SourceRange where);
  ir::Term buildTerm(P::TermContext* ctx);
  ir::Term buildPrimaryTerm(P::PrimaryTermContext* ctx);
  ir::Term buildParenthesized(P::ParenthesizedTermContext* c, SourceRange where);
  ir::Term buildNumber(P::NumberContext* ctx);
  ir::Term buildString(TerminalNode* node);
  Symbol buildIdentifier(P::IdentifierContext* ctx);

  // ---------------------------------------------------------------- directives
  ir::SignatureDecl buildPredicateSignature(P::PredicateSignatureContext* ctx);
  std::vector<ir::Literal> optionalBody(P::BodyContext* ctx);
  ir::Statement buildDirective(P::DirectiveContext* ctx);
  ir::Optimize::Element buildOptimizeElement(P::OptimizeElementContext* ctx);

  // ---------------------------------------------------------------- pools of argument lists
  // clingo reads `p(1,2;3,4)` as "p(1,2) or p(3,4)" wherever the atom stands. The IR pools single
  // argument positions only, so the builder marks these pools and ir::unpool expands them, exactly
  // as gringo does.
  std::vector<ir::Statement> expandArgumentPools(const ir::Statement& statement);
  const StatementParser::Impl& p_;
  DiagnosticEngine& diagnostics_;
  bool in_atom_arguments_ = false;
  std::vector<SourceRange> argument_pools_;
  SourceRange statement_range_;
  FeatureSet features_;
  std::vector<FeatureUse> uses_;
};

}  // namespace humanav::frontend
