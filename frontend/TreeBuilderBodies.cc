// TreeBuilder: body literals, conditions and aggregates.
#include <fmt/format.h>

#include <charconv>
#include <functional>
#include <limits>

#include "frontend/TreeBuilder.h"

namespace humanav::frontend {

std::vector<ir::Literal> TreeBuilder::buildBody(P::BodyContext* ctx) {
  for (auto* separator : ctx->bodySeparator())
    if (separator->SEMICOLON()) use(Feature::BodySemicolon, range(separator));
  std::vector<ir::Literal> body;
  for (auto* element : ctx->bodyElement()) body.push_back(buildBodyElement(element));
  return body;
}

ir::Literal TreeBuilder::buildBodyElement(P::BodyElementContext* ctx) {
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

std::vector<ir::Literal> TreeBuilder::buildConditionList(P::ConditionListContext* ctx) {
  std::vector<ir::Literal> literals;
  for (auto* c : ctx->conditionLiteral()) literals.push_back(buildConditionLiteral(c));
  return literals;
}

ir::Literal TreeBuilder::buildConditionLiteral(P::ConditionLiteralContext* ctx) {
  ir::Literal literal = buildLiteral(ctx->literal());
  if (ctx->naf()) {
    literal.sign = buildNaf(ctx->naf());
    literal.range = range(ctx);
  }
  return literal;
}

ir::NafSign TreeBuilder::buildNaf(P::NafContext* ctx) {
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

ir::Literal TreeBuilder::buildLiteral(P::LiteralContext* ctx) {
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

ir::Atom TreeBuilder::buildClassicalAtom(P::ClassicalAtomContext* ctx) {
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

Symbol TreeBuilder::buildAtomName(P::AtomNameContext* ctx) {
  if (ctx->identifier()) return buildIdentifier(ctx->identifier());
  // DLV2: a variable or a string names a predicate; kept as written (quotes included).
  use(Feature::PredicateVariableOrString, range(ctx));
  return Symbol::intern(ctx->getText());
}

// The arguments of an atom or function term. `p(1;2)` pools one argument position; a pool of
// several arguments (`p(1,2;3,4)`) has no per-position form in the IR.
std::vector<ir::Term> TreeBuilder::buildArguments(P::ArgumentPoolContext* ctx, SourceRange owner) {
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

ir::Builtin TreeBuilder::buildBuiltinAtom(P::BuiltinAtomContext* ctx) {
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

ir::CompareOp TreeBuilder::buildComparisonOperator(P::ComparisonOperatorContext* ctx) {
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

ir::AggregateFunction TreeBuilder::buildAggregateFunction(P::AggregateFunctionContext* ctx) {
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

void TreeBuilder::aggregateGuards(ir::Aggregate& aggregate, SourceRange where) {
  if (aggregate.left && aggregate.right) use(Feature::AggregateTwoGuards, where);
  auto assignment = [](const std::optional<ir::Guard>& g) {
    return g && g->op == ir::CompareOp::Eq && g->term.kind == ir::TermKind::Variable;
  };
  if (assignment(aggregate.left) || assignment(aggregate.right)) use(Feature::AggregateAssignment, where);
}

ir::Aggregate TreeBuilder::buildAggregate(P::AggregateContext* ctx) {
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
ir::AggregateElement TreeBuilder::buildBareAggregateElement(P::BareAggregateElementContext* ctx) {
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
    // `not at(t,A,_)` projects its `_` away; in the tuple a `_` would be a variable that nothing
    // binds (clingo: unsafe). Any constant in its place names the same element: when the negated
    // literal holds, no atom with that tuple is true.
    std::function<void(ir::Term&)> fill = [&](ir::Term& t) {
      if (t.kind == ir::TermKind::Anonymous) t = ir::Term::integer(0, t.range);
      for (auto& arg : t.args) fill(arg);
    };
    fill(element.tuple.back());
  }
  element.condition.push_back(std::move(literal));
  if (ctx->conditionList())
    for (auto& extra : buildConditionList(ctx->conditionList())) element.condition.push_back(std::move(extra));
  return element;
}

// `#sum[a=2, b]` (gringo 3) -> `#sum{2,a : a; 1,b : b}`, offered as a fix-it when every element is
// a plain atom (then the replacement is mechanical).
void TreeBuilder::reportGringo3Weighted(std::string_view function, P::Gringo3ElementsContext* elements,
                                        SourceRange where, std::string_view suffix) {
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
      if (weighted) replacement.append(weight).append(",");
      replacement.append(literal).append(" : ").append(literal);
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

ir::AggregateElement TreeBuilder::buildAggregateElement(P::AggregateElementContext* ctx) {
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

}  // namespace humanav::frontend
