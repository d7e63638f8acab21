#include "ir/Verifier.h"

#include <fmt/format.h>

#include "ir/Visitor.h"

namespace humanav::ir {

namespace {

class Verifier {
 public:
  Verifier(const SourceManager& sources, std::vector<std::string>& problems) : sources_(sources), problems_(problems) {}

  void statement(const Statement& s, std::size_t index) {
    where_ = fmt::format("statement {} ({})", index + 1, statementKindName(s.kind));
    if (!s.range.valid())
      fail("has no source range");
    else if (s.range.file > sources_.size())
      fail("range names an unknown buffer");
    else if (s.range.end < s.range.begin || s.range.end > sources_.buffer(s.range.file).text.size())
      fail("range lies outside its buffer");
    if (!kindMatches(s)) {
      fail("kind does not match its data");
      return;
    }
    if (s.kind == StatementKind::Rule) head(s.as<Rule>().head);
    if (s.kind == StatementKind::WeakConstraint && s.as<WeakConstraint>().dlv_style &&
        !s.as<WeakConstraint>().terms.empty())
      fail("a DLV-style weak constraint carries tuple terms");
    if (s.kind == StatementKind::Show && s.as<Show>().kind == ShowKind::Signature && s.as<Show>().predicate.empty())
      fail("#show signature without a name");
    if (s.kind == StatementKind::Const && s.as<Const>().name.empty()) fail("#const without a name");
    // The parser bounds nesting (ParseOptions::max_nesting), so the shared walk cannot run deep.
    visit(
        s, [&](const Literal& l) { literal(l); }, [&](const Atom& a) { atom(a); }, [&](const Term& t) { term(t); });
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

  void head(const Head& h) {
    switch (h.kind) {
      case HeadKind::None:
        if (!h.disjuncts.empty() || !h.choices.empty()) fail("a constraint has head elements");
        break;
      case HeadKind::Disjunction:
        if (h.disjuncts.empty()) fail("a disjunctive head is empty");
        for (const Literal& l : h.disjuncts)
          if (l.kind != LiteralKind::Atom && l.kind != LiteralKind::Boolean && l.kind != LiteralKind::Comparison)
            fail("a head disjunct is not an atom or a comparison");
        break;
      case HeadKind::Choice:
      case HeadKind::Aggregate: break;
    }
  }

  // Called for every literal, atom and term node of the statement by ir::visit.
  void literal(const Literal& l) {
    if (!l.conditional && !l.condition.empty()) fail("a condition on a literal that is not conditional");
    if (l.kind == LiteralKind::Aggregate && !l.aggregate.left && !l.aggregate.right)
      fail("an aggregate without a guard");
    if (l.kind == LiteralKind::Builtin) builtin(l.builtin);
  }

  void builtin(const Builtin& b) {
    std::size_t expected = 0;
    switch (b.kind) {
      case BuiltinKind::Int: expected = 1; break;
      case BuiltinKind::Succ:
      case BuiltinKind::Prec: expected = 2; break;
      default: expected = 3; break;
    }
    if (b.args.size() != expected)
      fail(fmt::format("a built-in has {} arguments, expected {}", b.args.size(), expected));
  }

  void atom(const Atom& a) {
    if (a.predicate.empty()) fail("an atom without a predicate name");
  }

  void term(const Term& t) {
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
  }

  void fail(const std::string& what) { problems_.push_back(where_ + ": " + what); }

  const SourceManager& sources_;
  std::vector<std::string>& problems_;
  std::string where_;
};

}  // namespace

std::vector<std::string> verifyProgram(const Program& program, const SourceManager& sources) {
  std::vector<std::string> problems;
  Verifier v(sources, problems);
  for (std::size_t i = 0; i < program.statements.size(); ++i) v.statement(program.statements[i], i);
  return problems;
}

}  // namespace humanav::ir
