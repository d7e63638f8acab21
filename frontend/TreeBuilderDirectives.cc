// TreeBuilder: directives (#show, #const, #maxint, #program, ...).
#include <fmt/format.h>

#include <charconv>
#include <limits>

#include "frontend/TreeBuilder.h"

namespace humanav::frontend {

ir::SignatureDecl TreeBuilder::buildPredicateSignature(P::PredicateSignatureContext* ctx) {
  ir::SignatureDecl signature;
  signature.classical_negation = ctx->MINUS() != nullptr;
  signature.predicate = buildIdentifier(ctx->identifier());
  std::string arity = ctx->NUMBER()->getText();
  std::from_chars(arity.data(), arity.data() + arity.size(), signature.arity);
  return signature;
}

std::vector<ir::Literal> TreeBuilder::optionalBody(P::BodyContext* ctx) {
  return ctx ? buildBody(ctx) : std::vector<ir::Literal>{};
}

ir::Statement TreeBuilder::buildDirective(P::DirectiveContext* ctx) {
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

ir::Optimize::Element TreeBuilder::buildOptimizeElement(P::OptimizeElementContext* ctx) {
  ir::Optimize::Element element;
  element.range = range(ctx);
  auto terms = ctx->term();
  element.weight = buildTerm(terms[0]);
  if (terms.size() > 1) element.level = buildTerm(terms[1]);
  if (ctx->terms()) element.terms = buildTerms(ctx->terms());
  if (ctx->conditionList()) element.condition = buildConditionList(ctx->conditionList());
  return element;
}

}  // namespace humanav::frontend
