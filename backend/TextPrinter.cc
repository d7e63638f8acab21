// Prints lowered IR as text of one target family. The lowering has already rewritten what the
// family cannot say; what is left and still unprintable is reported here, never printed wrongly.
#include <fmt/format.h>

#include <algorithm>

#include "backend/EmitContext.h"
#include "ir/Printer.h"
#include "ir/ProgramText.h"

namespace humanav::backend::detail {

using namespace ir;

namespace {

// Binding strength of term operators, clingo's order (lowest first). Intervals and pools bind least.
int precedence(const Term& t) {
  switch (t.kind) {
    case TermKind::Interval: return 0;
    case TermKind::Pool: return 9;  // always printed in its own parentheses
    case TermKind::Binary:
      switch (t.binary_op) {
        case BinaryOp::BitOr: return 1;
        case BinaryOp::BitXor: return 2;
        case BinaryOp::BitAnd: return 3;
        case BinaryOp::Add:
        case BinaryOp::Sub: return 4;
        case BinaryOp::Mul:
        case BinaryOp::Div:
        case BinaryOp::Mod: return 5;
        case BinaryOp::Pow: return 6;
      }
      return 6;
    case TermKind::Unary: return t.unary_op == UnaryOp::Absolute ? 8 : 7;
    case TermKind::Integer: return t.value < 0 ? 7 : 8;
    default: return 8;
  }
}

std::string_view binaryText(BinaryOp op) { return ir::spelling(op); }

std::string_view compareText(CompareOp op, Family family) {
  // ASP-Core-2 spells inequality <> (the standard's own token); the others take !=.
  return op == CompareOp::Ne && family == Family::Core2 ? "<>" : ir::spelling(op);
}

std::string_view aggregateText(AggregateFunction f) { return ir::spelling(f); }

std::string_view builtinText(BuiltinKind k) { return ir::spelling(k); }

// Strings go through the one function that writes values as program text (ir/ProgramText.h).
std::string quote(std::string_view s, Family family, EmitContext& context, SourceRange range) {
  std::string why;
  auto style =
      family == Family::Clingo ? ir::programtext::StringStyle::Clingo : ir::programtext::StringStyle::NoEscapes;
  if (std::optional<std::string> text = ir::programtext::quoteString(s, style, &why)) return *text;
  context.notExpressible(range, "a string with a quote, backslash, line break, control byte or NUL", why);
  return "\"\"";
}

class Printer {
 public:
  explicit Printer(EmitContext& context) : context_(context), family_(context.family) {}

