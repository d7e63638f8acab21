// StrictLowering: #show and queries.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "backend/StrictLowering.h"
#include "ir/Unpool.h"

namespace humanav::backend::detail {

void StrictLowering::collectShows() {
  bool any = false;
  bool signature_shows = false;
  for (const Statement& s : context_.program.statements) {
    if (s.kind != StatementKind::Show) continue;
    any = true;
    context_.current = s.range;
    const Show& show = s.as<Show>();
    if (context_.family == Family::Core2 && !dlv2_) {
      context_.notExpressible(s.range, "'#show'", "ASP-Core-2 has no output directives");
      continue;
    }
    // `#show.` and `#show p/n.` hide what is not shown; `#show t : B.` alone hides nothing.
    if (show.kind != ShowKind::Term) signature_shows = true;
    if (show.kind == ShowKind::All) continue;
    if (show.kind == ShowKind::Signature) {
      if (show.classical_negation) {
        context_.notExpressible(s.range, "'#show' of a classically negated predicate");
        continue;
      }
      shown_.insert({std::string(show.predicate.str()), show.arity});
      continue;
    }
    // `#show p(X) : p(X).` shows p; `#show f(X) : B.` derives a fresh f and shows it.
    const Term& t = show.term;
    if (t.kind != TermKind::Function && t.kind != TermKind::Constant) {
      context_.notExpressible(s.range, "'#show' of a term that is not an atom",
                              fmt::format("{} shows atoms only", context_.targetName()));
      continue;
    }
    std::string name(t.name.str());
    std::size_t arity = t.kind == TermKind::Function ? t.args.size() : 0;
    bool identity = show.body.size() == 1 && show.body[0].kind == LiteralKind::Atom &&
                    show.body[0].sign == NafSign::None && !show.body[0].atom.classical_negation &&
                    show.body[0].atom.predicate == t.name && show.body[0].atom.args == t.args &&
                    distinctVariables(t.args);
    if (identity) {
      shown_.insert({name, arity});
      continue;
    }
    if (predicateNameUsed(name)) {
      context_.notExpressible(s.range, fmt::format("'#show {}' with a condition", name),
                              "the shown atoms would mix with the program's own atoms of that name");
      continue;
    }
    Rule r;
    r.head.kind = HeadKind::Disjunction;
    Atom a;
    a.predicate = t.name;
    a.args = t.args;
    a.range = t.range;
    r.head.disjuncts.push_back(Literal::ofAtom(a));
    r.body = show.body;
    show_rules_.push_back(ruleStatement(std::move(r), s));
    shown_.insert({name, arity});
  }
  show_filter_ = any && signature_shows;
}

bool StrictLowering::distinctVariables(const std::vector<Term>& args) {
  std::vector<Symbol> seen;
  for (const Term& t : args) {
    if (t.kind != TermKind::Variable || std::find(seen.begin(), seen.end(), t.name) != seen.end()) return false;
    seen.push_back(t.name);
  }
  return true;
}

bool StrictLowering::predicateNameUsed(const std::string& name) const {
  for (const auto& [n, arity] : context_.names.signatures())
    if (n == name || n == "-" + name) return true;
  return false;
}

void StrictLowering::finishShows() {
  for (const Statement& s : show_rules_) {
    context_.current = s.range;
    lowerRule(s.as<Rule>(), s);
  }
  if (context_.family == Family::Core2 && !dlv2_) return;
  if (!show_filter_) {
    // The program showed everything: keep it so, but hide the auxiliary predicates we invented.
    if (!context_.names.invented()) return;
    for (const auto& [name, arity] : context_.names.signatures()) shown_.insert({name, arity});
    show_filter_ = true;
    result_.dlv_options_for_aux = true;
  }
  if (dlv_) {
    // DLV's -filter selects by name, so every arity of a shown name must be shown.
    std::set<std::string> names;
    for (const auto& [name, arity] : shown_) names.insert(name[0] == '-' ? name.substr(1) : name);
    for (const auto& [n, arity] : context_.names.signatures()) {
      std::string base = n[0] == '-' ? n.substr(1) : n;
      if (names.count(base) && !shown_.count({n, arity})) {
        context_.notExpressible(context_.current, fmt::format("showing only some arities or signs of '{}'", base),
                                "DLV's -filter selects predicates by name");
        return;
      }
    }
    if (names.empty()) names.insert(context_.names.freshPredicate("hv_nothing"));
    result_.dlv_options.push_back(fmt::format("-filter={}", fmt::join(names, ",")));
    return;
  }
  if (shown_.empty()) shown_.insert({context_.names.freshPredicate("hv_nothing"), 0});
  for (const auto& [name, arity] : shown_) push(signatureShow(name, arity), context_.current);
}

}  // namespace humanav::backend::detail
