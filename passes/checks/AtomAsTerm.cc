#include "passes/checks/AtomAsTerm.h"

#include <fmt/format.h>

#include <optional>
#include <vector>

#include "ir/Printer.h"
#include "ir/Visitor.h"
#include "passes/CheckSupport.h"
#include "passes/Knowledge.h"

namespace humanav::passes {

namespace {

// Whether `t` is written as "false" (0, false, no) or "true" (1, true, yes); nullopt otherwise.
std::optional<bool> truthValue(const ir::Term& t) {
  if (t.kind == ir::TermKind::Integer && (t.value == 0 || t.value == 1)) return t.value == 1;
  if (t.kind == ir::TermKind::Constant) {
    std::string_view name = t.name.str();
    if (name == "true" || name == "yes") return true;
    if (name == "false" || name == "no") return false;
  }
  return std::nullopt;
}

// A term that reads like an atom of the knowledge base: `cross_left(1)`, `detour(T)`.
const ir::PredicateSignature* kbAtomTerm(const ir::Term& t, const Knowledge& knowledge) {
  if (t.kind == ir::TermKind::Function) return knowledge.signature(t.name, t.args.size());
  if (t.kind == ir::TermKind::Constant) return knowledge.signature(t.name, 0);
  return nullptr;
}

}  // namespace

void AtomAsTermCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  if (!context.knowledge) return;
  std::vector<const ir::Literal*> comparisons;
  ir::visit(
      s, [](const ir::Atom&) {},
      [&](const ir::Literal& l) {
        if (l.kind == ir::LiteralKind::Comparison) comparisons.push_back(&l);
      });
  for (const ir::Literal* l : comparisons) {
    const ir::Comparison& c = l->comparison;
    const bool atom_left = kbAtomTerm(c.lhs, *context.knowledge) != nullptr;
    const ir::Term& atom = atom_left ? c.lhs : c.rhs;
    const ir::Term& other = atom_left ? c.rhs : c.lhs;
    const ir::PredicateSignature* sig = kbAtomTerm(atom, *context.knowledge);
    if (!sig || !l->range.valid()) continue;
    std::string written(context.sources.text(atom.range.valid() ? atom.range : l->range));
    const bool equal = c.op == ir::CompareOp::Eq;
    const bool unequal = c.op == ir::CompareOp::Ne;
    const bool negated = l->sign == ir::NafSign::Not;
    std::optional<bool> value = truthValue(other);
    // What the author most likely meant the literal to say: the atom holds (true) or not (false).
    std::optional<bool> meant;
    if (value && (equal || unequal)) meant = (*value == equal) != negated;
    auto& d = context.diagnostics.report(
        DiagId::AtomAsTerm, l->range,
        fmt::format("'{}' is compared here as a value, not tested as an atom: a comparison is between terms, so "
                    "'{}' is always {}",
                    written, context.sources.text(l->range), (unequal != negated) ? "true" : "false"));
    d.note(describeKbPredicate(*sig) + "; to test it, write it as a literal");
    if (meant && l->sign != ir::NafSign::NotNot) {
      std::string literal = *meant ? written : "not " + written;
      d.note(fmt::format("to say that it {}, write '{}' (the fix-it)", *meant ? "holds" : "does not hold", literal));
      d.fix(l->range, literal);
    } else {
      d.note(fmt::format("to say that it holds, write '{}'; that it does not, write 'not {}'", written, written));
    }
  }
}

}  // namespace humanav::passes
