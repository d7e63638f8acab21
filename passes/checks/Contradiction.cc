#include "passes/checks/Contradiction.h"

#include <fmt/format.h>

#include "ir/Printer.h"
#include "passes/SolverAnalysis.h"

namespace humanav::passes {
namespace {

// A ground atom as a key ("p(1,a)", "-p(1,a)").
std::string key(const ir::Atom& atom, bool negate = false) {
  std::string text = (atom.classical_negation != negate ? "-" : "") + std::string(atom.predicate.str());
  if (!atom.args.empty()) {
    text += "(";
    for (std::size_t i = 0; i < atom.args.size(); ++i) text += (i ? "," : "") + ir::dumpTerm(atom.args[i]);
    text += ")";
  }
  return text;
}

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

}  // namespace

void ContradictionCheck::initialize(PassContext& context) { with_kb_ = context.knowledge != nullptr; }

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
    std::string k = key(fact->atom);
    if (auto it = facts_.find(key(fact->atom, true)); it != facts_.end())
      contradiction(context, statement.range, it->second.range,
                    fmt::format("'{}' and '{}' are both facts: an atom and its classical negation cannot both hold",
                                it->second.key, k),
                    fmt::format("'{}' is stated here", text(it->second.range)));
    if (auto it = forbidden_.find(k); it != forbidden_.end())
      contradiction(
          context, it->second.range, statement.range,
          fmt::format("the constraint '{}' forbids the fact '{}'", text(it->second.range), text(statement.range)),
          "the fact is stated here");
    if (facts_.size() < kMaxFacts) facts_.emplace(k, Seen{statement.range, k});
    return;
  }
  if (rule.head.kind != ir::HeadKind::None) return;
  const ir::Literal* literal = single(rule.body);
  if (!literal) return;
  std::string k = key(literal->atom);
  std::string written = text(statement.range);
  if (literal->sign == ir::NafSign::None) {
    if (auto it = facts_.find(k); it != facts_.end())
      contradiction(context, statement.range, it->second.range,
                    fmt::format("the constraint '{}' forbids the fact '{}'", written, text(it->second.range)),
                    "the fact is stated here");
    if (auto it = required_.find(k); it != required_.end())
      contradiction(context, statement.range, it->second.range,
                    fmt::format("'{}' forbids '{}', which '{}' requires", written, k, text(it->second.range)),
                    "the requirement is stated here");
    forbidden_.emplace(k, Seen{statement.range, k});
  } else {
    if (auto it = forbidden_.find(k); it != forbidden_.end())
      contradiction(context, statement.range, it->second.range,
                    fmt::format("'{}' requires '{}', which '{}' forbids", written, k, text(it->second.range)),
                    "the prohibition is stated here");
    required_.emplace(k, Seen{statement.range, k});
  }
}

void ContradictionCheck::runOnProgram(ir::Program& program, PassContext& context) {
  if (found_ || !context.solver) return;
  const SolverFindings& findings = context.solver->findings(program.dialect, context.diagnostics);
  if (findings.conflict.empty()) return;
  std::string scenario = findings.inconsistent_scenario.empty()
                             ? std::string()
                             : fmt::format(" in the scenario {}", findings.inconsistent_scenario);
  std::size_t n = findings.conflict.size();
  auto& d = context.diagnostics.report(
      DiagId::Contradiction, findings.conflict.front(),
      n == 1 ? fmt::format("this statement leaves no plan with the knowledge base{} (horizon {})", scenario,
                           context.solver->horizon)
             : fmt::format("these {} statements together leave no plan with the knowledge base{} (horizon {})", n,
                           scenario, context.solver->horizon));
  for (const SourceRange& range : findings.conflict)
    d.note(fmt::format("part of the smallest conflicting set: '{}'", context.sources.text(range)), range);
  d.note(n == 1 ? "remove or correct it: no maneuver sequence satisfies it"
                : "remove or correct one of them: without any one of them a plan exists");
}

}  // namespace humanav::passes
