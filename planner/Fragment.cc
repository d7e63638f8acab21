#include "planner/Fragment.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "ir/Visitor.h"
#include "kb/Schema.h"

namespace humanav::planner {
namespace {

using Signature = std::pair<std::string, std::size_t>;

std::string display(const ir::Atom& atom) { return fmt::format("{}/{}", atom.predicate.str(), atom.arity()); }

// Constraints say which plans are allowed; the horizon, the road and the handbook's own machinery
// come from elsewhere. A constraint file that defines `step(4).` adds a junction past the one the
// expected sequence covers, one that defines `sensed(2,roundabout).` tells the car a roundabout is
// there, and one that defines `stage/1` rewires the pose. Refused at the head atom. (A fact step(N)
// with N inside the horizon changes nothing and is let through.)
bool refuseKbInputs(const ir::Statement& statement, const FragmentOptions& options, DiagnosticEngine& diagnostics) {
  bool ok = true;
  const bool is_fact = statement.kind == ir::StatementKind::Rule && statement.as<ir::Rule>().isFact();
  ir::forEachAtom(statement, [&](const ir::Atom& atom, bool in_head, bool) {
    if (!in_head || statement.kind == ir::StatementKind::External) return;
    std::string_view name = atom.predicate.str();
    if (name == "step" && atom.arity() == 1 && is_fact && !atom.classical_negation &&
        atom.args[0].kind == ir::TermKind::Integer && atom.args[0].value >= 1 &&
        atom.args[0].value <= options.horizon_steps)
      return;
    const bool horizon = (name == "step" && atom.arity() == 1) || (name == "start" && atom.arity() == 3);
    const ir::PredicateSignature* signature =
        options.builtin_kb ? kb::Schema::builtin().lookup(name, atom.arity()) : nullptr;
    if (!horizon && (!signature || signature->role == ir::PredicateRole::Output)) return;
    ok = false;
    std::string what = display(atom);
    if (horizon) {
      diagnostics
          .report(DiagId::KbInputDefined, atom.range,
                  fmt::format("the constraints define '{}', which the planner gives the knowledge base from the "
                              "horizon",
                              what))
          .note(
              "constraints say which plans are allowed and cannot add junctions or move the start: choose "
              "the horizon with --horizon N and write requirements on the junctions 1..N");
    } else if (signature->role == ir::PredicateRole::Input) {
      diagnostics
          .report(
              DiagId::KbInputDefined, atom.range,
              fmt::format("the constraints state a fact about the road, '{}', that only the scenario reports", what))
          .note("move the fact to a --scenario file (drive: an event); constraints say which plans are allowed");
    } else {
      diagnostics
          .report(DiagId::KbInputDefined, atom.range,
                  fmt::format("the constraints define '{}', one of the knowledge base's internal predicates", what))
          .note(
              "constraints may read the knowledge base's outputs (cross_left/1, junction/2, take_exit/2, ...) "
              "but not define its inputs or internals");
    }
  });
  return ok;
}

class FragmentChecker {
 public:
  FragmentChecker(const FragmentOptions& options, DiagnosticEngine& diagnostics)
      : options_(options), diagnostics_(diagnostics) {}

  FragmentResult run(const ir::Program& program) {
    for (const auto& statement : program.statements) {
      result_.ok = refuseKbInputs(statement, options_, diagnostics_) && result_.ok;
      checkStatement(statement);
    }
    checkStratified(program);
    return result_;
  }

 private:
  // Reports one statement outside the fragment: an error, or with --allow-outside-fragment a warning
  // and an entry of `outside` (verify and gate then say the meaning is not proven).
  Diagnostic& outside(const ir::Statement& statement, SourceRange where, std::string message) {
    Diagnostic& d = diagnostics_.report(DiagId::OutsideFragment, where, std::move(message));
    if (options_.allow_outside) {
      d.severity = Severity::Warning;
      auto same = [&](const SourceRange& r) {
        return r.file == statement.range.file && r.begin == statement.range.begin;
      };
      if (std::none_of(result_.outside.begin(), result_.outside.end(), same))
        result_.outside.push_back(statement.range);
    } else {
      result_.ok = false;
    }
    return d;
  }

  bool isKbPredicate(const ir::Atom& atom) const {
    std::string name(atom.predicate.str());
    if (options_.builtin_kb) return kb::Schema::builtin().lookup(name, atom.arity()) != nullptr;
    return options_.kb_defined.count({name, atom.arity()}) > 0;
  }