  std::string term(const Term& t) {
    switch (t.kind) {
      case TermKind::Integer:
        // Classic DLV's integers are 0..#maxint (DLV2 and clingo read negative ones).
        if (t.value < 0 && context_.options.target == Dialect::Dlv) refuse(t.range, "a negative integer");
        return std::to_string(t.value);
      case TermKind::String: return quote(t.name.str(), family_, context_, t.range);
      case TermKind::Constant: return name(t.name, t.range);
      case TermKind::Variable: return variable(t.name);
      case TermKind::Anonymous: return "_";
      case TermKind::Function:
        if (!t.name.empty() && t.name.str()[0] >= 'A' && t.name.str()[0] <= 'Z' &&
            context_.options.target != Dialect::Dlv2)
          refuse(t.range, fmt::format("the function name {} (a variable)", t.name.str()));
        if (t.args.empty()) return name(t.name, t.range);
        return fmt::format("{}({})", name(t.name, t.range), arguments(t.args));
      case TermKind::Tuple:
        if (family_ != Family::Clingo) refuse(t.range, "a tuple term '(a,b)'");
        return t.args.size() == 1 ? fmt::format("({},)", term(t.args[0])) : fmt::format("({})", terms(t.args));
      case TermKind::Unary: {
        const Term& a = t.args[0];
        if (t.unary_op == UnaryOp::Absolute) {
          if (family_ != Family::Clingo) refuse(t.range, "the absolute value '|X|'");
          return fmt::format("|{}|", term(a));
        }
        if (t.unary_op == UnaryOp::BitNot && family_ != Family::Clingo) refuse(t.range, "bitwise '~'");
        if (t.unary_op == UnaryOp::Minus && context_.options.target == Dialect::Dlv)
          refuse(t.range, "a unary minus (DLV's integers are 0..#maxint)");
        std::string inner = term(a);
        if (precedence(a) < 8) inner = "(" + inner + ")";
        return std::string(t.unary_op == UnaryOp::Minus ? "-" : "~") + inner;
      }
      case TermKind::Binary: {
        if (family_ != Family::Clingo) {
          if (t.binary_op == BinaryOp::Pow) refuse(t.range, "the power operator '**'");
          if (t.binary_op == BinaryOp::BitAnd || t.binary_op == BinaryOp::BitOr || t.binary_op == BinaryOp::BitXor)
            refuse(t.range, "bitwise operators");
          if (t.binary_op == BinaryOp::Mod && context_.options.target != Dialect::Dlv2)
            refuse(t.range, "the modulo operator '\\'");
        }
        int p = precedence(t);
        bool right_assoc = t.binary_op == BinaryOp::Pow;
        std::string lhs = term(t.args[0]);
        std::string rhs = term(t.args[1]);
        int pl = precedence(t.args[0]);
        int pr = precedence(t.args[1]);
        if (pl < p || (right_assoc && pl == p)) lhs = "(" + lhs + ")";
        if (pr < p || (!right_assoc && pr == p) || (t.args[1].kind == TermKind::Integer && t.args[1].value < 0))
          rhs = "(" + rhs + ")";
        return lhs + std::string(binaryText(t.binary_op)) + rhs;
      }
      case TermKind::Interval: {
        std::string lo = term(t.args[0]);
        std::string hi = term(t.args[1]);
        if (precedence(t.args[0]) == 0) lo = "(" + lo + ")";
        if (precedence(t.args[1]) == 0) hi = "(" + hi + ")";
        return lo + ".." + hi;
      }
      // A pool keeps its parentheses wherever it stands: `X = (a;b)` unparenthesised is the body
      // `X = a; b`, `#count{...} = 2;3` does not parse. Only the sole argument of a function or an
      // atom may drop them (see arguments()).
      case TermKind::Pool: return "(" + poolInner(t) + ")";
      case TermKind::External:
        if (family_ != Family::Clingo) refuse(t.range, "an external function '@f(...)'");
        return fmt::format("@{}({})", t.name.str(), arguments(t.args));
      case TermKind::Supremum:
        if (family_ != Family::Clingo) refuse(t.range, "#sup");
        return "#sup";
      case TermKind::Infimum:
        if (family_ != Family::Clingo) refuse(t.range, "#inf");
        return "#inf";
      case TermKind::MaxInt:
        if (family_ == Family::Dlv) return "#maxint";
        // Without `#maxint = N.` the bound came from DLV's command line, which the text cannot say.
        if (!context_.maxint) refuse(t.range, "'#maxint' without a '#maxint = N.' declaration");
        if (family_ == Family::Core2 && context_.maxint) return std::to_string(*context_.maxint);
        return context_.maxint_constant;
    }
    return "";
  }

  // The alternatives of a pool, without the parentheses. Inside `( ... )` an alternative `1,2` is
  // the tuple (1,2), and a 1-tuple keeps its own parentheses: `((a,);b)`.
  std::string poolInner(const Term& t) {
    if (family_ != Family::Clingo) refuse(t.range, "a pool 'p(1;2)'");
    std::vector<std::string> parts;
    for (const Term& a : t.args)
      parts.push_back(a.kind == TermKind::Tuple && a.name.empty() && a.args.size() > 1 ? terms(a.args) : term(a));
    return fmt::format("{}", fmt::join(parts, ";"));
  }

  // Whether a pool may stand bare as the only argument: `p(1;2)` means `p((1;2))`, but
  // `p(1,2;3,4)` would pool whole argument lists where `p((1,2;3,4))` pools tuples.
  static bool bareArgumentPool(const Term& t) {
    return std::none_of(t.args.begin(), t.args.end(),
                        [](const Term& a) { return a.kind == TermKind::Tuple && a.name.empty() && a.args.size() > 1; });
  }

  // Terms separated by ',' (tuples, aggregate element tuples): every pool in its parentheses.
  std::string terms(const std::vector<Term>& ts) {
    std::vector<std::string> parts;
    parts.reserve(ts.size());
    for (const Term& t : ts) parts.push_back(term(t));
    return fmt::format("{}", fmt::join(parts, ","));
  }

  // The argument list of an atom or a function term, where a sole pool may stand bare.
  std::string arguments(const std::vector<Term>& ts) {
    if (ts.size() == 1 && ts[0].kind == TermKind::Pool && bareArgumentPool(ts[0])) return poolInner(ts[0]);
    return terms(ts);
  }

