#include "backend/EmitContext.h"

#include <fmt/format.h>

#include <cctype>
#include <functional>
#include <limits>

#include "ir/Visitor.h"

namespace humanav::backend::detail {

using namespace ir;

Family familyOf(Dialect target) {
  switch (target) {
    case Dialect::Dlv: return Family::Dlv;
    case Dialect::Dlv2:
    case Dialect::Core2: return Family::Core2;
    case Dialect::Auto:
    case Dialect::Clingo: break;
  }
  return Family::Clingo;
}

NameTable::NameTable(const Program& program) {
  for (const Statement& s : program.statements) {
    visit(
        s,
        [&](const Term& t) {
          if (t.kind == TermKind::Constant || t.kind == TermKind::Function || t.kind == TermKind::External)
            used_.insert(std::string(t.name.str()));
        },
        [&](const Atom& a) {
          used_.insert(std::string(a.predicate.str()));
          signatures_.insert(
              {std::string(a.classical_negation ? "-" : "") + std::string(a.predicate.str()), a.arity()});
        });
    if (s.kind == StatementKind::Const) used_.insert(std::string(s.as<Const>().name.str()));
    if (s.kind == StatementKind::Show && s.as<Show>().kind == ShowKind::Signature)
      used_.insert(std::string(s.as<Show>().predicate.str()));
  }
  // Names the emitters print themselves.
  used_.insert("maxint");
}

std::string NameTable::freshPredicate(const std::string& base) {
  std::string name = base;
  for (int n = 2; used_.count(name); ++n) name = fmt::format("{}_{}", base, n);
  used_.insert(name);
  invented_ = true;
  return name;
}

void VariableNames::reserveFrom(const Term& term) {
  if (term.kind == TermKind::Variable) used_.insert(std::string(term.name.str()));
  for (const Term& a : term.args) reserveFrom(a);
}

void VariableNames::reserveFrom(const Literal& literal) {
  visit(literal, Occurrence{}, [&](const Term& t) {
    if (t.kind == TermKind::Variable) used_.insert(std::string(t.name.str()));
  });
}

void VariableNames::reserveFrom(const std::vector<Literal>& literals) {
  for (const Literal& l : literals) reserveFrom(l);
}

Term VariableNames::fresh(const std::string& prefix) {
  for (int n = 1;; ++n) {
    std::string name = fmt::format("{}{}", prefix, n);
    if (used_.insert(name).second) return Term::variable(Symbol::intern(name));
  }
}

// ---------------------------------------------------------------- context

EmitContext::EmitContext(const Program& p, const EmitOptions& o, DiagnosticEngine& d)
    : program(p), options(o), family(familyOf(o.target)), diagnostics(d), names(p) {
  for (const Statement& s : p.statements) {
    if (s.kind == StatementKind::MaxInt && !maxint) maxint = s.as<MaxIntDecl>().value;
    if (s.kind == StatementKind::Const) {
      const Const& c = s.as<Const>();
      // The first definition wins unless a later one overrides (clingo's rule).
      std::string name(c.name.str());
      if (!constants.count(name) || c.modifier == ConstModifier::Override) constants[name] = c.value;
    }
  }
  if (!maxint && o.maxint) maxint = *o.maxint;
  // `maxint` is reserved in the name table, so a program constant of that name forces a fresh one.
  maxint_constant = constants.count("maxint") ? names.freshPredicate("maxint") : "maxint";
}

std::string EmitContext::predicateSpelling(std::string_view original) {
  std::string key(original);
  auto it = renamed_predicates.find(key);
  if (it != renamed_predicates.end()) return it->second;
  // `Strategic` -> `strategic`, `"kevin alone"` -> `kevin_alone`; fresh if the program uses it.
  std::string base;
  for (char c : original) {
    if (c == '"') continue;
    base += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  if (base.empty() || !std::isalpha(static_cast<unsigned char>(base[0]))) base = "p_" + base;
  base[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(base[0])));
  std::string name = names.freshPredicate(base);
  renamed_predicates.emplace(key, name);
  return name;
}

std::string EmitContext::targetName() const {
  switch (options.target) {
    case Dialect::Dlv: return "DLV";
    case Dialect::Dlv2: return "DLV2";
    case Dialect::Core2: return "ASP-Core-2";
    default: return "clingo";
  }
}

std::uint32_t EmitContext::lineOf(SourceRange range) const {
  if (!range.valid()) return 0;
  return diagnostics.sources().presumedBegin(range).line;
}

void EmitContext::notExpressible(SourceRange range, const std::string& construct, const std::string& hint) {
  failed = true;
  if (!range.valid()) range = current;
  std::uint32_t line = lineOf(range);
  std::string where = line ? fmt::format(" (line {})", line) : std::string();
  Diagnostic& d = diagnostics.report(DiagId::NotExpressible, range,
                                     fmt::format("{}{} cannot be expressed in {}", construct, where, targetName()));
  if (!hint.empty()) d.note(hint);
}

// ---------------------------------------------------------------- term utilities

void appendVariables(const Term& term, std::vector<Symbol>& out) {
  if (term.kind == TermKind::Variable) {
    bool seen = false;
    for (Symbol s : out) seen = seen || s == term.name;
    if (!seen) out.push_back(term.name);
  }
  for (const Term& a : term.args) appendVariables(a, out);
}

void appendVariables(const Literal& literal, std::vector<Symbol>& out) {
  visit(literal, Occurrence{}, [&](const Term& t) {
    if (t.kind == TermKind::Variable) {
      bool seen = false;
      for (Symbol s : out) seen = seen || s == t.name;
      if (!seen) out.push_back(t.name);
    }
  });
}

std::vector<Symbol> globalVariables(const std::vector<Literal>& body) {
  std::vector<Symbol> out;
  // The variables of aggregate elements and conditional literals are local to them.
  visit(body, Occurrence{}, [&](const Term& t, const Occurrence& o) {
    if (!o.local && t.kind == TermKind::Variable) appendVariables(t, out);
  });
  return out;
}

bool containsKind(const Term& term, TermKind kind) {
  if (term.kind == kind) return true;
  for (const Term& a : term.args)
    if (containsKind(a, kind)) return true;
  return false;
}

bool containsAnonymous(const Literal& literal) {
  bool found = false;
  visit(literal, Occurrence{}, [&](const Term& t) { found = found || t.kind == TermKind::Anonymous; });
  return found;
}

Term atomAsTerm(const Atom& atom) {
  Term t = atom.args.empty() ? Term::constant(atom.predicate, atom.range)
                             : Term::function(atom.predicate, atom.args, atom.range);
  return atom.classical_negation ? Term::unary(UnaryOp::Minus, std::move(t), atom.range) : t;
}

bool isLiteralForm(const AggregateElement& e) {
  return e.tuple.size() == 1 && e.condition.size() == 1 && e.condition[0].kind == LiteralKind::Atom &&
         !e.condition[0].conditional && e.tuple[0] == atomAsTerm(e.condition[0].atom);
}

namespace {
bool checkedOp(BinaryOp op, std::int64_t a, std::int64_t b, std::int64_t& out) {
  switch (op) {
    case BinaryOp::Add: return !__builtin_add_overflow(a, b, &out);
    case BinaryOp::Sub: return !__builtin_sub_overflow(a, b, &out);
    case BinaryOp::Mul: return !__builtin_mul_overflow(a, b, &out);
    case BinaryOp::Div:  // clingo truncates toward zero, as C++ does; division by zero is undefined
      if (b == 0 || (a == std::numeric_limits<std::int64_t>::min() && b == -1)) return false;
      out = a / b;
      return true;
    case BinaryOp::Mod:
      if (b == 0 || (a == std::numeric_limits<std::int64_t>::min() && b == -1)) return false;
      out = a % b;
      return true;
    case BinaryOp::BitAnd: out = a & b; return true;
    case BinaryOp::BitOr: out = a | b; return true;
    case BinaryOp::BitXor: out = a ^ b; return true;
    case BinaryOp::Pow: break;  // rarely ground in practice; left to the solver
  }
  return false;
}
}  // namespace

std::optional<std::int64_t> evaluate(const Term& term) {
  switch (term.kind) {
    case TermKind::Integer: return term.value;
    case TermKind::Unary: {
      auto v = evaluate(term.args[0]);
      if (!v) return std::nullopt;
      if (term.unary_op == UnaryOp::Minus && *v != std::numeric_limits<std::int64_t>::min()) return -*v;
      if (term.unary_op == UnaryOp::Absolute && *v != std::numeric_limits<std::int64_t>::min())
        return *v < 0 ? -*v : *v;
      if (term.unary_op == UnaryOp::BitNot) return ~*v;
      return std::nullopt;
    }
    case TermKind::Binary: {
      auto a = evaluate(term.args[0]);
      auto b = evaluate(term.args[1]);
      std::int64_t out = 0;
      if (a && b && checkedOp(term.binary_op, *a, *b, out)) return out;
      return std::nullopt;
    }
    default: return std::nullopt;
  }
}

Term substituteConstants(const Term& term, const std::map<std::string, Term>& constants) {
  if (term.kind == TermKind::Constant) {
    auto it = constants.find(std::string(term.name.str()));
    if (it != constants.end()) {
      Term value = it->second;
      value.range = term.range;
      return value;
    }
    return term;
  }
  Term copy = term;
  for (Term& a : copy.args) a = substituteConstants(a, constants);
  return copy;
}

}  // namespace humanav::backend::detail
