#include "passes/checks/UnusedRule.h"

#include <fmt/format.h>

#include "passes/analyses/DependencyGraph.h"

namespace humanav::passes {

void UnusedRuleCheck::initialize(PassContext& context) {
  context.analyses.require<DefUseIndex>();
  context.analyses.require<DependencyGraph>();
}

void UnusedRuleCheck::finish(PassContext& context) {
  const DefUseIndex& index = context.analyses.get<DefUseIndex>();
  const DependencyGraph& graph = context.analyses.get<DependencyGraph>();
  const Knowledge* knowledge = context.knowledge;
  if (!knowledge && !index.restrictsOutput()) return;  // every atom is output
  if (index.hasScripts()) return;                      // a script may read anything
  std::vector<std::uint32_t> roots = graph.roots();
  if (knowledge)
    for (std::uint32_t v = 0; v < graph.size(); ++v) {
      const PredicateKey& k = graph.node(v).key;
      if (!k.negated && knowledge->knows(k.name, k.arity)) roots.push_back(v);
    }
  // A predicate in a negative cycle (`fail :- not sol, not fail.`) can remove answer sets: it acts
  // as a constraint, so it and what it reads are needed.
  for (const DependencyGraph::Component& c : graph.components())
    if (c.negative_cycle) roots.insert(roots.end(), c.nodes.begin(), c.nodes.end());
  std::vector<bool> needed = graph.reachableFrom(roots);
  for (std::uint32_t v = 0; v < graph.size(); ++v) {
    if (needed[v]) continue;
    const PredicateKey& key = graph.node(v).key;
    const DefUseIndex::Entry* e = index.find(key);
    if (!e || !e->defined() || !e->first_definition.valid()) continue;
    if (e->defined_by & (static_cast<std::uint8_t>(DefKind::External) | static_cast<std::uint8_t>(DefKind::Declared)))
      continue;
    if (!key.name.str().empty() && key.name.str()[0] == '_') continue;  // hidden by convention
    std::string what =
        e->used() ? "only rules that are themselves unused read it" : "no rule, constraint or #show reads it";
    Diagnostic& d =
        context.diagnostics.report(DiagId::UnusedRule, e->first_definition,
                                   fmt::format("'{}' is derived here but nothing needs it: {}", key.display(), what));
    if (e->definitions > 1)
      d.note(fmt::format("{} statements define '{}'; this is the first", e->definitions, key.display()));
    if (knowledge)
      d.note(
          "with --kb, what counts is what constraints, #show and the knowledge base read; remove the rule or use "
          "'" +
          key.display() + "' in a constraint");
    else
      d.note(fmt::format("the program shows only what its #show directives name; add '#show {}.' if it is output",
                         key.display()));
  }
}

}  // namespace humanav::passes
