#include "planner/Verify.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "backend/ManeuverLowering.h"
#include "frontend/nl/Instruction.h"
#include "ir/ProgramText.h"
#include "planner/Planner.h"
#include "planner/RouteBound.h"
#include "planner/Symbolic.h"
#include "solver/MinimalConflict.h"
#include "solver/Solver.h"

namespace humanav::planner {

std::string_view verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Correct: return "correct";
    case Verdict::UnderConstrained: return "under-constrained";
    case Verdict::OverConstrained: return "over-constrained";
    case Verdict::Wrong: return "wrong";
    case Verdict::Inconsistent: return "inconsistent";
    case Verdict::NotProven: return "not-proven";
  }
  return "wrong";
}

std::string expectedProgram(const ir::ManeuverSequence& expected) {
  std::string text = "#external hv_expect. [free]\n";  // free: switched by assumptions
  // A step anchored at a landmark or a counted feature has no junction of its own: the sequence
  // requires what its lowering requires (as in planner/Symbolic.cc), while hv_expect holds.
  if (frontend::needsPlacement(expected)) {
    std::string unsupported;
    ir::Program lowered = backend::lowerManeuvers(expected, &unsupported);
    if (!unsupported.empty()) return text + ":- hv_expect.\n";  // nothing realises what cannot be written
    ir::Atom guard;
    guard.predicate = Symbol::intern("hv_expect");
    for (ir::Statement& statement : lowered.statements)
      if (statement.kind == ir::StatementKind::Rule)
        statement.as<ir::Rule>().body.push_back(ir::Literal::ofAtom(guard));
    SourceManager scratch;
    DiagnosticEngine quiet(scratch);
    backend::EmitOptions options;
    options.keep_comments = false;
    backend::EmitResult emitted = backend::emit(lowered, options, quiet);
    return text + (emitted.ok ? emitted.text : std::string(":- hv_expect.\n"));
  }
  for (std::size_t i = 0; i < expected.steps.size(); ++i) {
    const ir::ManeuverStep& step = expected.steps[i];
    std::string t = std::to_string(i + 1);
    if (auto predicate = ir::maneuverPredicate(step.action))
      text += ":- hv_expect, not " + std::string(*predicate) + "(" + t + ").\n";
    if (step.action == ir::Action::Exit && step.exit)
      text += ":- hv_expect, not take_exit(" + t + "," + std::to_string(*step.exit) + ").\n";
    if (step.junction != ir::JunctionKind::Unknown)
      text += ":- hv_expect, not junction(" + t + "," + std::string(ir::junctionKindName(step.junction)) + ").\n";
    if (!step.landmark.empty()) {
      // The landmark is a value from the user: only a name of the landmark sort becomes text
      // (verify refuses the rest before it gets here; a library caller that did not gets a
      // constraint that no plan meets, never the text itself).
      ir::Term args[] = {ir::Term::integer(static_cast<std::int64_t>(i + 1)),
                         ir::Term::constant(Symbol::intern(step.landmark))};
      std::optional<std::string> atom;
      if (!ir::programtext::landmarkProblem(step.landmark)) atom = ir::programtext::groundAtomText("landmark", args);
      text += atom ? ":- hv_expect, not " + *atom + ".\n" : std::string(":- hv_expect.\n");
    }
  }
  return text;
}

std::vector<ConflictEntry> findConflict(const Problem& problem, const SourceManager& sources,
                                        DiagnosticEngine& diagnostics) {
  std::vector<ConflictEntry> conflict;
  std::string kb = problem.kbEmitted().text + "\n" + problem.horizonText() + "\n" + inputDefinitions();
  std::vector<std::string> groups;
  for (const auto& constraint : problem.constraints()) groups.push_back(constraint.clingo);
  auto core = solver::minimalConflict(kb + "\n" + problem.scenarioText(), groups, diagnostics);
  if (core && !core->empty()) {
    for (std::size_t index : *core) conflict.push_back(conflictEntry(problem.constraints()[index].range, sources));
    return conflict;
  }
  // KB + scenario alone has no answer set: the sensor facts contradict each other or the KB.
  std::vector<std::string> facts;
  for (const auto& fact : problem.scenarioFacts()) facts.push_back(fact.atom + ".");
  auto fact_core = solver::minimalConflict(kb, facts, diagnostics);
  if (fact_core)
    for (std::size_t index : *fact_core)
      conflict.push_back(conflictEntry(problem.scenarioFacts()[index].range, sources));
  return conflict;
}

