#include "ir/Verifier.h"

#include <fmt/format.h>

namespace humanav::ir {

namespace {

class Verifier {
 public:
  Verifier(const SourceManager& sources, std::vector<std::string>& problems) : sources_(sources), problems_(problems) {}

  void statement(const Statement& s, std::size_t index) {
    where_ = fmt::format("statement {} ({})", index + 1, statementKindName(s.kind));
    if (!s.range.valid()) fail("has no source range");
    else if (s.range.file > sources_.size()) fail("range names an unknown buffer");
    else if (s.range.end < s.range.begin || s.range.end > sources_.buffer(s.range.file).text.size())
      fail("range lies outside its buffer");
    if (!kindMatches(s)) {
      fail("kind does not match its data");
      return;
    }
    switch (s.kind) {
      case StatementKind::Rule: rule(s.as<Rule>()); break;
      case StatementKind::WeakConstraint: {
        const WeakConstraint& w = s.as<WeakConstraint>();
        literals(w.body);
        term(w.weight);
        if (w.dlv_style && !w.terms.empty()) fail("a DLV-style weak constraint carries tuple terms");
        break;
      }
      case StatementKind::Optimize:
        for (const auto& e : s.as<Optimize>().elements) {
          term(e.weight);
          literals(e.condition);
        }
        break;
      case StatementKind::Query: atom(s.as<Query>().atom); break;
      case StatementKind::Show: {
        const Show& sh = s.as<Show>();
        if (sh.kind == ShowKind::Signature && sh.predicate.empty()) fail("#show signature without a name");
        literals(sh.body);
        break;
      }
      case StatementKind::Const:
        if (s.as<Const>().name.empty()) fail("#const without a name");
        break;
      default: break;
    }
  }

 private:
  static bool kindMatches(const Statement& s) {
    switch (s.kind) {
      case StatementKind::Rule: return std::holds_alternative<Rule>(s.data);
      case StatementKind::WeakConstraint: return std::holds_alternative<WeakConstraint>(s.data);
      case StatementKind::Optimize: return std::holds_alternative<Optimize>(s.data);
      case StatementKind::Query: return std::holds_alternative<Query>(s.data);
      case StatementKind::Show: return std::holds_alternative<Show>(s.data);
      case StatementKind::Const: return std::holds_alternative<Const>(s.data);
      case StatementKind::MaxInt: return std::holds_alternative<MaxIntDecl>(s.data);
      case StatementKind::Include: return std::holds_alternative<Include>(s.data);
      case StatementKind::Program: return std::holds_alternative<ProgramPart>(s.data);
      case StatementKind::External: return std::holds_alternative<ExternalDecl>(s.data);
      case StatementKind::Heuristic: return std::holds_alternative<HeuristicDecl>(s.data);
      case StatementKind::Defined:
      case StatementKind::ProjectSignature: return std::holds_alternative<SignatureDecl>(s.data);
      case StatementKind::ProjectAtom: return std::holds_alternative<ProjectAtom>(s.data);
      case StatementKind::Edge: return std::holds_alternative<EdgeDecl>(s.data);
      case StatementKind::Script: return std::holds_alternative<Script>(s.data);
    }
    return false;
  }

  void rule(const Rule& r) {
    switch (r.head.kind) {
      case HeadKind::None:
        if (!r.head.disjuncts.empty() || !r.head.choices.empty()) fail("a constraint has head elements");
        break;
      case HeadKind::Disjunction:
        if (r.head.disjuncts.empty()) fail("a disjunctive head is empty");
        for (const Literal& l : r.head.disjuncts) {
          if (l.kind != LiteralKind::Atom && l.kind != LiteralKind::Boolean && l.kind != LiteralKind::Comparison)
            fail("a head disjunct is not an atom or a comparison");
          literal(l);
        }
        break;
      case HeadKind::Choice:
        for (const ChoiceElement& c : r.head.choices) {
          if (c.comparison) {
            term(c.comparison->lhs);
            term(c.comparison->rhs);
          } else {
            atom(c.atom);
          }
          literals(c.condition);
        }
        break;
      case HeadKind::Aggregate:
        for (const HeadAggregateElement& e : r.head.head_aggregate_elements) literal(e.literal);
        break;
    }
    literals(r.body);
  }

