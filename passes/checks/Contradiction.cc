#include "passes/checks/Contradiction.h"

#include <fmt/format.h>

#include <map>

#include "ir/Printer.h"
#include "passes/SolverAnalysis.h"

namespace humanav::passes {
namespace {

// A ground atom as a key ("p(1,a)", "-p(1,a)").
std::string key(const ir::Atom& atom) {
  std::string text = (atom.classical_negation ? "-" : "") + std::string(atom.predicate.str());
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

class ContradictionCheck : public Pass {
 public:
  std::string_view name() const override { return "contradiction"; }
  std::string_view description() const override {
    return "statements that leave no answer set (static cases; with --kb, the smallest conflicting set)";
  }
  std::vector<DiagId> reports() const override { return {DiagId::Contradiction}; }

  void runOnProgram(ir::Program& program, PassContext& context) override {
    bool found = checkStatic(program, context);
    if (found || !context.solver) return;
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

 private:
  bool checkStatic(const ir::Program& program, PassContext& context) {
    std::map<std::string, SourceRange> facts, forbidden, required;
    bool found = false;
    auto contradiction = [&](SourceRange at, SourceRange other, std::string message, std::string note) {
      auto& d = context.diagnostics.report(DiagId::Contradiction, at, std::move(message));
      d.note(std::move(note), other);
      d.note("no answer set is left: the solver reports UNSATISFIABLE");
      found = true;
    };
    for (const ir::Statement& statement : program.statements) {
      if (statement.kind != ir::StatementKind::Rule) continue;
      const auto& rule = statement.as<ir::Rule>();
      std::string_view text = context.sources.text(statement.range);
      if (rule.isFact()) {
        const ir::Literal* fact = single(rule.head.disjuncts);
        if (!fact || fact->sign != ir::NafSign::None) continue;
        std::string k = key(fact->atom);
        ir::Atom negated = fact->atom;
        negated.classical_negation = !negated.classical_negation;
        if (auto it = facts.find(key(negated)); it != facts.end())
          contradiction(statement.range, it->second,
                        fmt::format("'{}' and '{}' are both facts: an atom and its classical negation cannot both hold",
                                    key(negated), k),
                        fmt::format("'{}' is stated here", context.sources.text(it->second)));
        if (auto it = forbidden.find(k); it != forbidden.end())
          contradiction(it->second, statement.range,
                        fmt::format("the constraint '{}' forbids the fact '{}'", context.sources.text(it->second), text),
                        "the fact is stated here");
        facts.emplace(k, statement.range);
        continue;
      }
      if (rule.head.kind != ir::HeadKind::None) continue;
      const ir::Literal* literal = single(rule.body);
      if (!literal) continue;
      std::string k = key(literal->atom);
      if (literal->sign == ir::NafSign::None) {
        if (auto it = facts.find(k); it != facts.end())
          contradiction(statement.range, it->second,
                        fmt::format("the constraint '{}' forbids the fact '{}'", text, context.sources.text(it->second)),
                        "the fact is stated here");
        if (auto it = required.find(k); it != required.end())
          contradiction(statement.range, it->second,
                        fmt::format("'{}' forbids '{}', which '{}' requires", text, k, context.sources.text(it->second)),
                        "the requirement is stated here");
        forbidden.emplace(k, statement.range);
      } else {
        if (auto it = forbidden.find(k); it != forbidden.end())
          contradiction(statement.range, it->second,
                        fmt::format("'{}' requires '{}', which '{}' forbids", text, k, context.sources.text(it->second)),
                        "the prohibition is stated here");
        required.emplace(k, statement.range);
      }
    }
    return found;
  }
};

}  // namespace

std::unique_ptr<Pass> createContradictionCheck() { return std::make_unique<ContradictionCheck>(); }

}  // namespace humanav::passes