ConflictEntry conflictEntry(const SourceRange& range, const SourceManager& sources) {
  ConflictEntry entry;
  PresumedLocation location = sources.presumedBegin(range);
  entry.file = std::string(location.file);
  entry.line = location.line;
  entry.text = std::string(sources.text(range));
  return entry;
}

namespace {

bool contains(const std::vector<Plan>& plans, const Plan& plan) {
  return std::binary_search(plans.begin(), plans.end(), plan, planLess);
}

bool refuseBadLandmarks(const ir::ManeuverSequence& expected, DiagnosticEngine& diagnostics) {
  for (const ir::ManeuverStep& step : expected.steps) {
    if (step.landmark.empty()) continue;
    if (auto problem_text = ir::programtext::landmarkProblem(step.landmark)) {
      diagnostics.report(
          DiagId::ScenarioBadValue, step.range,
          "'" + ir::programtext::displayValue(step.landmark) + "' is not a landmark name: " + *problem_text);
      return false;
    }
  }
  return true;
}

// The verdict when a counterexample (not sound) or a missing plan (not complete) was found.
void judgeWitnesses(VerifyResult& result, bool sound, bool complete, const std::string& sequence) {
  if (complete) {
    result.verdict = Verdict::UnderConstrained;
    result.summary = "the constraints admit a plan that breaks " + sequence;
  } else if (sound) {
    result.verdict = Verdict::OverConstrained;
    result.summary = "the constraints exclude a plan that realises " + sequence;
  } else {
    result.verdict = Verdict::Wrong;
    result.summary = "the constraints admit a plan that breaks " + sequence + " and exclude one that realises it";
  }
}

}  // namespace

std::optional<VerifyResult> verifyByEnumeration(const Problem& problem, const ir::ManeuverSequence& expected,
                                                SourceManager& sources, DiagnosticEngine& diagnostics) {
  if (!refuseBadLandmarks(expected, diagnostics)) return std::nullopt;
  GroundProblem ground(problem, diagnostics);
  ground.addText(expectedProgram(expected));
  if (!ground.ground()) return std::nullopt;

  PlanResult constrained = collectPlans(ground, {"-hv_expect"}, 0, true);
  PlanResult intended = collectPlans(ground, {"hv_expect"}, 0, false);
  if (refuseNotOnePlan(constrained, diagnostics) || refuseNotOnePlan(intended, diagnostics)) return std::nullopt;
  if (constrained.status == solver::SolveStatus::Error || intended.status == solver::SolveStatus::Error ||
      constrained.status == solver::SolveStatus::Unknown || intended.status == solver::SolveStatus::Unknown)
    return std::nullopt;

  VerifyResult result;
  result.enumerated = true;
  result.scope.from = problem.horizon();
  result.scope.to = problem.horizon();
  result.scope.checked_to = problem.horizon();
  result.scope.exact = true;
  result.scope.every_report = false;
  result.scope.scenario = !problem.scenarioFacts().empty();
  result.expected_possible = !intended.plans.empty();
  result.answer_sets = constrained.answer_sets;
  result.expected_plans = intended.plans.size();
  if (constrained.plans.empty()) {
    result.verdict = Verdict::Inconsistent;
    result.conflict = findConflict(problem, sources, diagnostics);
    result.summary = "the constraints have no answer set with the knowledge base";
    if (intended.plans.empty()) result.summary += " (and the expected sequence is impossible in this scenario too)";
    return result;
  }
  // A plan follows a sequence with a counted or landmark step when it is one of its realisations.
  const bool anchored = frontend::needsPlacement(expected);
  for (const auto& plan : constrained.plans)
    if (anchored ? !contains(intended.plans, plan) : !planFollows(plan, expected)) {
      result.counterexample = plan;
      break;
    }
  for (const auto& plan : intended.plans)
    if (!contains(constrained.plans, plan)) {
      result.missing = plan;
      break;
    }
  bool sound = !result.counterexample;
  bool complete = !result.missing;
  std::string sequence = formatManeuverSequence(expected);
  if (sound && complete) {
    result.verdict = Verdict::Correct;
    result.summary = "every answer set follows " + sequence + " and every realisation of it is an answer set";
  } else {
    judgeWitnesses(result, sound, complete, sequence);
  }
  return result;
}

