#include "ir/Printer.h"

#include <fmt/format.h>

#include <charconv>

namespace humanav::ir {

std::string_view spelling(BinaryOp op) {
  switch (op) {
    case BinaryOp::Add: return "+";
    case BinaryOp::Sub: return "-";
    case BinaryOp::Mul: return "*";
    case BinaryOp::Div: return "/";
    case BinaryOp::Mod: return "\\";
    case BinaryOp::Pow: return "**";
    case BinaryOp::BitAnd: return "&";
    case BinaryOp::BitOr: return "?";
    case BinaryOp::BitXor: return "^";
  }
  return "?";
}

std::string_view spelling(CompareOp op) {
  switch (op) {
    case CompareOp::Eq: return "=";
    case CompareOp::Ne: return "!=";
    case CompareOp::Lt: return "<";
    case CompareOp::Le: return "<=";
    case CompareOp::Gt: return ">";
    case CompareOp::Ge: return ">=";
  }
  return "?";
}

std::string_view spelling(AggregateFunction f) {
  switch (f) {
    case AggregateFunction::Count: return "#count";
    case AggregateFunction::Sum: return "#sum";
    case AggregateFunction::SumPlus: return "#sum+";
    case AggregateFunction::Min: return "#min";
    case AggregateFunction::Max: return "#max";
    case AggregateFunction::Times: return "#times";
  }
  return "#?";
}

std::string_view spelling(BuiltinKind k) {
  switch (k) {
    case BuiltinKind::Int: return "#int";
    case BuiltinKind::Succ: return "#succ";
    case BuiltinKind::Prec: return "#prec";
    case BuiltinKind::Mod: return "#mod";
    case BuiltinKind::Absdiff: return "#absdiff";
    case BuiltinKind::Rand: return "#rand";
    case BuiltinKind::Plus: return "+";
    case BuiltinKind::Times: return "*";
  }
  return "#?";
}

namespace {

std::string escapeString(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string join(const std::vector<Term>& terms, std::string_view sep = ",") {
  std::string out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (i) out += sep;
    out += dumpTerm(terms[i]);
  }
  return out;
}

std::string joinLiterals(const std::vector<Literal>& literals) {
  std::string out;
  for (std::size_t i = 0; i < literals.size(); ++i) {
    if (i) out += ", ";
    out += dumpLiteral(literals[i]);
  }
  return out;
}

std::string dumpAtom(const Atom& a) {
  std::string out = a.classical_negation ? "-" : "";
  out += a.predicate.str();
  if (!a.args.empty()) out += "(" + join(a.args) + ")";
  return out;
}

std::string dumpGuards(const std::optional<Guard>& left, const std::string& middle, const std::optional<Guard>& right) {
  std::string out;
  if (left) out += dumpTerm(left->term) + " " + std::string(spelling(left->op)) + " ";
  out += middle;
  if (right) out += " " + std::string(spelling(right->op)) + " " + dumpTerm(right->term);
  return out;
}

std::string dumpElement(const std::vector<Term>& tuple, const std::vector<Literal>& condition) {
  std::string out = join(tuple);
  out += ":";
  out += joinLiterals(condition);
  return out;
}

std::string dumpBody(const std::vector<Literal>& body) { return body.empty() ? "" : " :- " + joinLiterals(body); }

std::string dumpHead(const Head& h) {
  switch (h.kind) {
    case HeadKind::None: return "";
    case HeadKind::Disjunction: {
      std::string out;
      for (std::size_t i = 0; i < h.disjuncts.size(); ++i) {
        if (i) out += " | ";
        out += dumpLiteral(h.disjuncts[i]);
      }
      return out;
    }
    case HeadKind::Choice: {
      std::string inner = "{";
      for (std::size_t i = 0; i < h.choices.size(); ++i) {
        if (i) inner += "; ";
        const auto& cmp = h.choices[i].comparison;
        inner += cmp ? dumpTerm(cmp->lhs) + std::string(spelling(cmp->op)) + dumpTerm(cmp->rhs)
                     : dumpAtom(h.choices[i].atom);
        if (!h.choices[i].condition.empty()) inner += ":" + joinLiterals(h.choices[i].condition);
      }
      inner += "}";
      return dumpGuards(h.left, inner, h.right);
    }
    case HeadKind::Aggregate: {
      std::string inner = std::string(spelling(h.function)) + "{";
      for (std::size_t i = 0; i < h.head_aggregate_elements.size(); ++i) {
        const HeadAggregateElement& e = h.head_aggregate_elements[i];
        if (i) inner += "; ";
        inner += join(e.tuple) + ":" + dumpLiteral(e.literal);
        if (!e.condition.empty()) inner += ":" + joinLiterals(e.condition);
      }
      inner += "}";
      return dumpGuards(h.left, inner, h.right);
    }
  }
  return "";
}

std::string dumpWeight(const Term& weight, const std::optional<Term>& level, const std::vector<Term>& terms) {
  std::string out = dumpTerm(weight);
  if (level) out += "@" + dumpTerm(*level);
  for (const Term& t : terms) out += "," + dumpTerm(t);
  return out;
}

}  // namespace

std::string dumpTerm(const Term& t) {
  switch (t.kind) {
    case TermKind::Integer: return std::to_string(t.value);
    case TermKind::String: return "\"" + escapeString(t.name.str()) + "\"";
    case TermKind::Constant:
    case TermKind::Variable: return std::string(t.name.str());
    case TermKind::Anonymous: return "_";
    case TermKind::Function: return std::string(t.name.str()) + (t.args.empty() ? "" : "(" + join(t.args) + ")");
    case TermKind::Tuple: return "(" + join(t.args) + (t.args.size() == 1 ? ",)" : ")");
    case TermKind::Unary:
      switch (t.unary_op) {
        case UnaryOp::Minus: return "-(" + dumpTerm(t.args.at(0)) + ")";
        case UnaryOp::Absolute: return "|" + dumpTerm(t.args.at(0)) + "|";
        case UnaryOp::BitNot: return "~(" + dumpTerm(t.args.at(0)) + ")";
      }
      return "?";
    case TermKind::Binary:
      return "(" + dumpTerm(t.args.at(0)) + std::string(spelling(t.binary_op)) + dumpTerm(t.args.at(1)) + ")";
    case TermKind::Interval: return "(" + dumpTerm(t.args.at(0)) + ".." + dumpTerm(t.args.at(1)) + ")";
    case TermKind::Pool: return "(" + join(t.args, ";") + ")";
    case TermKind::External: return "@" + std::string(t.name.str()) + "(" + join(t.args) + ")";
    case TermKind::Supremum: return "#sup";
    case TermKind::Infimum: return "#inf";
    case TermKind::MaxInt: return "#maxint";
  }
  return "?";
}

void appendTerm(std::string& out, const Term& t) {
  switch (t.kind) {
    case TermKind::Integer: {
      char digits[24];
      auto [end, error] = std::to_chars(digits, digits + sizeof digits, t.value);
      (void)error;  // 24 characters hold every 64-bit integer
      out.append(digits, end);
      return;
    }
    case TermKind::Constant:
    case TermKind::Variable: out += t.name.str(); return;
    case TermKind::String: {
      std::string_view text = t.name.str();
      out += '"';
      if (text.find_first_of("\"\\\n") == std::string_view::npos) {
        out += text;
      } else {
        out += escapeString(text);
      }
      out += '"';
      return;
    }
    case TermKind::Function:
      out += t.name.str();
      if (t.args.empty()) return;
      out += '(';
      for (std::size_t i = 0; i < t.args.size(); ++i) {
        if (i) out += ',';
        appendTerm(out, t.args[i]);
      }
      out += ')';
      return;
    default: out += dumpTerm(t); return;
  }
}

std::string dumpLiteral(const Literal& l) {
  std::string out;
  if (l.sign == NafSign::Not) out = "not ";
  if (l.sign == NafSign::NotNot) out = "not not ";
  switch (l.kind) {
    case LiteralKind::Atom: out += dumpAtom(l.atom); break;
    case LiteralKind::Comparison:
      out += dumpTerm(l.comparison.lhs) + std::string(spelling(l.comparison.op)) + dumpTerm(l.comparison.rhs);
      break;
    case LiteralKind::Builtin: out += std::string(spelling(l.builtin.kind)) + "(" + join(l.builtin.args) + ")"; break;
    case LiteralKind::Aggregate: {
      std::string inner = std::string(spelling(l.aggregate.function)) + "{";
      for (std::size_t i = 0; i < l.aggregate.elements.size(); ++i) {
        if (i) inner += "; ";
        inner += dumpElement(l.aggregate.elements[i].tuple, l.aggregate.elements[i].condition);
      }
      inner += "}";
      out += dumpGuards(l.aggregate.left, inner, l.aggregate.right);
      break;
    }
    case LiteralKind::Boolean: out += l.boolean ? "#true" : "#false"; break;
  }
  if (l.conditional) out += ":" + joinLiterals(l.condition);
  return out;
}

std::string dumpStatement(const Statement& s) {
  std::string kind(statementKindName(s.kind));
  switch (s.kind) {
    case StatementKind::Rule: {
      const Rule& r = s.as<Rule>();
      std::string head = dumpHead(r.head);
      return kind + " " + head +
             (head.empty() ? ":-" + (r.body.empty() ? "" : " " + joinLiterals(r.body)) : dumpBody(r.body)) + ".";
    }
    case StatementKind::WeakConstraint: {
      const WeakConstraint& w = s.as<WeakConstraint>();
      return kind + " :~ " + joinLiterals(w.body) + ". [" + dumpWeight(w.weight, w.level, w.terms) + "]" +
             (w.dlv_style ? " (dlv)" : "");
    }
    case StatementKind::Optimize: {
      const Optimize& o = s.as<Optimize>();
      std::string out = kind + (o.maximize ? " #maximize{" : " #minimize{");
      for (std::size_t i = 0; i < o.elements.size(); ++i) {
        if (i) out += "; ";
        out += dumpWeight(o.elements[i].weight, o.elements[i].level, o.elements[i].terms) + ":" +
               joinLiterals(o.elements[i].condition);
      }
      return out + "}.";
    }
    case StatementKind::Query: return kind + " " + dumpAtom(s.as<Query>().atom) + "?";
    case StatementKind::Show: {
      const Show& sh = s.as<Show>();
      if (sh.kind == ShowKind::All) return kind + " #show.";
      if (sh.kind == ShowKind::Signature)
        return fmt::format("{} #show {}{}/{}.", kind, sh.classical_negation ? "-" : "", sh.predicate.str(), sh.arity);
      return kind + " #show " + dumpTerm(sh.term) + (sh.body.empty() ? "" : " : " + joinLiterals(sh.body)) + ".";
    }
    case StatementKind::Const: {
      const Const& c = s.as<Const>();
      std::string mod = c.modifier == ConstModifier::Default    ? " [default]"
                        : c.modifier == ConstModifier::Override ? " [override]"
                                                                : "";
      return fmt::format("{} #const {} = {}.{}", kind, c.name.str(), dumpTerm(c.value), mod);
    }
    case StatementKind::MaxInt: return fmt::format("{} #maxint = {}.", kind, s.as<MaxIntDecl>().value);
    case StatementKind::Include: {
      const Include& inc = s.as<Include>();
      return kind + (inc.system ? " #include <" + inc.path + ">." : " #include \"" + escapeString(inc.path) + "\".");
    }
    case StatementKind::Program: {
      const ProgramPart& p = s.as<ProgramPart>();
      std::string params;
      for (std::size_t i = 0; i < p.params.size(); ++i) params += (i ? "," : "") + std::string(p.params[i].str());
      return kind + " #program " + std::string(p.name.str()) + (params.empty() ? "" : "(" + params + ")") + ".";
    }
    case StatementKind::External: {
      const ExternalDecl& e = s.as<ExternalDecl>();
      return kind + " #external " + dumpAtom(e.atom) + (e.body.empty() ? "" : " : " + joinLiterals(e.body)) + "." +
             (e.value ? " [" + dumpTerm(*e.value) + "]" : "");
    }
    case StatementKind::Heuristic: {
      const HeuristicDecl& h = s.as<HeuristicDecl>();
      return kind + " #heuristic " + dumpAtom(h.atom) + (h.body.empty() ? "" : " : " + joinLiterals(h.body)) + ". [" +
             dumpTerm(h.weight) + (h.priority ? "@" + dumpTerm(*h.priority) : "") + "," + dumpTerm(h.modifier) + "]";
    }
    case StatementKind::Defined:
    case StatementKind::ProjectSignature: {
      const SignatureDecl& d = s.as<SignatureDecl>();
      return fmt::format("{} {} {}{}/{}.", kind, s.kind == StatementKind::Defined ? "#defined" : "#project",
                         d.classical_negation ? "-" : "", d.predicate.str(), d.arity);
    }
    case StatementKind::ProjectAtom: {
      const ProjectAtom& p = s.as<ProjectAtom>();
      return kind + " #project " + dumpAtom(p.atom) + (p.body.empty() ? "" : " : " + joinLiterals(p.body)) + ".";
    }
    case StatementKind::Edge: {
      const EdgeDecl& e = s.as<EdgeDecl>();
      std::string out = kind + " #edge ";
      for (std::size_t i = 0; i < e.edges.size(); ++i)
        out += (i ? "; (" : "(") + dumpTerm(e.edges[i].first) + "," + dumpTerm(e.edges[i].second) + ")";
      return out + (e.body.empty() ? "" : " : " + joinLiterals(e.body)) + ".";
    }
    case StatementKind::Script: {
      const Script& sc = s.as<Script>();
      return fmt::format("{} #script ({}) <{} bytes> #end.", kind, sc.language.str(), sc.code.size());
    }
  }
  return kind;
}

std::string dumpProgram(const Program& program) {
  std::string out;
  for (const Statement& s : program.statements) {
    out += dumpStatement(s);
    out += '\n';
  }
  return out;
}

}  // namespace humanav::ir
