#include "planner/Explain.h"

#include <deque>
#include <map>
#include <set>

#include "planner/Planner.h"

namespace humanav::planner {

namespace {

const Symbol kSupport = Symbol::intern("hv_support");
const Symbol kBody = Symbol::intern("hv_body");

ir::Term atomAsTerm(const ir::Atom& atom) {
  if (atom.args.empty()) return ir::Term::constant(atom.predicate);
  return ir::Term::function(atom.predicate, atom.args);
}

// Names every `_` below `term` (a positive body atom's `_` may then be copied into the head).
void nameAnonymous(ir::Term& term, int& counter) {
  if (term.kind == ir::TermKind::Anonymous) {
    term = ir::Term::variable(Symbol::intern("HvAnon" + std::to_string(counter++)), term.range);
    return;
  }
  for (auto& arg : term.args) nameAnonymous(arg, counter);
}

// hv_support(r, head, hv_body(positive body atoms)) :- body, head [, condition].
ir::Statement supportTwin(const ir::Statement& original, std::size_t index, const ir::Atom& head,
                          std::vector<ir::Literal> body, const std::vector<ir::Literal>& condition) {
  int counter = 0;
  std::vector<ir::Term> positives;
  for (auto& literal : body) {
    if (literal.kind != ir::LiteralKind::Atom || literal.sign != ir::NafSign::None || literal.conditional) continue;
    for (auto& arg : literal.atom.args) nameAnonymous(arg, counter);
    if (!literal.atom.classical_negation) positives.push_back(atomAsTerm(literal.atom));
  }
  body.push_back(ir::Literal::ofAtom(head));
  body.insert(body.end(), condition.begin(), condition.end());
  ir::Atom support;
  support.predicate = kSupport;
  support.args.push_back(ir::Term::integer(static_cast<std::int64_t>(index)));
  support.args.push_back(atomAsTerm(head));
  support.args.push_back(positives.empty() ? ir::Term::constant(kBody) : ir::Term::function(kBody, positives));
  ir::Rule rule;
  rule.head.kind = ir::HeadKind::Disjunction;
  rule.head.disjuncts.push_back(ir::Literal::ofAtom(support));
  rule.body = std::move(body);
  ir::Statement statement;
  statement.kind = ir::StatementKind::Rule;
  statement.data = std::move(rule);
  statement.range = original.range;
  statement.features = original.features;
  return statement;
}

std::string normalise(std::string_view atom) {
  std::string out;
  bool in_string = false;
  for (char c : atom) {
    if (c == '"') in_string = !in_string;
    if (!in_string && c == ' ') continue;
    out += c;
  }
  return out;
}

std::vector<std::string> alternativesAt(ir::JunctionKind kind) {
  if (kind == ir::JunctionKind::Intersection) return {"left", "straight", "right"};
  return {"left", "straight", "right", "u_turn"};
}

std::string maneuverAtomOf(std::string_view word, int step) {
  std::string predicate = word == "left"       ? "cross_left"
                          : word == "straight" ? "cross_straight"
                          : word == "right"    ? "cross_right"
                                               : "u_turn";
  return predicate + "(" + std::to_string(step) + ")";
}

struct Support {
  std::size_t rule = 0;
  std::vector<std::string> body;
};

}  // namespace

ir::Program supportRules(const ir::Program& kb) {
  ir::Program out;
  out.dialect = kb.dialect;
  out.features = kb.features;
  for (std::size_t index = 0; index < kb.statements.size(); ++index) {
    const ir::Statement& statement = kb.statements[index];
    if (statement.kind != ir::StatementKind::Rule) continue;
    const ir::Rule& rule = statement.as<ir::Rule>();
    if (rule.head.kind == ir::HeadKind::Disjunction) {
      for (const auto& disjunct : rule.head.disjuncts)
        if (disjunct.kind == ir::LiteralKind::Atom && !disjunct.atom.classical_negation && !disjunct.conditional)
          out.statements.push_back(supportTwin(statement, index, disjunct.atom, rule.body, {}));
    } else if (rule.head.kind == ir::HeadKind::Choice) {
      for (const auto& choice : rule.head.choices)
        if (!choice.comparison && !choice.atom.classical_negation)
          out.statements.push_back(supportTwin(statement, index, choice.atom, rule.body, choice.condition));
    }
  }
  return out;
}

std::optional<std::vector<PlanExplanation>> explain(const Problem& problem, SourceManager& sources,
                                                    DiagnosticEngine& diagnostics, std::size_t model_limit) {
  backend::EmitOptions emit_options;
  emit_options.target = Dialect::Clingo;
  emit_options.keep_comments = false;
  // The twins are emitted with the handbook, so that its #maxint governs their #int too.
  ir::Program with_twins = problem.kbProgram();
  for (auto& twin : supportRules(problem.kbProgram()).statements) with_twins.statements.push_back(std::move(twin));
  backend::EmitResult twins = backend::emit(with_twins, emit_options, diagnostics);
  if (!twins.ok) return std::nullopt;

  GroundProblem ground(problem, diagnostics);
  ground.replaceKb(&twins);
  ground.keepAtomText();  // the supports are read from the atoms' text
  ground.addText("#show hv_support/3.\n");
  if (!ground.ground()) return std::nullopt;
  PlanResult result = collectPlans(ground, {}, model_limit);
  if (result.status == solver::SolveStatus::Error) return std::nullopt;

  std::map<std::string, const SensorFact*> scenario;
  for (const auto& fact : problem.scenarioFacts()) scenario[normalise(fact.atom)] = &fact;
  const ir::Program& kb = problem.kbProgram();

  std::vector<PlanExplanation> explanations;
  for (std::size_t p = 0; p < result.plans.size(); ++p) {
    const Plan& plan = result.plans[p];
    std::multimap<std::string, Support> supports;  // head atom -> supporting rule instances
    for (const auto& text : result.models[p]) {
      auto atom = splitAtom(text);
      if (!atom || atom->predicate != "hv_support" || atom->args.size() != 3) continue;
      Support support;
      support.rule = static_cast<std::size_t>(std::stoul(atom->args[0]));
      if (auto body = splitAtom(atom->args[2])) support.body = body->args;
      supports.emplace(normalise(atom->args[1]), std::move(support));
    }

    PlanExplanation explanation;
    explanation.plan = plan;
    for (const PlanStep& step : plan.steps) {
      StepExplanation out;
      out.step = step.step;
      out.maneuver = maneuverWord(step);
      std::string t = std::to_string(step.step);
      // Follow supports from the step's own atoms down to the scenario facts.
      std::deque<std::string> queue;
      if (step.maneuver) queue.push_back(maneuverAtomOf(maneuverWord(step), step.step));
      queue.push_back("junction(" + t + "," + std::string(ir::junctionKindName(step.junction)) + ")");
      if (step.exit) queue.push_back("take_exit(" + t + "," + std::to_string(*step.exit) + ")");
      if (step.detour) queue.push_back("detour(" + t + ")");
      std::set<std::string> seen(queue.begin(), queue.end());
      std::set<std::pair<std::size_t, std::string>> rules_seen;
      std::set<std::string> facts_seen;
      const std::size_t own = queue.size();
      for (std::size_t visited = 0; !queue.empty(); ++visited) {
        std::string atom = queue.front();
        queue.pop_front();
        if (auto fact = scenario.find(atom); fact != scenario.end()) {
          if (facts_seen.insert(atom).second) out.sensor_facts.push_back(conflictEntry(fact->second->range, sources));
          continue;
        }
        auto [first, last] = supports.equal_range(atom);
        for (auto it = first; it != last; ++it) {
          const Support& support = it->second;
          // The rules for the step's own atoms are listed; deeper ones are only followed.
          if (visited < own && support.rule < kb.statements.size() && rules_seen.insert({support.rule, atom}).second)
            out.rules.push_back({conflictEntry(kb.statements[support.rule].range, sources), atom});
          for (const auto& body_atom : support.body) {
            std::string next = normalise(body_atom);
            if (seen.insert(next).second) queue.push_back(next);
          }
        }
      }

      // The other maneuvers this junction allows, with the rest of the plan unchanged.
      if (step.maneuver) {
        std::vector<std::string> fixed;
        for (const PlanStep& other : plan.steps) {
          fixed.push_back("junction(" + std::to_string(other.step) + "," +
                          std::string(ir::junctionKindName(other.junction)) + ")");
          if (other.step != step.step && other.maneuver)
            fixed.push_back(maneuverAtomOf(maneuverWord(other), other.step));
        }
        solver::SolveOptions one;
        one.model_limit = 1;
        for (const auto& word : alternativesAt(step.junction)) {
          if (word == out.maneuver) continue;
          Alternative alternative;
          alternative.maneuver = word;
          std::vector<std::string> assumptions = fixed;
          assumptions.push_back(maneuverAtomOf(word, step.step));
          auto solveWith = [&](const std::vector<bool>& on) {
            std::vector<std::string> all = assumptions;
            for (std::size_t i = 0; i < on.size(); ++i)
              all.push_back((on[i] ? "" : "-") + problem.constraints()[i].guard);
            return ground.solver().solve(one, all).status;
          };
          std::vector<bool> on(problem.constraints().size(), true);
          if (solveWith(on) == solver::SolveStatus::Satisfiable) {
            alternative.also_a_plan = true;
          } else if (solveWith(std::vector<bool>(on.size(), false)) == solver::SolveStatus::Unsatisfiable) {
            alternative.excluded_by_kb = true;
          } else {
            for (std::size_t i = 0; i < on.size(); ++i) {
              on[i] = false;
              if (solveWith(on) != solver::SolveStatus::Unsatisfiable) on[i] = true;
            }
            for (std::size_t i = 0; i < on.size(); ++i)
              if (on[i]) alternative.constraints.push_back(conflictEntry(problem.constraints()[i].range, sources));
          }
          out.alternatives.push_back(std::move(alternative));
        }
      }
      explanation.steps.push_back(std::move(out));
    }
    explanations.push_back(std::move(explanation));
  }
  return explanations;
}

nlohmann::ordered_json explanationToJson(const PlanExplanation& explanation) {
  nlohmann::ordered_json j = planToJson(explanation.plan);
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const auto& step : explanation.steps) {
    nlohmann::ordered_json s;
    s["step"] = step.step;
    s["maneuver"] = step.maneuver;
    nlohmann::ordered_json rules = nlohmann::ordered_json::array();
    for (const auto& use : step.rules) {
      nlohmann::ordered_json r = conflictEntryToJson(use.rule);
      r["derives"] = use.instance;
      rules.push_back(r);
    }
    s["kb_rules"] = rules;
    nlohmann::ordered_json facts = nlohmann::ordered_json::array();
    for (const auto& fact : step.sensor_facts) facts.push_back(conflictEntryToJson(fact));
    s["sensor_facts"] = facts;
    nlohmann::ordered_json alternatives = nlohmann::ordered_json::array();
    for (const auto& alternative : step.alternatives) {
      nlohmann::ordered_json a;
      a["maneuver"] = alternative.maneuver;
      if (alternative.also_a_plan)
        a["ruled_out_by"] = "nothing: another plan does it";
      else if (alternative.excluded_by_kb)
        a["ruled_out_by"] = "the knowledge base and the scenario";
      else
        a["ruled_out_by"] = "constraints";
      nlohmann::ordered_json constraints = nlohmann::ordered_json::array();
      for (const auto& entry : alternative.constraints) constraints.push_back(conflictEntryToJson(entry));
      a["constraints"] = constraints;
      alternatives.push_back(a);
    }
    s["alternatives"] = alternatives;
    steps.push_back(s);
  }
  j["explanation"] = steps;
  return j;
}

std::string explanationToText(const PlanExplanation& explanation) {
  std::string out = planToText(explanation.plan) + "\n";
  for (const auto& step : explanation.steps) {
    out += "  step " + std::to_string(step.step) + ": " + step.maneuver + "\n";
    for (const auto& use : step.rules)
      out += "    rule " + conflictEntryToText(use.rule) + "  (derives " + use.instance + ")\n";
    for (const auto& fact : step.sensor_facts) out += "    sensor " + conflictEntryToText(fact) + "\n";
    for (const auto& alternative : step.alternatives) {
      out += "    not " + alternative.maneuver + ": ";
      if (alternative.also_a_plan)
        out += "not ruled out (another plan does it)\n";
      else if (alternative.excluded_by_kb)
        out += "ruled out by the knowledge base and the scenario\n";
      else {
        out += "would violate\n";
        for (const auto& entry : alternative.constraints)
          out += "      constraint " + conflictEntryToText(entry) + "\n";
      }
    }
  }
  return out;
}

}  // namespace humanav::planner