namespace {

// What one solve of the symbolic program found.
struct Found {
  solver::SolveStatus status = solver::SolveStatus::Unknown;
  std::vector<std::string> atoms;  // the shown atoms of the model (Satisfiable)
};

Found solveMode(GroundProblem& ground, std::string_view mode, bool constraint_guards_on,
                const std::vector<std::string>& extra = {}, bool smallest_report = false) {
  std::vector<std::string> assumptions = modeAssumptions(mode);
  const auto& constraints = ground.problem().constraints();
  for (const auto& constraint : constraints) {
    // In the complete mode the integrity constraints are off (their violation is what is sought)
    // and the constraints' own rules on (the violations read what they derive).
    bool on = constraint_guards_on || !isIntegrityConstraint(constraint);
    assumptions.push_back((on ? "" : "-") + constraint.guard);
  }
  assumptions.insert(assumptions.end(), extra.begin(), extra.end());
  solver::SolveOptions options;
  options.model_limit = 1;
  options.text_atoms = true;
  if (smallest_report) options.reasoning = solver::Reasoning::Optimal;
  solver::SolveResult solved = ground.solver().solve(options, assumptions);
  Found found;
  found.status = solved.status;
  if (solved.status == solver::SolveStatus::Satisfiable && !solved.models.empty())
    found.atoms = std::move(solved.models.front().atoms);
  return found;
}

int routeLengthOf(const std::vector<std::string>& atoms) {
  for (const auto& text : atoms)
    if (auto atom = splitAtom(text); atom && atom->predicate == "hv_len" && atom->args.size() == 1)
      return std::atoi(atom->args[0].c_str());
  return 0;
}

// The witness of a model: the plan over its route, the reports the scenario did not make, and
// (for a missing plan) the constraints it violates.
Witness readWitness(const std::vector<std::string>& atoms, const Problem& problem, const SymbolicProgram& program,
                    const SourceManager& sources) {
  Witness witness;
  witness.plan = readPlan(atoms, routeLengthOf(atoms));
  std::set<std::string> scenario;
  for (const auto& fact : problem.scenarioFacts()) scenario.insert(fact.atom);
  for (const auto& text : atoms) {
    auto atom = splitAtom(text);
    if (!atom) continue;
    std::string signature = atom->predicate + "/" + std::to_string(atom->args.size());
    if (std::find(program.shown_inputs.begin(), program.shown_inputs.end(), signature) != program.shown_inputs.end() &&
        !scenario.count(text))
      witness.report.push_back(text);
    if (atom->predicate == "hv_viol" && atom->args.size() == 1) {
      std::size_t index = static_cast<std::size_t>(std::atoll(atom->args[0].c_str()));
      if (index < problem.constraints().size())
        witness.violated.push_back(conflictEntry(problem.constraints()[index].range, sources));
    }
  }
  std::sort(witness.report.begin(), witness.report.end());
  return witness;
}

// The witness on the shortest route: the first length from `from` on where the mode has one.
// Then the smallest sensor report on that route (the optimum of the program's #minimize).
std::optional<Found> shortest(GroundProblem& ground, std::string_view mode, bool guards_on, int from, Found found) {
  int length = routeLengthOf(found.atoms);
  for (int n = from; n < length; ++n) {
    Found shorter = solveMode(ground, mode, guards_on, {"hv_len(" + std::to_string(n) + ")"});
    if (shorter.status == solver::SolveStatus::Satisfiable) {
      length = n;
      found = std::move(shorter);
      break;
    }
    if (shorter.status != solver::SolveStatus::Unsatisfiable) return std::nullopt;
  }
  Found small = solveMode(ground, mode, guards_on, {"hv_len(" + std::to_string(length) + ")"}, true);
  if (small.status == solver::SolveStatus::Satisfiable && !small.atoms.empty()) return small;
  return found;
}

std::int64_t largestScenarioStep(const Problem& problem) {
  std::int64_t largest = 0;
  for (const auto& fact : problem.scenarioFacts())
    if (auto atom = splitAtom(fact.atom); atom && !atom->args.empty())
      largest = std::max<std::int64_t>(largest, std::atoll(atom->args[0].c_str()));
  return largest;
}

// The route bound of the problem's constraints for a sequence reaching `reach` junctions.
RouteBound routeBoundOf(const Problem& problem, const ir::ManeuverSequence& expected, int reach, int cap,
                        const SourceManager& sources) {
  std::vector<const ir::Statement*> statements;
  for (const auto& constraint : problem.constraints()) statements.push_back(&constraint.statement);
  RouteBoundOptions options;
  options.reach = reach;
  options.largest_scenario_step = largestScenarioStep(problem);
  options.builtin_kb = problem.builtinKb();
  options.cap = cap;
  options.landmark_names = static_cast<int>(landmarkNameCount(problem, expected));
  options.sparse_values = scenarioPlacedValues(problem);
  return deriveRouteBound(statements, options, sources);
}

}  // namespace

