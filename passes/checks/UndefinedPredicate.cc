#include "passes/checks/UndefinedPredicate.h"

#include <fmt/format.h>

#include "passes/CheckSupport.h"
#include "passes/Suggestions.h"
#include "passes/analyses/Predicates.h"

namespace humanav::passes {

void UndefinedPredicateCheck::initialize(PassContext& context) { context.analyses.require<DefUseIndex>(); }

namespace {
// Whether the name is defined (by the program or the KB) under another arity or sign.
bool definedOtherwise(const PredicateKey& key, const DefUseIndex& index, const Knowledge* knowledge) {
  for (std::size_t i = 0; i < index.predicates().size(); ++i) {
    const PredicateKey& k = index.predicates().key(i);
    if (k.name == key.name && k.negated == key.negated && k.arity != key.arity && index.predicates().value(i).defined())
      return true;
  }
  if (knowledge && !key.negated)
    for (std::size_t arity : knowledge->aritiesOf(key.name))
      if (arity != key.arity) return true;
  return false;
}
}  // namespace

void UndefinedPredicateCheck::finish(PassContext& context) {
  const DefUseIndex& index = context.analyses.get<DefUseIndex>();
  const Knowledge* knowledge = context.knowledge;
  if (index.hasScripts()) return;  // a script may add any fact (Control::add, ground)
  for (std::size_t i = 0; i < index.predicates().size(); ++i) {
    const PredicateKey& key = index.predicates().key(i);
    const DefUseIndex::Entry& e = index.predicates().value(i);
    if (!e.used() || e.defined() || !e.first_use.valid()) continue;
    if (knowledge && !key.negated && knowledge->knows(key.name, key.arity)) continue;
    if (definedOtherwise(key, index, knowledge)) continue;
    if (knowledge && key.negated && knowledge->knows(key.name, key.arity)) {
      // '-cross_straight(2)': a knowledge-base predicate under classical negation, which the handbook
      // never derives. Renaming it to another '-p' the program defines (the did-you-mean below)
      // would change the maneuver; what was meant is usually 'not' (or the atom without '-').
      PredicateKey positive = key;
      positive.negated = false;
      Diagnostic& d = context.diagnostics.report(
          DiagId::UndefinedPredicate, e.first_use,
          fmt::format("'{}' is the classical negation of the knowledge-base predicate '{}', which the knowledge "
                      "base never derives, so it is always false",
                      key.display(), positive.display()));
      d.severity = Severity::Error;
      d.note(
          fmt::format("'-' is classical ('true') negation, not 'not': for \"not {}\" write 'not {}(...)'; "
                      "to forbid it, write ':- {}(...).'",
                      key.name.str(), key.name.str(), key.name.str()));
      if (e.uses > 1) d.note(fmt::format("'{}' is used {} times; this is the first", key.display(), e.uses));
      continue;
    }
    std::string message =
        knowledge ? fmt::format(
                        "'{}' is not a predicate of the knowledge base, and no rule, fact or #external of the "
                        "program defines it",
                        key.display())
                  : fmt::format("'{}' is used but no rule, fact or #external defines it, so it is always false",
                                key.display());
    std::optional<Suggestion> suggestion;
    if (e.first_use_atom) suggestion = suggestPredicate(*e.first_use_atom, index, knowledge);
    if (suggestion) message += fmt::format("; did you mean '{}'?", suggestion->key.display());
    Diagnostic& d = context.diagnostics.report(DiagId::UndefinedPredicate, e.first_use, message);
    if (knowledge) d.severity = Severity::Error;
    if (suggestion) {
      const ir::PredicateSignature* kb_signature =
          knowledge ? knowledge->signature(suggestion->key.name, suggestion->key.arity) : nullptr;
      if (kb_signature)
        d.note(describeKbPredicate(*kb_signature) + fmt::format(" ({})", suggestion->reason));
      else if (const DefUseIndex::Entry* def = index.find(suggestion->key))
        d.note(fmt::format("'{}' is defined here ({})", suggestion->key.display(), suggestion->reason),
               def->first_definition);
      if (suggestion->unique && suggestion->key.arity == key.arity)
        for (SourceRange site : e.use_sites)
          d.fix(predicateNameRange(context.sources, site, key.name), std::string(suggestion->key.name.str()));
    } else if (knowledge) {
      d.note("the knowledge base's predicates are listed in docs/kb-interface.md");
    } else {
      d.note(fmt::format("define it with a rule or fact, or declare it with '#defined {}.' if it is given elsewhere",
                         key.display()));
    }
    if (e.uses > 1) d.note(fmt::format("'{}' is used {} times; this is the first", key.display(), e.uses));
  }
}

}  // namespace humanav::passes
