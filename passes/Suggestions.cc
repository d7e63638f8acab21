#include "passes/Suggestions.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <tuple>

#include "absl/container/flat_hash_set.h"
#include "ir/Sort.h"

namespace humanav::passes {

std::vector<std::string> nameWords(std::string_view name) {
  std::vector<std::string> words;
  std::string current;
  auto flush = [&] {
    if (!current.empty()) words.push_back(current);
    current.clear();
  };
  for (char c : name) {
    if (c == '_' || c == '\'') {
      flush();
    } else if (std::isupper(static_cast<unsigned char>(c))) {
      flush();
      current += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      current += c;
    }
  }
  flush();
  return words;
}

namespace {

struct Candidate {
  PredicateKey key;
  bool from_knowledge = false;
  const ir::PredicateSignature* signature = nullptr;
};

// Lower is better: (arity differs, sorts refuse, not a typo, -shared words, edit distance).
using Rank = std::tuple<int, int, int, int, std::size_t>;

// `wa` is nameWords(used.predicate), computed once for all candidates.
std::optional<std::pair<Rank, std::string>> rank(const ir::Atom& used, const std::vector<std::string>& wa,
                                                 const Candidate& c) {
  std::string_view a = used.predicate.str();
  std::string_view b = c.key.name.str();
  std::size_t distance = kb::editDistance(a, b);
  std::size_t longer = std::max(a.size(), b.size());
  bool typo = distance * 3 <= longer;
  std::vector<std::string> wb = nameWords(b);
  std::vector<std::string> shared;
  for (const std::string& w : wa)
    if (w.size() >= 3 && std::find(wb.begin(), wb.end(), w) != wb.end() &&
        std::find(shared.begin(), shared.end(), w) == shared.end())
      shared.push_back(w);
  bool same_arity = c.key.arity == used.arity();
  // A shared word only counts between predicates of the same arity (cross_left/1 is not
  // left_of/2's better name).
  if (!typo && (shared.empty() || !same_arity)) return std::nullopt;
  int sorts_refuse = 0;
  if (c.signature && same_arity)
    for (std::size_t i = 0; i < used.args.size(); ++i)
      if (!ir::sortAdmits(c.signature->arguments[i], used.args[i])) sorts_refuse = 1;
  std::string reason;
  if (shared.empty())
    reason = "a close spelling";
  else {
    reason = "shares the word";
    reason += shared.size() > 1 ? "s" : "";
    for (std::size_t i = 0; i < shared.size(); ++i) reason += (i ? ", '" : " '") + shared[i] + "'";
  }
  return std::make_pair(
      Rank{same_arity ? 0 : 1, sorts_refuse, typo ? 0 : 1, -static_cast<int>(shared.size()), distance}, reason);
}

}  // namespace

std::optional<Suggestion> suggestPredicate(const ir::Atom& used, const DefUseIndex& program,
                                           const Knowledge* knowledge) {
  std::vector<Candidate> candidates;
  absl::flat_hash_set<PredicateKey, PredicateKeyHash> seen;  // a program of 20 000 predicates: no quadratic scan
  auto add = [&](Candidate c) {
    if (c.key.name == used.predicate) return;  // another arity: [arity-mismatch]'s business
    if (!seen.insert(c.key).second) return;
    candidates.push_back(c);
  };
  for (std::size_t i = 0; i < program.predicates().size(); ++i)
    if (program.predicates().value(i).defined() && program.predicates().key(i).negated == used.classical_negation)
      add({program.predicates().key(i), false,
           knowledge ? knowledge->signature(program.predicates().key(i).name, program.predicates().key(i).arity)
                     : nullptr});
  if (knowledge && knowledge->schema && !used.classical_negation) {
    for (const ir::PredicateSignature& s : knowledge->schema->signatures())
      if (knowledge->knows(s.name, s.arity())) add({{s.name, static_cast<std::uint32_t>(s.arity()), false}, true, &s});
    for (const auto& [sig, range] : knowledge->mentioned)
      add({{sig.first, static_cast<std::uint32_t>(sig.second), false}, true, nullptr});
  }
  std::optional<Rank> best;
  std::optional<Suggestion> out;
  std::size_t ties = 0;
  const std::vector<std::string> used_words = nameWords(used.predicate.str());
  for (const Candidate& c : candidates) {
    auto r = rank(used, used_words, c);
    if (!r) continue;
    if (!best || r->first < *best) {
      best = r->first;
      out = Suggestion{c.key, c.from_knowledge, false, r->second};
      ties = 1;
    } else if (r->first == *best) {
      ++ties;
    }
  }
  if (out) out->unique = ties == 1;
  return out;
}

}  // namespace humanav::passes