std::optional<VerifyResult> verify(const Problem& problem, const ir::ManeuverSequence& expected, SourceManager& sources,
                                   DiagnosticEngine& diagnostics, const VerifyOptions& options) {
  if (!refuseBadLandmarks(expected, diagnostics)) return std::nullopt;
  VerifyResult result;
  VerifyScope& scope = result.scope;
  const int reach = std::max<int>(1, static_cast<int>(expected.steps.size()));
  scope.every_report = options.vary_reports;
  scope.scenario = !problem.scenarioFacts().empty();
  for (const SourceRange& range : problem.outsideFragment())
    scope.outside_fragment.push_back(conflictEntry(range, sources));
  if (options.exact_horizon) {
    scope.exact = true;
    scope.from = std::max(*options.exact_horizon, 1);
    scope.to = scope.from;
    scope.checked_to = scope.from;
  } else {
    RouteBound bound = routeBoundOf(problem, expected, reach, options.max_route, sources);
    scope.from = bound.from;
    scope.checked_to = bound.to;
    if (bound.proven)
      scope.to.reset();
    else {
      scope.to = bound.to;
      scope.not_proven = bound.reason;
    }
  }

  auto laid_out = problem.overRouteLengths(scope.from, scope.checked_to, sources, diagnostics);
  if (!laid_out) return std::nullopt;
  auto program = symbolicProgram(*laid_out, expected, options.vary_reports, diagnostics);
  if (!program) return std::nullopt;
  scope.varied = program->varied;
  GroundProblem ground(*laid_out, diagnostics);
  ground.addText(program->text);
  if (!ground.ground()) return std::nullopt;
  auto failed = [](const Found& f) {
    return f.status == solver::SolveStatus::Error || f.status == solver::SolveStatus::Unknown;
  };

  // Sound first: a counterexample is a plan, so the constraints are consistent; only without one
  // is consistency a question of its own. A missing plan realises the sequence, so "is the
  // sequence possible at all" is asked only when there is none.
  Found sound = solveMode(ground, "sound", true);
  if (failed(sound)) return std::nullopt;
  bool consistent = sound.status == solver::SolveStatus::Satisfiable;
  if (!consistent) {
    Found any = solveMode(ground, "consistent", true);
    if (failed(any)) return std::nullopt;
    consistent = any.status == solver::SolveStatus::Satisfiable;
  }
  if (!consistent) {
    Found possible = solveMode(ground, "expected", false);
    if (failed(possible)) return std::nullopt;
    result.expected_possible = possible.status == solver::SolveStatus::Satisfiable;
    result.verdict = Verdict::Inconsistent;
    result.conflict = findConflict(problem, sources, diagnostics);
    result.summary = "the constraints have no answer set with the knowledge base on any route in scope";
    if (!result.expected_possible) result.summary += " (and the expected sequence is impossible there too)";
    return result;
  }
  if (sound.status == solver::SolveStatus::Satisfiable) {
    auto best = shortest(ground, "sound", true, scope.from, std::move(sound));
    if (!best) return std::nullopt;
    result.counterexample_witness = readWitness(best->atoms, *laid_out, *program, sources);
    if (refuseNotOnePlan(result.counterexample_witness->plan, diagnostics)) return std::nullopt;
    result.counterexample = result.counterexample_witness->plan;
  }
  Found complete = solveMode(ground, "complete", false);
  if (failed(complete)) return std::nullopt;
  if (complete.status == solver::SolveStatus::Satisfiable) {
    auto best = shortest(ground, "complete", false, scope.from, std::move(complete));
    if (!best) return std::nullopt;
    result.missing_witness = readWitness(best->atoms, *laid_out, *program, sources);
    if (refuseNotOnePlan(result.missing_witness->plan, diagnostics)) return std::nullopt;
    result.missing = result.missing_witness->plan;
    result.expected_possible = true;
  } else {
    Found possible = solveMode(ground, "expected", false);
    if (failed(possible)) return std::nullopt;
    result.expected_possible = possible.status == solver::SolveStatus::Satisfiable;
  }

  bool sound_ok = !result.counterexample;
  bool complete_ok = !result.missing;
  std::string sequence = formatManeuverSequence(expected);
  if (sound_ok && complete_ok) {
    bool proven = scope.exact || !scope.to;
    proven = proven && scope.outside_fragment.empty();
    result.verdict = proven ? Verdict::Correct : Verdict::NotProven;
    result.summary = proven ? "every plan follows " + sequence + " and every realisation of it is a plan"
                            : "no plan breaks " + sequence + " and no realisation of it is excluded on the routes " +
                                  "checked, but that is not proven for every route";
    if (!result.expected_possible) result.summary += " (no route in scope can realise it: no plan either)";
  } else {
    judgeWitnesses(result, sound_ok, complete_ok, sequence);
  }
  return result;
}

