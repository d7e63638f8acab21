#include "planner/Symbolic.h"

#include <algorithm>
#include <set>

#include "backend/ManeuverLowering.h"
#include "frontend/nl/Instruction.h"
#include "ir/ProgramText.h"
#include "ir/Sort.h"
#include "kb/Schema.h"
#include "planner/Plan.h"

namespace humanav::planner {

bool isIntegrityConstraint(const ConstraintStatement& statement) {
  return statement.statement.kind == ir::StatementKind::Rule &&
         statement.statement.as<ir::Rule>().head.kind == ir::HeadKind::None;
}

std::vector<std::string> modeAssumptions(std::string_view mode) {
  std::vector<std::string> assumptions;
  for (std::string_view m : {"consistent", "sound", "complete", "expected", "removal"})
    assumptions.push_back((m == mode ? "" : "-") + std::string("hv_mode(") + std::string(m) + ")");
  return assumptions;
}

namespace {

// The inputs a plan's surroundings are made of; the horizon and the traffic side are the planner's.
bool isSensorInput(const ir::PredicateSignature& signature) {
  std::string_view name = signature.name.str();
  return signature.role == ir::PredicateRole::Input && name != "step" && name != "start" && name != "traffic";
}

// Landmark names anywhere in the constraints, the sequence or the scenario (the landmark sort is
// open: these are the ones whose place can matter).
std::set<std::string> landmarkNames(const Problem& problem, const ir::ManeuverSequence& expected,
                                    std::set<std::string>& fixed) {
  std::set<std::string> names;
  for (const auto& constraint : problem.constraints())
    ir::forEachAtom(constraint.statement, [&](const ir::Atom& atom, bool, bool) {
      if (atom.predicate.str() == "landmark" && atom.arity() == 2 && atom.args[1].kind == ir::TermKind::Constant)
        names.insert(std::string(atom.args[1].name.str()));
    });
  for (const auto& step : expected.steps)
    if (!step.landmark.empty() && !ir::programtext::landmarkProblem(step.landmark)) names.insert(step.landmark);
  for (const auto& fact : problem.scenarioFacts())
    if (auto atom = splitAtom(fact.atom); atom && atom->predicate == "landmark" && atom->args.size() == 2) {
      names.insert(atom->args[1]);
      fixed.insert(atom->args[1]);
    }
  return names;
}

// `{ p(T,a); p(T,b) } :- step(T).` for every value combination of the arguments after the junction
// (leaving out the values in `placed`, which the scenario places).
std::string freeChoice(const ir::PredicateSignature& signature, const std::set<std::string>& placed,
                       std::string* not_varied) {
  std::vector<std::vector<std::string>> values;
  for (std::size_t i = 1; i < signature.arguments.size(); ++i) {
    ir::Sort sort = signature.arguments[i];
    std::vector<std::string> domain;
    for (std::string_view constant : ir::sortConstants(sort))
      if (i != 1 || !placed.count(std::string(constant))) domain.emplace_back(constant);
    if (domain.empty())
      if (auto range = ir::sortIntegerRange(sort); range && range->high && *range->high - range->low < 64)
        for (std::int64_t v = range->low; v <= *range->high; ++v) domain.push_back(std::to_string(v));
    if (domain.empty()) {
      if (i == 1 && !placed.empty()) return {};  // every value is placed by the scenario
      *not_varied = signature.display();
      return {};
    }
    values.push_back(std::move(domain));
  }
  std::vector<std::string> atoms = {std::string(signature.name.str()) + "(T"};
  for (const auto& domain : values) {
    std::vector<std::string> next;
    for (const auto& prefix : atoms)
      for (const auto& value : domain) next.push_back(prefix + "," + value);
    atoms = std::move(next);
  }
  std::string text = "{ ";
  for (std::size_t i = 0; i < atoms.size(); ++i) text += (i ? "; " : "") + atoms[i] + ")";
  // One kind per junction: two would contradict each other (the handbook rejects it anyway).
  text += std::string(" }") + (signature.name.str() == "sensed" ? " 1" : "") + " :- step(T).\n";
  return text;
}

}  // namespace

std::set<std::pair<std::string, std::string>> scenarioPlacedValues(const Problem& problem) {
  std::set<std::pair<std::string, std::string>> placed;
  for (const auto& fact : problem.scenarioFacts()) {
    auto atom = splitAtom(fact.atom);
    if (!atom || atom->args.size() != 2) continue;
    const ir::PredicateSignature* signature = kb::Schema::builtin().lookup(atom->predicate, 2);
    if (signature && signature->arguments[1] == ir::Sort::Feature) placed.emplace(atom->predicate, atom->args[1]);
  }
  return placed;
}

std::size_t landmarkNameCount(const Problem& problem, const ir::ManeuverSequence& expected) {
  std::set<std::string> fixed;
  return landmarkNames(problem, expected, fixed).size();
}

std::optional<SymbolicProgram> symbolicProgram(const Problem& problem, const ir::ManeuverSequence& expected,
                                               bool vary_reports, DiagnosticEngine& diagnostics) {
  SymbolicProgram program;
  std::string& text = program.text;
  text += "#external hv_mode(consistent). [free]\n#external hv_mode(sound). [free]\n";
  text += "#external hv_mode(complete). [free]\n#external hv_mode(expected). [free]\n";
  text += "#external hv_mode(removal). [free]\n";
  text += "#show hv_len/1.\n#show hv_viol/1.\n";
  for (const auto& signature : kb::Schema::builtin().signatures()) {
    if (!isSensorInput(signature)) continue;
    text += "#show " + signature.display() + ".\n";
    program.shown_inputs.push_back(signature.display());
  }

  // Every sensor report the scenario leaves open.
  if (vary_reports) {
    const auto placed_values = scenarioPlacedValues(problem);
    std::set<std::string> fixed;
    std::set<std::string> names = landmarkNames(problem, expected, fixed);
    for (const auto& signature : kb::Schema::builtin().signatures()) {
      if (!isSensorInput(signature) || signature.arguments.empty() || signature.arguments[0] != ir::Sort::Step)
        continue;
      if (signature.name.str() == "landmark" && signature.arity() == 2) {
        for (const auto& name : names) {
          if (fixed.count(name)) continue;
          // A place: at one junction of the route or none (a second one would make "at the bank" ambiguous).
          text += "{ landmark(T," + name + ") : step(T) } 1.\n";
          text += "#minimize { 1@2,landmark(T," + name + ") : landmark(T," + name + ") }.\n";
          program.varied.push_back("landmark(_," + name + ")");
        }
        continue;
      }
      std::string not_varied;
      std::set<std::string> placed;
      for (const auto& [name, value] : placed_values)
        if (name == signature.name.str()) placed.insert(value);
      std::string choice = freeChoice(signature, placed, &not_varied);
      if (choice.empty()) continue;
      text += choice;
      // A witness's report as small as it can be (solved for the optimum only once a witness is
      // found: the plain solves enumerate and ignore it).
      std::string atom = std::string(signature.name.str()) + "(T";
      for (std::size_t i = 1; i < signature.arguments.size(); ++i) atom += ",V" + std::to_string(i);
      atom += ")";
      text += "#minimize { 1@2," + atom + " : " + atom + " }.\n";
      program.varied.push_back(signature.display());
    }
  }

  // The expected sequence, whole: every step's requirement. A step anchored at a landmark or at a
  // counted feature has no junction of its own: the sequence means what its lowering requires.
  bool anchored = frontend::needsPlacement(expected);
  if (anchored) {
    std::string unsupported;
    ir::Program lowered = backend::lowerManeuvers(expected, &unsupported);
    if (!unsupported.empty()) return std::nullopt;  // the lowering cannot write it: nothing to compare with
    ir::Program breaks;
    for (ir::Statement statement : lowered.statements) {
      if (statement.kind != ir::StatementKind::Rule || statement.as<ir::Rule>().head.kind != ir::HeadKind::None)
        continue;
      ir::Atom head;
      head.predicate = Symbol::intern("hv_ebreak");
      statement.as<ir::Rule>().head.kind = ir::HeadKind::Disjunction;
      statement.as<ir::Rule>().head.disjuncts = {ir::Literal::ofAtom(head)};
      breaks.statements.push_back(std::move(statement));
    }
    backend::EmitResult emitted = backend::emit(breaks, problem.besideKbEmitOptions(), diagnostics);
    if (!emitted.ok) return std::nullopt;
    text += "#defined hv_ebreak/0.\n" + emitted.text + "hv_follows :- not hv_ebreak.\n";
  }
  std::vector<std::string> conditions;
  for (std::size_t i = 0; i < expected.steps.size() && !anchored; ++i) {
    const ir::ManeuverStep& step = expected.steps[i];
    std::string t = std::to_string(i + 1);
    conditions.push_back("step(" + t + ")");
    if (auto predicate = ir::maneuverPredicate(step.action))
      conditions.push_back(std::string(*predicate) + "(" + t + ")");
    if (step.action == ir::Action::Exit && step.exit)
      conditions.push_back("take_exit(" + t + "," + std::to_string(*step.exit) + ")");
    if (step.junction != ir::JunctionKind::Unknown)
      conditions.push_back("junction(" + t + "," + std::string(ir::junctionKindName(step.junction)) + ")");
    if (!step.landmark.empty()) {
      if (ir::programtext::landmarkProblem(step.landmark)) return std::nullopt;  // verify refused it before
      conditions.push_back("landmark(" + t + "," + step.landmark + ")");
    }
  }
  // And its plan with as few guessed roundabouts as the witness allows (they are easier to read).
  text += "#minimize { 1@1,T : junction(T,roundabout), not sensed(T,roundabout) }.\n";
  if (!anchored) {
    text += "hv_follows";
    for (std::size_t i = 0; i < conditions.size(); ++i) text += (i ? ", " : " :- ") + conditions[i];
    text += ".\n";
  }
  text += ":- hv_mode(sound), hv_follows.\n";
  text += ":- hv_mode(complete), not hv_follows.\n:- hv_mode(expected), not hv_follows.\n";
  text += "hv_violated :- hv_viol(_).\n:- hv_mode(complete), not hv_violated.\n";

  // hv_viol(I) :- body of integrity constraint I.
  ir::Program violations;
  for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
    const ConstraintStatement& constraint = problem.constraints()[i];
    if (!isIntegrityConstraint(constraint)) continue;
    ir::Statement rule = constraint.statement;
    ir::Atom head;
    head.predicate = Symbol::intern("hv_viol");
    head.args.push_back(ir::Term::integer(static_cast<std::int64_t>(i)));
    head.range = constraint.range;
    rule.as<ir::Rule>().head.kind = ir::HeadKind::Disjunction;
    rule.as<ir::Rule>().head.disjuncts = {ir::Literal::ofAtom(head)};
    violations.statements.push_back(std::move(rule));
  }
  if (!violations.statements.empty()) {
    backend::EmitResult emitted = backend::emit(violations, problem.besideKbEmitOptions(), diagnostics);
    if (!emitted.ok) return std::nullopt;
    text += emitted.text;
  }
  return program;
}

}  // namespace humanav::planner