  void literals(const std::vector<Literal>& ls) {
    for (const Literal& l : ls) literal(l);
  }

  void literal(const Literal& l) {
    if (++depth_ > kMaxDepth) {
      fail("nesting deeper than the verifier's limit");
      --depth_;
      return;
    }
    switch (l.kind) {
      case LiteralKind::Atom: atom(l.atom); break;
      case LiteralKind::Comparison:
        term(l.comparison.lhs);
        term(l.comparison.rhs);
        break;
      case LiteralKind::Builtin: builtin(l.builtin); break;
      case LiteralKind::Aggregate: aggregate(l.aggregate); break;
      case LiteralKind::Boolean: break;
    }
    if (!l.conditional && !l.condition.empty()) fail("a condition on a literal that is not conditional");
    literals(l.condition);
    --depth_;
  }

  void aggregate(const Aggregate& a) {
    if (!a.left && !a.right) fail("an aggregate without a guard");
    for (const AggregateElement& e : a.elements) {
      for (const Term& t : e.tuple) term(t);
      literals(e.condition);
    }
  }

  void builtin(const Builtin& b) {
    std::size_t expected = 0;
    switch (b.kind) {
      case BuiltinKind::Int: expected = 1; break;
      case BuiltinKind::Succ:
      case BuiltinKind::Prec: expected = 2; break;
      default: expected = 3; break;
    }
    if (b.args.size() != expected) fail(fmt::format("a built-in has {} arguments, expected {}", b.args.size(), expected));
    for (const Term& t : b.args) term(t);
  }

  void atom(const Atom& a) {
    if (a.predicate.empty()) fail("an atom without a predicate name");
    for (const Term& t : a.args) term(t);
  }

  void term(const Term& t) {
    if (++depth_ > kMaxDepth) {
      fail("nesting deeper than the verifier's limit");
      --depth_;
      return;
    }
    std::size_t n = t.args.size();
    switch (t.kind) {
      case TermKind::Integer:
      case TermKind::Anonymous:
      case TermKind::Supremum:
      case TermKind::Infimum:
      case TermKind::MaxInt:
        if (n) fail("a leaf term has arguments");
        break;
      case TermKind::Constant:
      case TermKind::Variable:
        if (t.name.empty()) fail("a constant or variable without a name");
        if (n) fail("a leaf term has arguments");
        break;
      case TermKind::String:
        if (n) fail("a string has arguments");
        break;
      case TermKind::Function:
      case TermKind::External:
        if (t.name.empty()) fail("a function term without a name");
        break;
      case TermKind::Unary:
        if (n != 1) fail("a unary term needs one argument");
        break;
      case TermKind::Binary:
      case TermKind::Interval:
        if (n != 2) fail("a binary term or interval needs two arguments");
        break;
      case TermKind::Pool:
        if (n < 2) fail("a pool needs at least two alternatives");
        break;
      case TermKind::Tuple: break;
    }
    for (const Term& a : t.args) term(a);
    --depth_;
  }

  void fail(const std::string& what) { problems_.push_back(where_ + ": " + what); }

  static constexpr int kMaxDepth = 100000;
  const SourceManager& sources_;
  std::vector<std::string>& problems_;
  std::string where_;
  int depth_ = 0;
};

}  // namespace

std::vector<std::string> verifyProgram(const Program& program, const SourceManager& sources) {
  std::vector<std::string> problems;
  Verifier v(sources, problems);
  for (std::size_t i = 0; i < program.statements.size(); ++i) v.statement(program.statements[i], i);
  return problems;
}

}  // namespace humanav::ir