std::optional<bool> removalKeepsPlans(const Problem& problem, const std::vector<std::size_t>& removed,
                                      SourceManager& sources, DiagnosticEngine& diagnostics) {
  const ir::ManeuverSequence nothing;
  RouteBound bound = routeBoundOf(problem, nothing, 1, VerifyOptions{}.max_route, sources);
  if (!bound.proven) return std::nullopt;
  auto laid_out = problem.overRouteLengths(bound.from, bound.to, sources, diagnostics);
  if (!laid_out) return std::nullopt;
  auto program = symbolicProgram(*laid_out, nothing, true, diagnostics);
  if (!program) return std::nullopt;
  std::string text = program->text;
  for (std::size_t i = 0; i < problem.constraints().size(); ++i)
    text += "#external hv_rm(" + std::to_string(i) + "). [free]\n";
  text += "hv_rmv :- hv_viol(I), hv_rm(I).\n:- hv_mode(removal), not hv_rmv.\n";
  GroundProblem ground(*laid_out, diagnostics);
  ground.addText(text);
  if (!ground.ground()) return std::nullopt;
  std::set<std::size_t> gone(removed.begin(), removed.end());
  std::vector<std::string> assumptions = modeAssumptions("removal");
  for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
    bool off = gone.count(i) > 0;
    assumptions.push_back((off ? "-" : "") + problem.constraints()[i].guard);
    assumptions.push_back((off ? "" : "-") + std::string("hv_rm(") + std::to_string(i) + ")");
  }
  solver::SolveOptions options;
  options.model_limit = 1;
  solver::SolveResult solved = ground.solver().solve(options, assumptions);
  if (solved.status == solver::SolveStatus::Unsatisfiable) return true;
  if (solved.status == solver::SolveStatus::Satisfiable) return false;
  return std::nullopt;
}