  std::string atom(const Atom& a) {
    std::string out = a.classical_negation ? "-" : "";
    std::string_view n = a.predicate.str();
    // DLV and DLV2 read `Q.` and `"a b" :- c.` as atoms; clingo and ASP-Core-2 read a variable or a
    // string there, so the predicate gets a lowercase name (EmitResult::renamed_predicates).
    if (!n.empty() && (n[0] == '"' || (n[0] >= 'A' && n[0] <= 'Z')) && context_.options.target != Dialect::Dlv2 &&
        family_ != Family::Dlv)
      out += context_.predicateSpelling(n);
    else
      out += name(a.predicate, a.range);
    if (!a.args.empty()) out += "(" + arguments(a.args) + ")";
    return out;
  }

  std::string literal(const Literal& l) {
    std::string out;
    if (l.sign == NafSign::Not) out = "not ";
    if (l.sign == NafSign::NotNot) {
      if (family_ != Family::Clingo) refuse(l.range, "double negation 'not not'");
      out = "not not ";
    }
    switch (l.kind) {
      case LiteralKind::Atom: out += atom(l.atom); break;
      case LiteralKind::Comparison:
        out += fmt::format("{} {} {}", term(l.comparison.lhs), compareText(l.comparison.op, family_),
                           term(l.comparison.rhs));
        break;
      case LiteralKind::Builtin:
        if (family_ != Family::Dlv) refuse(l.range, fmt::format("the DLV built-in '{}'", builtinText(l.builtin.kind)));
        out += fmt::format("{}({})", builtinText(l.builtin.kind), terms(l.builtin.args));
        break;
      case LiteralKind::Aggregate: out += aggregate(l.aggregate, l.range); break;
      case LiteralKind::Boolean:
        if (family_ != Family::Clingo) refuse(l.range, l.boolean ? "#true" : "#false");
        out += l.boolean ? "#true" : "#false";
        break;
    }
    if (l.conditional) {
      if (family_ != Family::Clingo) refuse(l.range, "a conditional literal 'l : c'");
      out += " :";
      if (!l.condition.empty()) out += " " + conjunction(l.condition);
    }
    return out;
  }

  // Literals joined by ',' (conditions: no conditional literal can occur inside them).
  std::string conjunction(const std::vector<Literal>& ls) {
    std::vector<std::string> parts;
    parts.reserve(ls.size());
    for (const Literal& l : ls) parts.push_back(literal(l));
    return fmt::format("{}", fmt::join(parts, ", "));
  }

  // A rule body: after a conditional literal clingo needs ';', or the next literal joins its condition.
  std::string body(const std::vector<Literal>& ls) {
    std::string out;
    for (std::size_t i = 0; i < ls.size(); ++i) {
      if (i > 0) out += ls[i - 1].conditional ? "; " : ", ";
      out += literal(ls[i]);
    }
    return out;
  }

  std::string guardLeft(const std::optional<Guard>& g) {
    return g ? fmt::format("{} {} ", term(g->term), compareText(g->op, family_)) : std::string();
  }
  std::string guardRight(const std::optional<Guard>& g) {
    return g ? fmt::format(" {} {}", compareText(g->op, family_), term(g->term)) : std::string();
  }

  std::string aggregate(const Aggregate& a, SourceRange range) {
    if (a.function == AggregateFunction::SumPlus && family_ != Family::Clingo) refuse(range, "the aggregate #sum+");
    if (a.function == AggregateFunction::Times && family_ != Family::Dlv) refuse(range, "the aggregate #times");
    std::vector<std::string> elements;
    // A body `{ p(1..3); not q }` counts literals; as `#count{p(1..3) : p(1..3)}` the two
    // intervals would expand independently, so clingo gets the set of literals back.
    bool literal_set = family_ == Family::Clingo && a.function == AggregateFunction::Count && !a.elements.empty() &&
                       std::all_of(a.elements.begin(), a.elements.end(), isLiteralForm);
    if (literal_set) {
      for (const AggregateElement& e : a.elements) elements.push_back(literal(e.condition[0]));
      return fmt::format("{}{{{}}}{}", guardLeft(a.left), fmt::join(elements, "; "), guardRight(a.right));
    }
    for (const AggregateElement& e : a.elements) {
      std::string text = terms(e.tuple);
      if (!e.condition.empty())
        text += (text.empty() ? ": " : " : ") + conjunction(e.condition);
      else if (text.empty())
        text = ":";
      elements.push_back(text);
    }
    return fmt::format("{}{}{{{}}}{}", guardLeft(a.left), aggregateText(a.function), fmt::join(elements, "; "),
                       guardRight(a.right));
  }

