#include "passes/checks/ArityMismatch.h"

#include <fmt/format.h>

#include "ir/Sort.h"
#include "passes/CheckSupport.h"
#include "passes/analyses/Predicates.h"

namespace humanav::passes {

void ArityMismatchCheck::initialize(PassContext& context) {
  context.analyses.require<DefUseIndex>();
  context.analyses.require<SignatureTable>();
}

namespace {
std::string arguments(std::size_t n) { return n == 1 ? "1 argument" : fmt::format("{} arguments", n); }
}  // namespace

void ArityMismatchCheck::finish(PassContext& context) {
  const DefUseIndex& index = context.analyses.get<DefUseIndex>();
  const SignatureTable& table = context.analyses.get<SignatureTable>();
  const Knowledge* knowledge = context.knowledge;
  for (std::size_t i = 0; i < table.predicates().size(); ++i) {
    const PredicateKey& key = table.predicates().key(i);
    const DefUseIndex::Entry* e = index.find(key);
    SourceRange at = table.predicates().value(i).first;
    // With --kb: the name of a KB input or output under an arity the KB does not have.
    if (knowledge && !key.negated && !knowledge->knows(key.name, key.arity)) {
      std::vector<std::size_t> kb_arities = knowledge->aritiesOf(key.name);
      const ir::PredicateSignature* kb = nullptr;
      for (std::size_t a : kb_arities)
        if (const auto* s = knowledge->signature(key.name, a); s && s->role != ir::PredicateRole::Internal) kb = s;
      if (kb || (!kb_arities.empty() && !knowledge->mentioned.empty())) {
        std::size_t expected = kb ? kb->arity() : kb_arities.front();
        Diagnostic& d = context.diagnostics.report(
            DiagId::ArityMismatch, at,
            fmt::format("'{}' has {} here, but the knowledge base's '{}' takes {}", key.name.str(),
                        arguments(key.arity), key.name.str(), arguments(expected)));
        if (kb) d.note(describeKbPredicate(*kb));
        continue;
      }
    }
    // Without the KB (or for the program's own predicates): used under an arity nothing defines.
    if (!e || !e->used() || e->defined()) continue;
    if (knowledge && !key.negated && knowledge->knows(key.name, key.arity)) continue;
    for (std::size_t j = 0; j < index.predicates().size(); ++j) {
      const PredicateKey& other = index.predicates().key(j);
      const DefUseIndex::Entry& def = index.predicates().value(j);
      if (other.name != key.name || other.negated != key.negated || other.arity == key.arity || !def.defined())
        continue;
      Diagnostic& d = context.diagnostics.report(
          DiagId::ArityMismatch, e->first_use,
          fmt::format("'{}' is used with {} here, but it is defined with {} ('{}'), so this atom is always false",
                      key.name.str(), arguments(key.arity), arguments(other.arity), other.display()));
      if (!knowledge) d.severity = Severity::Warning;
      d.note(fmt::format("'{}' is defined here", other.display()), def.first_definition);
      break;
    }
  }
}

}  // namespace humanav::passes