std::string scopeText(const VerifyScope& scope) {
  std::string routes;
  if (scope.exact)
    routes = "routes of exactly " + std::to_string(scope.from) + " junction" + (scope.from == 1 ? "" : "s") +
             " (--horizon " + std::to_string(scope.from) + ")";
  else if (!scope.to)
    routes = scope.from == 1 ? std::string("routes of any length")
                             : "routes of " + std::to_string(scope.from) + " or more junctions";
  else if (*scope.to == scope.from)
    routes = "routes of " + std::to_string(scope.from) + " junction" + (scope.from == 1 ? "" : "s");
  else
    routes = "routes of " + std::to_string(scope.from) + " to " + std::to_string(*scope.to) + " junctions";
  std::string reports = !scope.every_report ? (scope.scenario ? "the scenario's reports only" : "no sensor report")
                        : scope.scenario    ? "every sensor report that agrees with the scenario"
                                            : "every sensor report";
  return routes + " and " + reports;
}

nlohmann::ordered_json scopeToJson(const VerifyScope& scope) {
  nlohmann::ordered_json horizons;
  horizons["from"] = scope.from;
  horizons["to"] = scope.to ? nlohmann::ordered_json(*scope.to) : nlohmann::ordered_json(nullptr);
  horizons["checked_to"] = scope.checked_to;
  horizons["exact"] = scope.exact;
  nlohmann::ordered_json scenarios;
  scenarios["every_report"] = scope.every_report;
  scenarios["scenario"] = scope.scenario;
  scenarios["varied"] = scope.varied;
  nlohmann::ordered_json j;
  j["horizons"] = horizons;
  j["scenarios"] = scenarios;
  j["text"] = scopeText(scope);
  j["not_proven"] =
      scope.not_proven.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(scope.not_proven);
  j["outside_fragment"] = conflictToJson(scope.outside_fragment);
  return j;
}

std::string verdictLine(const VerifyResult& result) {
  std::string line = std::string(verdictName(result.verdict));
  if (result.verdict == Verdict::NotProven) {
    std::string why = result.scope.outside_fragment.empty()
                          ? "beyond " + std::to_string(result.scope.checked_to) + " junctions"
                          : "for the statements outside the constraint fragment";
    return line + ": correct for " + scopeText(result.scope) + ", not proven " + why;
  }
  if (result.verdict == Verdict::Correct) return line + " for " + scopeText(result.scope);
  const Witness* witness = result.counterexample_witness ? &*result.counterexample_witness
                           : result.missing_witness      ? &*result.missing_witness
                                                         : nullptr;
  if (witness && !result.scope.exact)
    return line + " on a route of " + std::to_string(witness->plan.steps.size()) +
           (witness->plan.steps.size() == 1 ? " junction" : " junctions") + " (checked: " + scopeText(result.scope) +
           ")";
  return line + " (" + scopeText(result.scope) + ")";
}

