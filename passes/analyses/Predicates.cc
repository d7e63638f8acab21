#include "passes/analyses/Predicates.h"

#include <fmt/format.h>

#include "ir/Visitor.h"

namespace humanav::passes {

bool operator<(const PredicateKey& a, const PredicateKey& b) {
  if (a.name != b.name) return a.name < b.name;
  if (a.arity != b.arity) return a.arity < b.arity;
  return a.negated < b.negated;
}

std::string PredicateKey::display() const { return fmt::format("{}{}/{}", negated ? "-" : "", name.str(), arity); }

// ---------------------------------------------------------------- SignatureTable

void SignatureTable::observe(const ir::Statement& statement) {
  // Fast path: a plain fact mentions its one atom (what the walk below would find).
  if (statement.kind == ir::StatementKind::Rule && statement.as<ir::Rule>().isFact()) {
    const ir::Literal& l = statement.as<ir::Rule>().head.disjuncts[0];
    if (l.kind == ir::LiteralKind::Atom && !l.conditional) {
      Entry& e = predicates_[PredicateKey::of(l.atom)];
      if (e.count++ == 0) e.first = l.atom.range;
      return;
    }
  }
  ir::visit(statement, [&](const ir::Atom& a) {
    Entry& e = predicates_[PredicateKey::of(a)];
    if (e.count++ == 0) e.first = a.range;
  });
  if (statement.kind == ir::StatementKind::Show) {
    const auto& show = statement.as<ir::Show>();
    if (show.kind == ir::ShowKind::Signature) {
      Entry& e = predicates_[{show.predicate, static_cast<std::uint32_t>(show.arity), show.classical_negation}];
      if (e.count++ == 0) e.first = statement.range;
    }
  }
}

std::vector<PredicateKey> SignatureTable::withName(Symbol name) const {
  std::vector<PredicateKey> out;
  for (std::size_t i = 0; i < predicates_.size(); ++i)
    if (predicates_.key(i).name == name) out.push_back(predicates_.key(i));
  return out;
}

// ---------------------------------------------------------------- DefUseIndex

namespace {
UseKind useOf(const ir::Statement& s) {
  switch (s.kind) {
    case ir::StatementKind::Rule:
      return s.as<ir::Rule>().head.kind == ir::HeadKind::None ? UseKind::Constraint : UseKind::RuleBody;
    case ir::StatementKind::WeakConstraint: return UseKind::WeakConstraint;
    case ir::StatementKind::Optimize: return UseKind::Optimize;
    case ir::StatementKind::Show: return UseKind::Show;
    case ir::StatementKind::Query: return UseKind::Query;
    default: return UseKind::Directive;
  }
}
}  // namespace

void DefUseIndex::observe(const ir::Statement& s) {
  if (s.kind == ir::StatementKind::Script) has_scripts_ = true;
  if (s.kind == ir::StatementKind::Query) restricts_output_ = true;  // DLV: only the query's answers matter
  if (s.features.has(Feature::ExternalFunction)) has_scripts_ = true;
  if (s.kind == ir::StatementKind::Show) {
    const auto& show = s.as<ir::Show>();
    restricts_output_ = true;
    if (show.kind == ir::ShowKind::Signature) {
      Entry& e = predicates_[{show.predicate, static_cast<std::uint32_t>(show.arity), show.classical_negation}];
      e.used_by |= static_cast<std::uint16_t>(UseKind::Show);
      if (!e.first_use.valid()) e.first_use = s.range;
    }
  }
  if (s.kind == ir::StatementKind::Defined) {
    const auto& d = s.as<ir::SignatureDecl>();
    Entry& e = predicates_[{d.predicate, static_cast<std::uint32_t>(d.arity), d.classical_negation}];
    e.defined_by |= static_cast<std::uint8_t>(DefKind::Declared);
    if (!e.first_definition.valid()) e.first_definition = s.range;
  }
  // Fast path: a plain fact defines one predicate and uses nothing.
  if (s.kind == ir::StatementKind::Rule && s.as<ir::Rule>().isFact() &&
      s.as<ir::Rule>().head.disjuncts[0].kind == ir::LiteralKind::Atom &&
      !s.as<ir::Rule>().head.disjuncts[0].conditional) {
    Entry& e = predicates_[PredicateKey::of(s.as<ir::Rule>().head.disjuncts[0].atom)];
    if (e.definitions++ == 0) e.first_definition = s.range;
    e.defined_by |= static_cast<std::uint8_t>(DefKind::Fact);
    return;
  }
  const UseKind use = useOf(s);
  DefKind def = DefKind::Rule;
  if (s.kind == ir::StatementKind::External) def = DefKind::External;
  if (s.kind == ir::StatementKind::Rule && s.as<ir::Rule>().head.kind != ir::HeadKind::Disjunction)
    def = DefKind::Choice;
  const ir::Atom* last_defined = nullptr;
  ir::visit(s, [&](const ir::Atom& a, const ir::Occurrence& o) {
    Entry& e = predicates_[PredicateKey::of(a)];
    if (o.head) {
      // Count a statement once per predicate even when it derives several of its atoms.
      if (!last_defined || PredicateKey::of(*last_defined) != PredicateKey::of(a)) ++e.definitions;
      last_defined = &a;
      e.defined_by |= static_cast<std::uint8_t>(def);
      if (!e.first_definition.valid()) e.first_definition = a.range;
      return;
    }
    ++e.uses;
    e.used_by |= static_cast<std::uint16_t>(use);
    if (!o.positive) e.used_negatively = true;
    if (!e.first_use.valid()) {
      e.first_use = a.range;
      e.first_use_atom = a;
    }
    if (e.use_sites.size() < Entry::kMaxSites) e.use_sites.push_back(a.range);
  });
}

}  // namespace humanav::passes