  void checkStatement(const ir::Statement& statement) {
    switch (statement.kind) {
      case ir::StatementKind::External:
        outside(statement, statement.range,
                "'#external' declares an atom that the solver may switch on or off, outside every plan's rules")
            .note(
                "an external can make a knowledge-base rule or a constraint hold or not at will, on the constrained "
                "and on the expected side alike; write a constraint instead, or a scenario fact for what a sensor "
                "reports");
        return;
      case ir::StatementKind::Edge:
        outside(statement, statement.range, "'#edge' adds acyclicity constraints that the verifier does not model")
            .note("write the order as integrity constraints (':- cross_left(T1), cross_right(T2), T1 >= T2.')");
        return;
      case ir::StatementKind::Heuristic:
        outside(statement, statement.range,
                "'#heuristic' steers the solver's search (with 'true'/'false' modifiers, which plans are found "
                "first, or at all under --heuristic=Domain)")
            .note("plans are a set, not a search order: drop the directive");
        return;
      case ir::StatementKind::ProjectSignature:
      case ir::StatementKind::ProjectAtom:
        outside(statement, statement.range, "'#project' changes which answer sets count as different plans")
            .note("the planner compares plans by their junctions and maneuvers; drop the directive");
        return;
      case ir::StatementKind::Program:
        outside(statement, statement.range,
                "'#program' opens a part that the planner never grounds: the statements after it would be "
                "silently dropped")
            .note("constraints are one program; drop the '#program' line");
        return;
      case ir::StatementKind::WeakConstraint:
      case ir::StatementKind::Optimize:
        outside(statement, statement.range,
                "a preference (weak constraint or #minimize/#maximize) ranks plans; the planner verifies which "
                "plans are possible, and would list every plan unranked")
            .note(
                "write what must hold as an integrity constraint (':- cross_left(1).' instead of ':~ "
                "cross_left(1). [1@1]')");
        return;
      case ir::StatementKind::Rule: checkRule(statement); return;
      default: return;
    }
  }

  void checkRule(const ir::Statement& statement) {
    const ir::Rule& rule = statement.as<ir::Rule>();
    const ir::Head& head = rule.head;
    switch (head.kind) {
      case ir::HeadKind::None: return;  // an integrity constraint: the heart of the fragment
      case ir::HeadKind::Choice:
      case ir::HeadKind::Aggregate:
        if (choiceDefinesKb(head)) {
          outside(statement, head.range,
                  "a choice over a knowledge-base predicate adds plans or facts the handbook does not derive")
              .note("constraints may only read the knowledge base's predicates; require what must hold with ':- ...'");
        } else {
          outside(statement, head.range,
                  "a choice rule guesses atoms of the constraints' own predicates: the verifier would have to try "
                  "every guess")
              .note("define the predicate by a rule (no braces), or write the requirement as ':- ...'");
        }
        return;
      case ir::HeadKind::Disjunction: break;
    }
    if (head.disjuncts.size() != 1) {
      outside(statement, head.range,
              "a disjunctive head guesses between atoms: the verifier covers rules with one head atom")
          .note("write the alternatives as one constraint: ':- not a, not b.' says 'a or b'");
      return;
    }
    const ir::Literal& literal = head.disjuncts.front();
    if (literal.conditional || literal.kind != ir::LiteralKind::Atom) {
      outside(statement, head.range, "a conditional head literal is outside the fragment of rules with one head atom")
          .note("write one rule per instance, or a constraint");
      return;
    }
    const ir::Atom& atom = literal.atom;
    if (isKbPredicate(atom)) {
      if (!options_.builtin_kb) {
        outsideKbDefinition(statement, atom, rule);
        return;
      }
      const ir::PredicateSignature* signature = kb::Schema::builtin().lookup(atom.predicate.str(), atom.arity());
      if (signature && signature->role == ir::PredicateRole::Output) outsideKbDefinition(statement, atom, rule);
      return;  // inputs and internals: [kb-input-defined]
    }
    if (atom.classical_negation) {
      outside(statement, atom.range,
              fmt::format("a classically negated head '-{}' also forbids '{}' wherever it holds: a hidden "
                          "constraint",
                          display(atom), display(atom)))
          .note("name the predicate positively (e.g. 'not_" + std::string(atom.predicate.str()) + "')");
    }
  }

  bool choiceDefinesKb(const ir::Head& head) const {
    for (const auto& element : head.choices)
      if (!element.comparison && isKbPredicate(element.atom)) return true;
    for (const auto& element : head.head_aggregate_elements)
      if (element.literal.kind == ir::LiteralKind::Atom && isKbPredicate(element.literal.atom)) return true;
    return false;
  }

  // `cross_left(1).` forces the maneuver by the handbook's minimality; `detour(1).` switches the
  // handbook's detour rules on where no road is blocked. Both act on the expected side too.
  void outsideKbDefinition(const ir::Statement& statement, const ir::Atom& atom, const ir::Rule& rule) {
    Diagnostic& d =
        outside(statement, atom.range,
                fmt::format("the constraints define '{}', which the knowledge base derives", display(atom)));
    d.note(
        "a rule for a knowledge-base output changes the handbook itself (what it derives, and so the rules that "
        "read it), for the constrained and the expected plans alike; constraints say which plans are allowed");
    if (rule.isFact() && simpleGround(atom) && !atom.classical_negation) {
      // `cross_left(1).` means "the car turns left at 1": the constraint that says so.
      std::string text = fmt::format(":- not {}.", groundText(atom));
      d.note(fmt::format("to require it, write '{}'", text));
      d.fix(statement.range, text);
    }
  }

