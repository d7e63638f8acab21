#include "passes/checks/DuplicateRule.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "ir/Printer.h"
#include "passes/CheckSupport.h"

namespace humanav::passes {

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

// The text without white space outside strings (`p(1, 2).` == `p(1,2).`).
template <class F>
void compactText(std::string_view text, F&& emit) {
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      emit(c);
      if (c == '\\' && i + 1 < text.size())
        emit(text[++i]);
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
    emit(c);
  }
}

std::uint64_t hashText(std::string_view text, std::uint64_t seed) {
  std::uint64_t h = kFnvOffset ^ seed;
  // Most statements hold no white space: then the text is its own compact form, hashed as it is.
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      h = kFnvOffset ^ seed;
      compactText(text, [&](char d) {
        h ^= static_cast<unsigned char>(d);
        h *= kFnvPrime;
      });
      return h;
    }
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

// The facts whose hash another fact shares, or may share: two bitmaps over the hashes' top bits
// (seen once, seen again) keep every group of equal hashes and few others, without sorting all.
template <class Fact>
std::vector<std::uint32_t> possibleDuplicates(const std::vector<Fact>& facts) {
  int bits = 6;
  while (bits < 28 && (std::size_t{1} << bits) < facts.size() * 16) ++bits;
  std::vector<std::uint64_t> once((std::size_t{1} << bits) / 64), again(once.size());
  auto slot = [&](const Fact& f) { return static_cast<std::size_t>(f.hash >> (64 - bits)); };
  for (const Fact& f : facts) {
    std::size_t b = slot(f);
    std::uint64_t mask = std::uint64_t{1} << (b % 64);
    if (once[b / 64] & mask) again[b / 64] |= mask;
    once[b / 64] |= mask;
  }
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < facts.size(); ++i) {
    std::size_t b = slot(facts[i]);
    if (again[b / 64] & (std::uint64_t{1} << (b % 64))) out.push_back(i);
  }
  return out;
}

std::string compact(std::string_view text) {
  std::string out;
  compactText(text, [&](char c) { out += c; });
  return out;
}

// The canonical name of the n-th variable of a statement, "V1", "V2", ...: the first ones
// interned once per process rather than once per variable and statement.
Symbol canonicalVariable(std::size_t n) {
  static const std::vector<Symbol> first = [] {
    std::vector<Symbol> names;
    for (std::size_t i = 1; i <= 64; ++i) names.push_back(Symbol::intern(fmt::format("V{}", i)));
    return names;
  }();
  return n >= 1 && n <= first.size() ? first[n - 1] : Symbol::intern(fmt::format("V{}", n));
}

// Renames variables in first-occurrence order; anonymises them for the sort key.
void renameTerm(ir::Term& t, std::map<Symbol, Symbol>& names, bool anonymise) {
  if (t.kind == ir::TermKind::Variable) {
    if (anonymise) {
      static const Symbol anonymous = Symbol::intern("_");
      t.name = anonymous;
    } else {
      auto [it, inserted] = names.try_emplace(t.name, Symbol());
      if (inserted) it->second = canonicalVariable(names.size());
      t.name = it->second;
    }
  }
  for (ir::Term& a : t.args) renameTerm(a, names, anonymise);
}

void renameLiterals(std::vector<ir::Literal>& literals, std::map<Symbol, Symbol>& names, bool anonymise);

void renameLiteral(ir::Literal& l, std::map<Symbol, Symbol>& names, bool anonymise) {
  for (ir::Term& t : l.atom.args) renameTerm(t, names, anonymise);
  renameTerm(l.comparison.lhs, names, anonymise);
  renameTerm(l.comparison.rhs, names, anonymise);
  for (ir::Term& t : l.builtin.args) renameTerm(t, names, anonymise);
  if (l.aggregate.left) renameTerm(l.aggregate.left->term, names, anonymise);
  if (l.aggregate.right) renameTerm(l.aggregate.right->term, names, anonymise);
  for (ir::AggregateElement& e : l.aggregate.elements) {
    for (ir::Term& t : e.tuple) renameTerm(t, names, anonymise);
    renameLiterals(e.condition, names, anonymise);
  }
  renameLiterals(l.condition, names, anonymise);
}

void renameLiterals(std::vector<ir::Literal>& literals, std::map<Symbol, Symbol>& names, bool anonymise) {
  for (ir::Literal& l : literals) renameLiteral(l, names, anonymise);
}

