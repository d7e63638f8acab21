#include "passes/checks/SingletonVariable.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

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

// The edit distance of `a` and `b` when it is at most kMaxTypo, else kMaxTypo + 1: only a band of
// the table around its diagonal is computed, so that two 10 000-letter names cost 50 000 steps.
constexpr std::size_t kMaxTypo = 2;
std::size_t boundedEditDistance(std::string_view a, std::string_view b) {
  const std::size_t over = kMaxTypo + 1;
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > kMaxTypo) return over;
  std::vector<std::size_t> row(b.size() + 1), next(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = std::min(j, over);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t from = i > kMaxTypo ? i - kMaxTypo : 1, to = std::min(b.size(), i + kMaxTypo);
    std::size_t best;
    next[from - 1] = from == 1 ? std::min(i, over) : over;
    best = next[from - 1];
    for (std::size_t j = from; j <= to; ++j) {
      std::size_t v = std::min({row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      next[j] = std::min(v, over);
      best = std::min(best, next[j]);
    }
    if (to < b.size()) next[to + 1] = over;
    if (best >= over) return over;
    std::swap(row, next);
  }
  return row[b.size()];
}

// Comparisons of names per statement for the "did you mean": a rule with thousands of variables
// gets suggestions for its first singletons and the plain note for the rest.
constexpr std::size_t kMaxComparisons = 200000;

// The variables that occur more than once, lower-cased and grouped by length: the candidates for
// "the variable probably meant". Built once per statement.
class MeantIndex {
 public:
  explicit MeantIndex(const std::vector<Seen>& all) : all_(all) {
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].count >= 2) {
        std::string name = lower(all[i].name.str());
        const std::size_t length = name.size();
        by_length_[length].push_back({i, std::move(name)});
      }
  }

  // The other variable that `single` most likely was meant to be: the nearest by edit distance
  // (ignoring case, the first of equals), when it is near enough to be a typo.
  const Seen* meantInstead(const Seen& single) {
    std::string a = lower(single.name.str());
    const Seen* best = nullptr;
    std::size_t best_index = 0, best_distance = kMaxTypo + 1;
    // A candidate further than kMaxTypo is never offered, so only lengths within it are compared.
    for (std::size_t length = a.size() > kMaxTypo ? a.size() - kMaxTypo : 0; length <= a.size() + kMaxTypo; ++length) {
      auto bucket = by_length_.find(length);
      if (bucket == by_length_.end()) continue;
      for (const auto& [index, name] : bucket->second) {
        if (&all_[index] == &single) continue;
        if (comparisons_ >= kMaxComparisons) return nullptr;
        ++comparisons_;
        std::size_t d = boundedEditDistance(a, name);
        if (d < best_distance || (d == best_distance && best && index < best_index)) {
          best = &all_[index];
          best_index = index;
          best_distance = d;
        }
      }
    }
    if (!best) return nullptr;
    // One-letter names (K, T) differ from every other one-letter name by one edit: no typo there.
    std::size_t shorter = std::min(single.name.str().size(), best->name.str().size());
    if (shorter < 2) return nullptr;
    // T1 vs T2, Step vs Stpe (a swap is two edits): one edit on short names, two from four letters.
    return best_distance <= (shorter >= 4 ? 2u : 1u) ? best : nullptr;
  }

 private:
  const std::vector<Seen>& all_;
  std::unordered_map<std::size_t, std::vector<std::pair<std::size_t, std::string>>> by_length_;
  std::size_t comparisons_ = 0;
};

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
  // Hash lookups, not scans: a rule with 20 000 variables is 20 000 steps, not 400 million.
  std::vector<Seen> seen;
  std::unordered_map<Symbol, std::size_t> index;  // name -> its entry in `seen`
  std::unordered_set<Symbol> in_positive_atoms;   // variables that occur as arguments of positive body atoms
  ir::visit(
      s,
      [&](const ir::Atom& a, const ir::Occurrence& o) {
        if (o.head || !o.positive || o.directive) return;
        for (const ir::Term& arg : a.args)
          ir::visit(arg, [&](const ir::Term& t) {
            if (t.kind == ir::TermKind::Variable) in_positive_atoms.insert(t.name);
          });
      },
      [&](const ir::Term& t) {
        if (t.kind != ir::TermKind::Variable) return;
        auto [it, added] = index.try_emplace(t.name, seen.size());
        if (added)
          seen.push_back({t.name, 1, t.range, false});
        else
          ++seen[it->second].count;
      });
  for (Seen& v : seen) v.in_positive_atom = in_positive_atoms.count(v.name) > 0;
  std::optional<MeantIndex> meant;  // built when the first singleton needs it
  for (const Seen& v : seen) {
    if (v.count != 1 || !v.in_positive_atom) continue;
    std::string_view name = v.name.str();
    if (!name.empty() && name[0] == '_') continue;
    Diagnostic& d = context.diagnostics.report(
        DiagId::SingletonVariable, v.first,
        fmt::format("variable '{}' occurs only once in this statement, so it constrains nothing", name));
    if (!meant) meant.emplace(seen);
    if (const Seen* other = meant->meantInstead(v)) {
      d.note(fmt::format("did you mean '{}'? it occurs {} times here", other->name.str(), other->count), other->first);
      d.fix(v.first, std::string(other->name.str()));
    } else {
      d.note("write '_' if any value will do, or use the variable where it was meant to be compared or joined");
      d.fix(v.first, "_");
    }
  }
}

}  // namespace humanav::passes