std::string witnessText(const Witness& witness) {
  std::string out = "on " + std::to_string(witness.plan.steps.size()) +
                    (witness.plan.steps.size() == 1 ? " junction: " : " junctions: ") + planToText(witness.plan);
  out += "\n  sensor report: ";
  if (witness.report.empty()) {
    out += "nothing reported (the kinds of the junctions are the plan's guesses)";
  } else {
    for (std::size_t i = 0; i < witness.report.size(); ++i) out += (i ? ", " : "") + witness.report[i];
  }
  for (const auto& entry : witness.violated) out += "\n  excluded by " + conflictEntryToText(entry);
  return out;
}

nlohmann::ordered_json conflictEntryToJson(const ConflictEntry& entry) {
  nlohmann::ordered_json j;
  j["file"] = entry.file;
  j["line"] = entry.line;
  j["text"] = entry.text;
  return j;
}

nlohmann::ordered_json conflictToJson(const std::vector<ConflictEntry>& entries) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& entry : entries) out.push_back(conflictEntryToJson(entry));
  return out;
}

std::string conflictEntryToText(const ConflictEntry& entry) {
  return entry.file + ":" + std::to_string(entry.line) + ": " + entry.text;
}

nlohmann::ordered_json witnessToJson(const Witness& witness) {
  nlohmann::ordered_json j = planToJson(witness.plan);
  j["route_length"] = witness.plan.steps.size();
  j["report"] = witness.report;
  j["violated"] = conflictToJson(witness.violated);
  return j;
}

nlohmann::ordered_json verifyResultToJson(const VerifyResult& result) {
  nlohmann::ordered_json j;
  j["verdict"] = std::string(verdictName(result.verdict));
  j["scope"] = scopeToJson(result.scope);
  if (result.enumerated) {
    j["answer_sets"] = result.answer_sets;
    j["expected_plans"] = result.expected_plans;
  }
  auto plan = [](const std::optional<Witness>& witness, const std::optional<Plan>& bare) {
    if (witness) return witnessToJson(*witness);
    return bare ? nlohmann::ordered_json(planToJson(*bare)) : nlohmann::ordered_json(nullptr);
  };
  j["counterexample"] = plan(result.counterexample_witness, result.counterexample);
  j["missing"] = plan(result.missing_witness, result.missing);
  j["expected_possible"] = result.expected_possible;
  j["conflict"] = conflictToJson(result.conflict);
  j["summary"] = result.summary;
  return j;
}

std::string verifyResultToText(const VerifyResult& result) {
  std::string out = "verdict: " + verdictLine(result) + "\n";
  out += result.summary + "\n";
  if (result.enumerated)
    out += "answer sets: " + std::to_string(result.answer_sets) +
           ", expected plans: " + std::to_string(result.expected_plans) + "\n";
  if (!result.scope.not_proven.empty() && result.verdict == Verdict::NotProven)
    out += "not proven beyond " + std::to_string(result.scope.checked_to) + " junctions: " + result.scope.not_proven +
           "\n";
  if (!result.scope.outside_fragment.empty()) {
    out += "outside the constraint fragment (let through by --allow-outside-fragment, meaning not proven):\n";
    for (const auto& entry : result.scope.outside_fragment) out += "  " + conflictEntryToText(entry) + "\n";
  }
  if (result.counterexample_witness)
    out += "counterexample (admitted, breaks the sequence) " + witnessText(*result.counterexample_witness) + "\n";
  else if (result.counterexample)
    out += "counterexample (admitted, breaks the sequence): " + planToText(*result.counterexample) + "\n";
  if (result.missing_witness)
    out += "missing (intended, excluded) " + witnessText(*result.missing_witness) + "\n";
  else if (result.missing)
    out += "missing (intended, excluded): " + planToText(*result.missing) + "\n";
  if (!result.conflict.empty()) {
    out += "smallest conflicting set:\n";
    for (const auto& entry : result.conflict) out += "  " + conflictEntryToText(entry) + "\n";
  }
  return out;
}

}  // namespace humanav::planner
