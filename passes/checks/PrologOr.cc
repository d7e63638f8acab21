#include "passes/checks/PrologOr.h"

#include <fmt/format.h>

#include <algorithm>

#include "ir/Visitor.h"
#include "passes/CheckSupport.h"

namespace humanav::passes {

namespace {
std::vector<Symbol> variables(const ir::Literal& l) {
  std::vector<Symbol> out;
  ir::visit(l, ir::Occurrence{}, [&](const ir::Term& t) {
    if (t.kind == ir::TermKind::Variable && std::find(out.begin(), out.end(), t.name) == out.end())
      out.push_back(t.name);
  });
  std::sort(out.begin(), out.end());
  return out;
}

bool alternatives(const ir::Literal& a, const ir::Literal& b) {
  if (a.kind != ir::LiteralKind::Atom || b.kind != ir::LiteralKind::Atom || a.sign != b.sign || b.conditional)
    return false;
  if (a.atom.predicate == b.atom.predicate && a.atom.arity() == b.atom.arity()) return true;
  std::vector<Symbol> va = variables(a), vb = variables(b);
  return !va.empty() && va == vb;
}

}  // namespace

void PrologOrCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  if (!s.features.has(Feature::BodySemicolon) || s.kind != ir::StatementKind::Rule) return;
  const auto& body = s.as<ir::Rule>().body;
  for (std::size_t i = 0; i + 1 < body.size(); ++i) {
    const ir::Literal& l = body[i];
    const ir::Literal& next = body[i + 1];
    if (l.conditional) continue;
    // clingo code writes ';' for 'and' too; it reads as Prolog's 'or' when both sides are
    // alternatives: plain atoms over the same variables (`cross_left(T) ; cross_right(T)`).
    if (!alternatives(l, next)) continue;
    std::optional<SourceRange> semicolon = separatorBetween(context.sources, l.range, next.range, ';');
    if (!semicolon) continue;
    const SourceRange& where = *semicolon;
    context.diagnostics
        .report(DiagId::PrologSyntax, where,
                "';' between body literals is Prolog's 'or', but clingo reads it as 'and' (and DLV not at all): "
                "the rule needs both sides")
        .note("for 'or', write one rule per alternative ('a :- b.' and 'a :- c.'); for 'and', write ','")
        .fix(where, ",");
  }
}

}  // namespace humanav::passes
