#include "passes/checks/CommaHead.h"

#include <fmt/format.h>

#include <optional>

#include "passes/CheckSupport.h"

namespace humanav::passes {

void CommaHeadCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  // Read as another dialect (--from), the comma is a [dialect-feature] error whose note says the same.
  if (context.dialect != Dialect::Auto && context.dialect != Dialect::Clingo) return;
  if (!s.features.has(Feature::DisjunctionComma) || s.kind != ir::StatementKind::Rule) return;
  const auto& rule = s.as<ir::Rule>();
  const auto& disjuncts = rule.head.disjuncts;
  std::optional<SourceRange> first_comma;
  bool only_commas = true;
  for (std::size_t i = 0; i + 1 < disjuncts.size(); ++i) {
    std::optional<SourceRange> comma =
        separatorBetween(context.sources, disjuncts[i].range, disjuncts[i + 1].range, ',');
    if (!comma)
      only_commas = false;
    else if (!first_comma)
      first_comma = comma;
  }
  if (!first_comma) return;

  // The text after the head: " :- body." or "." (a disjunctive fact).
  const SourceRange& last = disjuncts.back().range;
  if (!s.range.valid() || s.range.file != last.file || s.range.end < last.end) return;
  std::string rest(context.sources.text(SourceRange{last.file, last.end, s.range.end}));
  // The "and" rewrite repeats the body once per head atom: only while that stays a readable size.
  constexpr std::size_t kMaxFixText = std::size_t{64} * 1024;
  std::string and_rules;
  bool fix_fits = disjuncts.size() * (rest.size() + 1) <= kMaxFixText;
  for (std::size_t i = 0; fix_fits && i < disjuncts.size(); ++i) {
    if (!and_rules.empty()) and_rules += '\n';
    and_rules += std::string(context.sources.text(disjuncts[i].range)) + rest;
    fix_fits = and_rules.size() <= kMaxFixText;
  }
  std::string message;
  if (disjuncts.size() == 2) {
    message = fmt::format("',' between head atoms is 'or' in clingo: this rule derives '{}' or '{}', not both",
                          context.sources.text(disjuncts[0].range), context.sources.text(disjuncts[1].range));
  } else {
    // At most three atoms by name: a head of thousands of atoms gets a one-line message.
    constexpr std::size_t kNamed = 3;
    std::string atoms;
    for (std::size_t i = 0; i < disjuncts.size() && i < kNamed; ++i)
      atoms += fmt::format("{}'{}'", i == 0 ? "" : ", ", context.sources.text(disjuncts[i].range));
    if (disjuncts.size() > kNamed) atoms += fmt::format(" and {} more", disjuncts.size() - kNamed);
    message = fmt::format("',' between head atoms is 'or' in clingo: this rule derives one of {}, not all {}", atoms,
                          disjuncts.size());
  }
  auto& d = context.diagnostics.report(DiagId::CommaHead, *first_comma, message);
  // The two-rule "and" only when every separator is a comma: with `a ; b, c` the intent is unclear.
  const bool offer_and = only_commas && fix_fits;
  d.note(
      fmt::format("for 'and', write one rule per head atom{}; for 'or', write ';' between them, which is what "
                  "clingo reads",
                  offer_and ? " (the fix-it)" : ""));
  if (offer_and) d.fix(s.range, and_rules);
}

}  // namespace humanav::passes