  static bool simpleGround(const ir::Atom& atom) {
    return std::all_of(atom.args.begin(), atom.args.end(), [](const ir::Term& t) {
      return t.kind == ir::TermKind::Integer || t.kind == ir::TermKind::Constant;
    });
  }

  static std::string groundText(const ir::Atom& atom) {
    std::string text(atom.predicate.str());
    if (atom.args.empty()) return text;
    text += '(';
    for (std::size_t i = 0; i < atom.args.size(); ++i) {
      const ir::Term& t = atom.args[i];
      if (i) text += ',';
      text += t.kind == ir::TermKind::Integer ? std::to_string(t.value) : std::string(t.name.str());
    }
    return text + ')';
  }

  // Negation through recursion among the constraints' own predicates has no unique meaning (zero
  // or several answer sets per plan): the verifier's completeness check evaluates the rules once.
  void checkStratified(const ir::Program& program) {
    std::map<Signature, std::size_t> index;
    struct Edge {
      std::size_t from, to;
      bool negative;
      SourceRange where;
      const ir::Statement* statement;
    };
    std::vector<Edge> edges;
    auto node = [&](const ir::Atom& atom) {
      Signature key{std::string(atom.predicate.str()), atom.arity()};
      auto [it, inserted] = index.emplace(key, index.size());
      return it->second;
    };
    // Own predicates: heads of the constraints' rules.
    for (const auto& statement : program.statements) {
      if (statement.kind != ir::StatementKind::Rule) continue;
      const ir::Rule& rule = statement.as<ir::Rule>();
      if (rule.head.kind != ir::HeadKind::Disjunction) continue;
      for (const auto& literal : rule.head.disjuncts)
        if (literal.kind == ir::LiteralKind::Atom && !isKbPredicate(literal.atom)) node(literal.atom);
    }
    const std::size_t own = index.size();
    for (const auto& statement : program.statements) {
      if (statement.kind != ir::StatementKind::Rule) continue;
      const ir::Rule& rule = statement.as<ir::Rule>();
      if (rule.head.kind != ir::HeadKind::Disjunction) continue;
      std::vector<std::size_t> heads;
      for (const auto& literal : rule.head.disjuncts)
        if (literal.kind == ir::LiteralKind::Atom && !isKbPredicate(literal.atom)) heads.push_back(node(literal.atom));
      if (heads.empty()) continue;
      ir::visit(rule.body, ir::Occurrence{&statement, false, true, false, false},
                [&](const ir::Atom& atom, const ir::Occurrence& where) {
                  Signature key{std::string(atom.predicate.str()), atom.arity()};
                  auto it = index.find(key);
                  if (it == index.end() || it->second >= own) return;
                  for (std::size_t head : heads)
                    edges.push_back({it->second, head, !where.positive || where.local, atom.range, &statement});
                });
    }
    // Tarjan's strongly connected components over the own predicates.
    std::vector<std::vector<std::size_t>> out(own);
    for (std::size_t e = 0; e < edges.size(); ++e) out[edges[e].from].push_back(e);
    std::vector<int> order(own, -1), low(own, 0), component(own, -1);
    std::vector<std::size_t> stack;
    std::vector<bool> on_stack(own, false);
    int counter = 0, components = 0;
    std::function<void(std::size_t)> strong = [&](std::size_t v) {
      order[v] = low[v] = counter++;
      stack.push_back(v);
      on_stack[v] = true;
      for (std::size_t e : out[v]) {
        std::size_t w = edges[e].to;
        if (order[w] < 0) {
          strong(w);
          low[v] = std::min(low[v], low[w]);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], order[w]);
        }
      }
      if (low[v] == order[v]) {
        for (;;) {
          std::size_t w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          component[w] = components;
          if (w == v) break;
        }
        ++components;
      }
    };
    for (std::size_t v = 0; v < own; ++v)
      if (order[v] < 0) strong(v);
    std::set<int> reported;  // one report per strongly connected component
    for (const Edge& edge : edges) {
      if (!edge.negative || component[edge.from] != component[edge.to]) continue;
      if (!reported.insert(component[edge.from]).second) continue;
      outside(*edge.statement, edge.where,
              "negation (or an aggregate) through recursion among the constraints' own predicates: the rules may "
              "have no answer set or several for one plan")
          .note(
              "define each predicate from ones defined before it (stratified), or write the requirement as a "
              "constraint");
    }
  }

  const FragmentOptions& options_;
  DiagnosticEngine& diagnostics_;
  FragmentResult result_;
};

}  // namespace

FragmentResult checkConstraintFragment(const ir::Program& program, const FragmentOptions& options,
                                       DiagnosticEngine& diagnostics) {
  return FragmentChecker(options, diagnostics).run(program);
}

}  // namespace humanav::planner
