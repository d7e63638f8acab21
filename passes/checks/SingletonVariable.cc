#include "passes/checks/SingletonVariable.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "ir/Visitor.h"
#include "kb/Schema.h"

namespace humanav::passes {

namespace {

struct Seen {
  Symbol name;
  std::size_t count = 0;
  SourceRange first;
  bool in_positive_atom = false;  // the (only) occurrence is an argument of a positive body atom
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The other variable of the statement that `name` most likely was meant to be: the nearest by
// edit distance (ignoring case), when it is near enough to be a typo.
const Seen* meantInstead(const Seen& single, const std::vector<Seen>& all) {
  const Seen* best = nullptr;
  std::size_t best_distance = 0;
  std::string a = lower(single.name.str());
  for (const Seen& other : all) {
    if (&other == &single || other.count < 2) continue;
    std::size_t d = kb::editDistance(a, lower(other.name.str()));
    if (!best || d < best_distance) {
      best = &other;
      best_distance = d;
    }
  }
  if (!best) return nullptr;
  // One-letter names (K, T) differ from every other one-letter name by one edit: no typo there.
  std::size_t shorter = std::min(single.name.str().size(), best->name.str().size());
  if (shorter < 2) return nullptr;
  // T1 vs T2, Step vs Stpe (a swap is two edits): one edit on short names, two from four letters.
  return best_distance <= (shorter >= 4 ? 2u : 1u) ? best : nullptr;
}

}  // namespace

void SingletonVariableCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  // A fact has no variables unless it is unsafe, which [unsafe-variable] reports.
  if (s.kind == ir::StatementKind::Rule && s.as<ir::Rule>().isFact()) return;
  // The alternatives of a pool each see only some occurrences: `vertex(X) :- edge(X,Y;Y,X).`
  bool pooled = s.range.valid() && s.range.file == last_.file && s.range.begin == last_.begin;
  last_ = s.range;
  if (pooled || s.features.has(Feature::Pool)) return;
  if (s.kind == ir::StatementKind::Script || s.kind == ir::StatementKind::Const) return;
  // A DLV weak constraint counts every ground instance: its variables matter even when single.
  if (s.kind == ir::StatementKind::WeakConstraint && s.as<ir::WeakConstraint>().dlv_style) return;
  std::vector<Seen> seen;
  std::vector<Symbol> in_positive_atoms;  // variables that occur as arguments of positive body atoms
  ir::visit(
      s,
      [&](const ir::Atom& a, const ir::Occurrence& o) {
        if (o.head || !o.positive || o.directive) return;
        for (const ir::Term& arg : a.args)
          ir::visit(arg, [&](const ir::Term& t) {
            if (t.kind == ir::TermKind::Variable) in_positive_atoms.push_back(t.name);
          });
      },
      [&](const ir::Term& t) {
        if (t.kind != ir::TermKind::Variable) return;
        for (Seen& v : seen)
          if (v.name == t.name) {
            ++v.count;
            return;
          }
        seen.push_back({t.name, 1, t.range, false});
      });
  for (Seen& v : seen)
    v.in_positive_atom =
        std::find(in_positive_atoms.begin(), in_positive_atoms.end(), v.name) != in_positive_atoms.end();
  for (const Seen& v : seen) {
    if (v.count != 1 || !v.in_positive_atom) continue;
    std::string_view name = v.name.str();
    if (!name.empty() && name[0] == '_') continue;
    Diagnostic& d = context.diagnostics.report(
        DiagId::SingletonVariable, v.first,
        fmt::format("variable '{}' occurs only once in this statement, so it constrains nothing", name));
    if (const Seen* other = meantInstead(v, seen)) {
      d.note(fmt::format("did you mean '{}'? it occurs {} times here", other->name.str(), other->count), other->first);
      d.fix(v.first, std::string(other->name.str()));
    } else {
      d.note("write '_' if any value will do, or use the variable where it was meant to be compared or joined");
      d.fix(v.first, "_");
    }
  }
}

}  // namespace humanav::passes