  std::string head(const Head& h) {
    switch (h.kind) {
      case HeadKind::None: return "";
      case HeadKind::Disjunction: {
        bool conditional = false;
        for (const Literal& l : h.disjuncts) conditional = conditional || l.conditional;
        std::string_view sep = family_ == Family::Dlv ? " v " : (conditional ? "; " : " | ");
        std::vector<std::string> parts;
        for (const Literal& l : h.disjuncts) {
          // Only clingo has comparison heads; the lowering turns them into body literals elsewhere.
          if (l.kind == LiteralKind::Comparison && family_ != Family::Clingo) refuse(l.range, "a comparison in a head");
          parts.push_back(literal(l));
        }
        return fmt::format("{}", fmt::join(parts, sep));
      }
      case HeadKind::Choice: {
        if (family_ == Family::Dlv) refuse(h.range, "a choice rule '{...}'");
        std::vector<std::string> parts;
        for (const ChoiceElement& c : h.choices) {
          std::string text;
          if (c.comparison) {
            if (family_ != Family::Clingo) refuse(c.range, "a comparison as a choice element");
            text = fmt::format("{} {} {}", term(c.comparison->lhs), compareText(c.comparison->op, family_),
                               term(c.comparison->rhs));
          } else {
            text = atom(c.atom);
          }
          if (!c.condition.empty()) text += " : " + conjunction(c.condition);
          parts.push_back(text);
        }
        return fmt::format("{}{{{}}}{}", guardLeft(h.left), fmt::join(parts, "; "), guardRight(h.right));
      }
      case HeadKind::Aggregate: {
        if (family_ != Family::Clingo) refuse(h.range, "an aggregate in a rule head");
        std::vector<std::string> parts;
        for (const HeadAggregateElement& e : h.head_aggregate_elements) {
          std::string text = terms(e.tuple) + " : " + literal(e.literal);
          if (!e.condition.empty()) text += " : " + conjunction(e.condition);
          parts.push_back(text);
        }
        return fmt::format("{}{}{{{}}}{}", guardLeft(h.left), aggregateText(h.function), fmt::join(parts, "; "),
                           guardRight(h.right));
      }
    }
    return "";
  }

  std::string weight(const Term& w, const std::optional<Term>& level, const std::vector<Term>& tuple, bool dlv) {
    if (dlv) return fmt::format("[{}:{}]", term(w), level ? term(*level) : std::string());
    std::string out = term(w);
    if (level) out += "@" + term(*level);
    for (const Term& t : tuple) out += "," + term(t);
    return out;
  }

