#include "passes/checks/Contradiction.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "ir/Printer.h"
#include "kb/Schema.h"
#include "passes/CheckSupport.h"
#include "passes/SolverAnalysis.h"

namespace humanav::passes {
namespace {

bool groundAtom(const ir::Atom& atom) {
  for (const auto& arg : atom.args)
    if (!arg.isGround() || arg.kind == ir::TermKind::Interval || arg.kind == ir::TermKind::Pool ||
        arg.kind == ir::TermKind::External)
      return false;
  return true;
}

// The one plain ground atom literal of a rule part, or nullptr.
const ir::Literal* single(const std::vector<ir::Literal>& literals) {
  if (literals.size() != 1) return nullptr;
  const ir::Literal& l = literals.front();
  if (l.kind != ir::LiteralKind::Atom || l.conditional || l.sign == ir::NafSign::NotNot || !groundAtom(l.atom))
    return nullptr;
  return &l;
}

// The predicates (name/arity) of the atoms in a statement's body, and in its head when `heads`.
void predicatesOf(const ir::Statement& s, std::set<std::pair<Symbol, std::size_t>>& out) {
  ir::forEachAtom(s, [&](const ir::Atom& atom, bool in_head, bool) {
    if (!in_head) out.insert({atom.predicate, atom.arity()});
  });
}

// Whether the statement at `range` is one of the smallest conflicting set.
bool inConflict(const std::vector<SourceRange>& conflict, const SourceRange& range) {
  return std::any_of(conflict.begin(), conflict.end(), [&](const SourceRange& r) {
    return r.file == range.file && r.begin == range.begin && r.end == range.end;
  });
}

// For a conflict that a body with ';' may explain: clingo reads `ok :- cross_straight(1) ;
// cross_right(1).` as "and", so `ok` needs two maneuvers at one junction and `:- not ok.` leaves no
// plan. For each rule with ';' in its body that defines a predicate the conflicting statements read
// (directly or through other rules), a note says so and a fix-it writes Prolog's "or": one rule per
// ';'-separated group (',' binds tighter, as in Prolog). At most kMaxNotes rules.
void noteBodySemicolons(const ir::Program& program, const std::vector<SourceRange>& conflict, PassContext& context,
                        Diagnostic& d) {
  constexpr int kMaxNotes = 3;
  if (!program.features.has(Feature::BodySemicolon)) return;
  std::set<std::pair<Symbol, std::size_t>> needed;
  for (const auto& s : program.statements)
    if (inConflict(conflict, s.range)) predicatesOf(s, needed);
  // Through the rules that define what is needed: a worklist over predicates, each rule read once.
  std::map<std::pair<Symbol, std::size_t>, std::vector<std::size_t>> definers;
  for (std::size_t i = 0; i < program.statements.size(); ++i) {
    const auto& s = program.statements[i];
    if (s.kind != ir::StatementKind::Rule) continue;
    for (const auto& h : s.as<ir::Rule>().head.disjuncts)
      if (h.kind == ir::LiteralKind::Atom) definers[{h.atom.predicate, h.atom.arity()}].push_back(i);
  }
  std::vector<std::pair<Symbol, std::size_t>> work(needed.begin(), needed.end());
  std::vector<bool> read(program.statements.size(), false);
  while (!work.empty()) {
    auto predicate = work.back();
    work.pop_back();
    auto it = definers.find(predicate);
    if (it == definers.end()) continue;
    for (std::size_t i : it->second) {
      if (read[i]) continue;
      read[i] = true;
      std::set<std::pair<Symbol, std::size_t>> body;
      predicatesOf(program.statements[i], body);
      for (const auto& p : body)
        if (needed.insert(p).second) work.push_back(p);
    }
  }
  int notes = 0;
  for (const auto& s : program.statements) {
    if (notes == kMaxNotes) break;
    if (s.kind != ir::StatementKind::Rule || !s.features.has(Feature::BodySemicolon)) continue;
    const auto& rule = s.as<ir::Rule>();
    if (rule.head.kind != ir::HeadKind::Disjunction || rule.head.disjuncts.size() != 1 || rule.body.size() < 2)
      continue;
    const ir::Literal& head = rule.head.disjuncts.front();
    if (head.kind != ir::LiteralKind::Atom || !needed.count({head.atom.predicate, head.atom.arity()})) continue;
    // The ';'-separated groups of the body; a conditional literal's ';' is clingo's own separator.
    std::vector<std::string> groups(1);
    bool plain = true;
    for (std::size_t i = 0; i < rule.body.size() && plain; ++i) {
      const ir::Literal& l = rule.body[i];
      plain = !l.conditional && l.range.valid();
      if (!plain) break;
      if (!groups.back().empty()) groups.back() += ", ";
      groups.back() += context.sources.text(l.range);
      if (i + 1 < rule.body.size() && separatorBetween(context.sources, l.range, rule.body[i + 1].range, ';'))
        groups.emplace_back();
    }
    if (!plain || groups.size() < 2) continue;
    std::string head_text(context.sources.text(head.range));
    std::string rules;
    for (const auto& group : groups) rules += fmt::format("{}{} :- {}.", rules.empty() ? "" : "\n", head_text, group);
    d.note(fmt::format("';' between body literals is 'and' in clingo: '{}' holds only when all of its body holds "
                       "at once; for 'or' (Prolog's ';'), write one rule per alternative (the fix-it)",
                       head_text),
           s.range);
    d.fix(s.range, rules);
    ++notes;
  }
}

// A junction number beyond the horizon names no junction of the route the solver checked: the atom
// never holds, and that (not the maneuver) is the contradiction. horizonOf() skips numbers above
// 100 when it picks the horizon, so ':- not cross_left(400).' was "no plan (horizon 3)" unexplained.
void noteStepsBeyondHorizon(const ir::Program& program, const std::vector<SourceRange>& conflict, int horizon,
                            Diagnostic& d) {
  const kb::Schema& schema = kb::Schema::builtin();
  for (const auto& statement : program.statements) {
    if (!inConflict(conflict, statement.range)) continue;
    std::optional<std::int64_t> beyond;
    ir::forEachAtom(statement, [&](const ir::Atom& atom, bool, bool) {
      const ir::PredicateSignature* signature = schema.lookup(atom.predicate.str(), atom.arity());
      if (!signature || beyond) return;
      for (std::size_t i = 0; i < atom.args.size(); ++i)
        if (signature->arguments[i] == ir::Sort::Step && atom.args[i].kind == ir::TermKind::Integer &&
            atom.args[i].value > horizon)
          beyond = atom.args[i].value;
    });
    if (beyond) {
      constexpr std::int64_t kLargestInferred = 100;  // horizonOf() ignores larger junction numbers
      d.note(fmt::format("junction {} is beyond the horizon {}: the route checked has no junction {}, so an atom "
                         "about it never holds; {}",
                         *beyond, horizon, *beyond,
                         *beyond > kLargestInferred
                             ? fmt::format("junction numbers above {} do not choose the horizon (is {} the junction "
                                           "meant?)",
                                           kLargestInferred, *beyond)
                             : fmt::format("give --horizon {} to check a route that long", *beyond)),
             statement.range);
      return;
    }
  }
}

}  // namespace

void ContradictionCheck::initialize(PassContext& context) { with_kb_ = context.knowledge != nullptr; }

ContradictionCheck::Keys ContradictionCheck::keysOf(const ir::Atom& atom) {
  key_.clear();
  key_.push_back('-');
  key_ += atom.predicate.str();
  if (!atom.args.empty()) {
    key_ += '(';
    for (std::size_t i = 0; i < atom.args.size(); ++i) {
      if (i) key_ += ',';
      ir::appendTerm(key_, atom.args[i]);
    }
    key_ += ')';
  }
  std::string_view negative = key_, positive = negative.substr(1);
  return atom.classical_negation ? Keys{negative, positive} : Keys{positive, negative};
}

const SourceRange* ContradictionCheck::Index::find(std::string_view key) const {
  auto it = atoms.find(absl::string_view(key.data(), key.size()));
  return it == atoms.end() ? nullptr : &it->second;
}

void ContradictionCheck::Index::insert(const PredicateKey& predicate, std::string_view key, SourceRange range) {
  absl::string_view probe(key.data(), key.size());
  if (atoms.contains(probe)) return;
  // The keys are copied into blocks of 64 KiB: no allocation per atom.
  constexpr std::size_t kBlock = std::size_t{64} * 1024;
  if (block_left < key.size()) {
    std::size_t size = std::max(kBlock, key.size());
    blocks.push_back(std::make_unique<char[]>(size));
    block_next = blocks.back().get();
    block_left = size;
  }
  char* copy = block_next;
  std::memcpy(copy, key.data(), key.size());
  block_next += key.size();
  block_left -= key.size();
  atoms.emplace(absl::string_view(copy, key.size()), range);
  if (last_inserted != predicate) {
    predicates.insert(predicate);
    last_inserted = predicate;
  }
}

void ContradictionCheck::contradiction(PassContext& context, SourceRange at, SourceRange other, std::string message,
                                       std::string note) {
  auto& d = context.diagnostics.report(DiagId::Contradiction, at, std::move(message));
  d.note(std::move(note), other);
  d.note("no answer set is left: the solver reports UNSATISFIABLE");
  found_ = true;
}

void ContradictionCheck::runOnStatement(const ir::Statement& statement, PassContext& context) {
  if (statement.kind != ir::StatementKind::Rule) return;
  const auto& rule = statement.as<ir::Rule>();
  auto text = [&](const SourceRange& r) { return std::string(context.sources.text(r)); };
  if (rule.isFact()) {
    const ir::Literal* fact = single(rule.head.disjuncts);
    if (!fact || fact->sign != ir::NafSign::None) return;
    const PredicateKey predicate = PredicateKey::of(fact->atom);
    PredicateKey opposite = predicate;
    opposite.negated = !opposite.negated;
    const bool against_negation = facts_.has(opposite);
    const bool against_constraint = forbidden_.has(predicate);
    const bool indexed = facts_.atoms.size() < kMaxFacts;
    // Past the index, a fact no constraint or negation can meet costs no key.
    if (!against_negation && !against_constraint && !indexed) return;
    Keys k = keysOf(fact->atom);
    if (const SourceRange* other = against_negation ? facts_.find(k.negated) : nullptr)
      contradiction(context, statement.range, *other,
                    fmt::format("'{}' and '{}' are both facts: an atom and its classical negation cannot both hold",
                                k.negated, k.atom),
                    fmt::format("'{}' is stated here", text(*other)));
    if (const SourceRange* constraint = against_constraint ? forbidden_.find(k.atom) : nullptr)
      contradiction(context, *constraint, statement.range,
                    fmt::format("the constraint '{}' forbids the fact '{}'", text(*constraint), text(statement.range)),
                    "the fact is stated here");
    if (indexed) facts_.insert(predicate, k.atom, statement.range);
    return;
  }
  if (rule.head.kind != ir::HeadKind::None) return;
  const ir::Literal* literal = single(rule.body);
  if (!literal) return;
  const PredicateKey predicate = PredicateKey::of(literal->atom);
  Keys k = keysOf(literal->atom);
  std::string written = text(statement.range);
  if (literal->sign == ir::NafSign::None) {
    if (const SourceRange* fact = facts_.find(k.atom))
      contradiction(context, statement.range, *fact,
                    fmt::format("the constraint '{}' forbids the fact '{}'", written, text(*fact)),
                    "the fact is stated here");
    if (const SourceRange* requirement = required_.find(k.atom))
      contradiction(context, statement.range, *requirement,
                    fmt::format("'{}' forbids '{}', which '{}' requires", written, k.atom, text(*requirement)),
                    "the requirement is stated here");
    forbidden_.insert(predicate, k.atom, statement.range);
  } else {
    if (const SourceRange* prohibition = forbidden_.find(k.atom))
      contradiction(context, statement.range, *prohibition,
                    fmt::format("'{}' requires '{}', which '{}' forbids", written, k.atom, text(*prohibition)),
                    "the prohibition is stated here");
    required_.insert(predicate, k.atom, statement.range);
  }
}

void ContradictionCheck::runOnProgram(ir::Program& program, PassContext& context) {
  if (found_ || !context.solver) return;
  const SolverFindings& findings = context.solver->findings(program.dialect, context.diagnostics);
  if (findings.conflict.empty()) return;
  std::string scope = context.solver->scope(false, findings.inconsistent_scenario);
  std::size_t n = findings.conflict.size();
  auto& d = context.diagnostics.report(
      DiagId::Contradiction, findings.conflict.front(),
      n == 1 ? fmt::format("this statement leaves no plan with the knowledge base {}", scope)
             : fmt::format("these {} statements together leave no plan with the knowledge base {}", n, scope));
  for (const SourceRange& range : findings.conflict)
    d.note(fmt::format("part of the smallest conflicting set: '{}'", context.sources.text(range)), range);
  d.note(n == 1 ? "remove or correct it: no maneuver sequence satisfies it"
                : "remove or correct one of them: without any one of them a plan exists");
  noteBodySemicolons(program, findings.conflict, context, d);
  noteStepsBeyondHorizon(program, findings.conflict, context.solver->horizon, d);
}

}  // namespace humanav::passes