// Sorts literals by their text with variables anonymised (so the order does not depend on names).
void sortLiterals(std::vector<ir::Literal>& literals) {
  if (literals.size() < 2) return;  // nothing to order: no keys to print
  std::vector<std::pair<std::string, ir::Literal>> keyed;
  for (ir::Literal& l : literals) {
    ir::Literal anonymous = l;
    std::map<Symbol, Symbol> unused;
    renameLiteral(anonymous, unused, true);
    keyed.emplace_back(ir::dumpLiteral(anonymous), std::move(l));
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  literals.clear();
  for (auto& [key, l] : keyed) literals.push_back(std::move(l));
}

// The canonical form of a rule or weak constraint; empty for statements not compared.
std::string canonical(const ir::Statement& s) {
  ir::Statement copy;
  copy.kind = s.kind;
  std::map<Symbol, Symbol> names;
  if (s.kind == ir::StatementKind::Rule) {
    ir::Rule r = s.as<ir::Rule>();
    if (r.head.kind != ir::HeadKind::Disjunction && r.head.kind != ir::HeadKind::None) return {};
    sortLiterals(r.head.disjuncts);
    sortLiterals(r.body);
    renameLiterals(r.head.disjuncts, names, false);
    renameLiterals(r.body, names, false);
    copy.data = std::move(r);
  } else if (s.kind == ir::StatementKind::WeakConstraint) {
    ir::WeakConstraint w = s.as<ir::WeakConstraint>();
    sortLiterals(w.body);
    renameLiterals(w.body, names, false);
    renameTerm(w.weight, names, false);
    if (w.level) renameTerm(*w.level, names, false);
    for (ir::Term& t : w.terms) renameTerm(t, names, false);
    copy.data = std::move(w);
  } else {
    return {};
  }
  return ir::dumpStatement(copy);
}

}  // namespace

void DuplicateRuleCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  if (s.kind == ir::StatementKind::Program) {
    std::string part(s.as<ir::ProgramPart>().name.str());
    for (Symbol p : s.as<ir::ProgramPart>().params) part += "," + std::string(p.str());
    part_ = hashText(part, 0) | 1;
    return;
  }
  if (s.kind == ir::StatementKind::Rule && s.as<ir::Rule>().isFact()) {
    if (!s.range.valid() || (s.range.file == last_fact_.file && s.range.begin == last_fact_.begin))
      return;  // the alternatives of one pool differ
    last_fact_ = s.range;
    if (files_.empty() || files_.back().file != s.range.file) files_.push_back({facts_.size(), s.range.file});
    facts_.push_back({hashText(context.sources.text(s.range), part_), s.range.begin, s.range.end});
    return;
  }
  std::string form = canonical(s);
  if (form.empty()) return;
  form += fmt::format("@{}", part_);
  auto [it, inserted] = rules_.try_emplace(std::move(form), s.range);
  if (!inserted) report(s.range, it->second, context);
}

void DuplicateRuleCheck::finish(PassContext& context) {
  auto fileOf = [&](std::size_t index) {
    auto it = std::upper_bound(files_.begin(), files_.end(), index,
                               [](std::size_t i, const FileRun& run) { return i < run.first; });
    return std::prev(it)->file;
  };
  std::vector<std::uint32_t> order = possibleDuplicates(facts_);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return facts_[a].hash != facts_[b].hash ? facts_[a].hash < facts_[b].hash : a < b;
  });
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && facts_[order[j]].hash == facts_[order[i]].hash) ++j;
    if (j - i > 1) {
      const Fact& first = facts_[order[i]];
      SourceRange original{fileOf(order[i]), first.begin, first.end};
      std::string text = compact(context.sources.text(original));
      for (std::size_t k = i + 1; k < j; ++k) {
        const Fact& f = facts_[order[k]];
        SourceRange duplicate{fileOf(order[k]), f.begin, f.end};
        if (compact(context.sources.text(duplicate)) == text) report(duplicate, original, context);
      }
    }
    i = j;
  }
  std::vector<Fact>().swap(facts_);
  if (unreported_ > 0)
    context.diagnostics.report(
        DiagId::DuplicateRule, last_unreported_,
        fmt::format("{} more statements repeat earlier ones (only the first {} are listed)", unreported_, kMaxReports));
}

void DuplicateRuleCheck::report(SourceRange duplicate, SourceRange original, PassContext& context) {
  if (reported_ >= kMaxReports) {
    ++unreported_;
    last_unreported_ = duplicate;
    return;
  }
  ++reported_;
  context.diagnostics
      .report(DiagId::DuplicateRule, duplicate,
              fmt::format("this statement repeats the one at {} (equal up to variable names and literal order)",
                          where(context.sources, original)))
      .note("the first occurrence is here", original)
      .fix(duplicate, "");
}

}  // namespace humanav::passes