  std::string statement(const Statement& s) {
    switch (s.kind) {
      case StatementKind::Rule: {
        const Rule& r = s.as<Rule>();
        std::string h = head(r.head);
        if (r.head.kind == HeadKind::None)
          return r.body.empty() ? std::string(family_ == Family::Clingo ? ":- #true." : ":- .")
                                : ":- " + body(r.body) + ".";
        return r.body.empty() ? h + "." : h + " :- " + body(r.body) + ".";
      }
      case StatementKind::WeakConstraint: {
        const WeakConstraint& w = s.as<WeakConstraint>();
        bool dlv = family_ == Family::Dlv;
        std::string b = body(w.body);
        if (dlv) return fmt::format(":~ {}. {}", b, weight(w.weight, w.level, {}, true));
        return fmt::format(":~ {}. [{}]", b, weight(w.weight, w.level, w.terms, false));
      }
      case StatementKind::Optimize: {
        const Optimize& o = s.as<Optimize>();
        std::vector<std::string> parts;
        for (const Optimize::Element& e : o.elements) {
          std::string text = weight(e.weight, e.level, e.terms, false);
          if (!e.condition.empty()) text += " : " + conjunction(e.condition);
          parts.push_back(text);
        }
        return fmt::format("{}{{{}}}.", o.maximize ? "#maximize" : "#minimize", fmt::join(parts, "; "));
      }
      case StatementKind::Query: return atom(s.as<Query>().atom) + "?";
      case StatementKind::Show: {
        const Show& sh = s.as<Show>();
        switch (sh.kind) {
          case ShowKind::All: return "#show.";
          case ShowKind::Signature: {
            std::string_view n = sh.predicate.str();
            bool respell = !n.empty() && (n[0] == '"' || (n[0] >= 'A' && n[0] <= 'Z')) &&
                           context_.options.target != Dialect::Dlv2 && family_ != Family::Dlv;
            return fmt::format("#show {}{}/{}.", sh.classical_negation ? "-" : "",
                               respell ? context_.predicateSpelling(n) : std::string(n), sh.arity);
          }
          case ShowKind::Term:
            return sh.body.empty() ? fmt::format("#show {}.", term(sh.term))
                                   : fmt::format("#show {} : {}.", term(sh.term), conjunction(sh.body));
        }
        return "";
      }
      case StatementKind::Const: {
        const Const& c = s.as<Const>();
        std::string_view modifier = family_ != Family::Clingo               ? ""  // DLV has no modifiers
                                    : c.modifier == ConstModifier::Default  ? " [default]"
                                    : c.modifier == ConstModifier::Override ? " [override]"
                                                                            : "";
        return fmt::format("#const {} = {}.{}", c.name.str(), term(c.value), modifier);
      }
      case StatementKind::MaxInt:
        if (family_ == Family::Dlv) return fmt::format("#maxint = {}.", s.as<MaxIntDecl>().value);
        return fmt::format("#const {} = {}.", context_.maxint_constant, s.as<MaxIntDecl>().value);
      case StatementKind::Include: {
        const Include& i = s.as<Include>();
        return i.system ? fmt::format("#include <{}>.", i.path) : fmt::format("#include \"{}\".", i.path);
      }
      case StatementKind::Program: {
        const ProgramPart& p = s.as<ProgramPart>();
        std::vector<std::string> params;
        for (Symbol sym : p.params) params.emplace_back(sym.str());
        return params.empty() ? fmt::format("#program {}.", p.name.str())
                              : fmt::format("#program {}({}).", p.name.str(), fmt::join(params, ","));
      }
      case StatementKind::External: {
        const ExternalDecl& e = s.as<ExternalDecl>();
        std::string out = "#external " + atom(e.atom);
        if (!e.body.empty()) out += " : " + conjunction(e.body);
        out += ".";
        if (e.value) out += " [" + term(*e.value) + "]";
        return out;
      }
      case StatementKind::Heuristic: {
        const HeuristicDecl& h = s.as<HeuristicDecl>();
        std::string out = "#heuristic " + atom(h.atom);
        if (!h.body.empty()) out += " : " + conjunction(h.body);
        out += ". [" + term(h.weight);
        if (h.priority) out += "@" + term(*h.priority);
        return out + "," + term(h.modifier) + "]";
      }
      case StatementKind::Defined:
      case StatementKind::ProjectSignature: {
        const SignatureDecl& d = s.as<SignatureDecl>();
        return fmt::format("#{} {}{}/{}.", s.kind == StatementKind::Defined ? "defined" : "project",
                           d.classical_negation ? "-" : "", d.predicate.str(), d.arity);
      }
      case StatementKind::ProjectAtom: {
        const ProjectAtom& p = s.as<ProjectAtom>();
        return "#project " + atom(p.atom) + (p.body.empty() ? "" : " : " + conjunction(p.body)) + ".";
      }
      case StatementKind::Edge: {
        const EdgeDecl& e = s.as<EdgeDecl>();
        std::vector<std::string> parts;
        for (const auto& [u, v] : e.edges) parts.push_back(fmt::format("({},{})", term(u), term(v)));
        return fmt::format("#edge {}{}.", fmt::join(parts, "; "), e.body.empty() ? "" : " : " + conjunction(e.body));
      }
      case StatementKind::Script: {
        const Script& sc = s.as<Script>();
        return fmt::format("#script ({}){}#end.", sc.language.str(), sc.code);
      }
    }
    return "";
  }

 private:
  void refuse(SourceRange range, const std::string& construct) { context_.notExpressible(range, construct); }

  static bool clingoOnlySpelling(std::string_view s) {
    return !s.empty() && (s[0] == '_' || s.find('\'') != std::string_view::npos);
  }

  // clingo allows primes and leading underscores in names; DLV and ASP-Core-2 do not. Predicate
  // and constant names are what the answer sets show, so they cannot be renamed.
  std::string name(Symbol s, SourceRange range) {
    if (family_ != Family::Clingo && clingoOnlySpelling(s.str()))
      refuse(range, fmt::format("the name '{}' (a prime or a leading '_')", s.str()));
    return std::string(s.str());
  }

  // Variables are local to their statement: a primed `X'` is renamed (`X_prime`), never refused.
  std::string variable(Symbol s) {
    std::string text(s.str());
    if (family_ == Family::Clingo || !clingoOnlySpelling(text)) return text;
    std::string out;
    if (text[0] == '_') out = "U";
    for (char c : text) out += c == '\'' ? std::string("_prime") : std::string(1, c);
    return out;
  }

  EmitContext& context_;
  Family family_;
};

}  // namespace

std::string printStatement(const Statement& statement, EmitContext& context) {
  return Printer(context).statement(statement);
}
std::string printTerm(const Term& term, EmitContext& context) { return Printer(context).term(term); }
std::string printLiteral(const Literal& literal, EmitContext& context) { return Printer(context).literal(literal); }

}  // namespace humanav::backend::detail
