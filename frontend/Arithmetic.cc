#include "frontend/Arithmetic.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "ir/Printer.h"

namespace humanav::frontend {

using namespace ir;

namespace {

constexpr std::int64_t kMin = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
// A ground term's possible values are kept exactly up to this many; a larger interval is
// represented by its ends, the values next to them and -1, 0, 1 (where overflow and undefined
// operations happen), which is enough to find every wrap of + - * and every INT_MIN / -1.
constexpr std::size_t kMaxValues = 256;
constexpr int kMaxConstantDepth = 32;  // #const a = b. #const b = a. must not recurse forever

bool inRange(std::int64_t v) { return v >= kMin && v <= kMax; }

// What a term evaluates to, as far as the text says.
struct Value {
  std::vector<std::int64_t> ints;  // the integer values it may have (a pool or interval has several)
  bool symbolic = false;           // some alternative is a constant, string, function or tuple
  bool unknown = false;            // some part depends on a variable, an external call or -c

  void add(std::int64_t v) {
    if (std::find(ints.begin(), ints.end(), v) == ints.end()) ints.push_back(v);
  }
  void merge(const Value& other) {
    for (std::int64_t v : other.ints) add(v);
    symbolic = symbolic || other.symbolic;
    unknown = unknown || other.unknown;
  }
  void cap() {
    if (ints.size() <= kMaxValues) return;
    auto [lo, hi] = std::minmax_element(ints.begin(), ints.end());
    std::int64_t a = *lo, b = *hi;
    ints.clear();
    for (std::int64_t v : {a, a + 1, b - 1, b, std::int64_t(-1), std::int64_t(0), std::int64_t(1)})
      if (v >= a && v <= b) add(v);
  }
};

// clingo's ipow: a negative exponent gives 0 (0 ** negative is undefined and checked before).
bool power(std::int64_t base, std::int64_t exponent, std::int64_t& out) {
  if (exponent < 0) {
    out = 0;
    return true;
  }
  std::int64_t r = 1;
  for (std::int64_t i = 0; i < exponent; ++i) {
    r *= base;
    if (!inRange(r)) return false;
    if (r == 0 || r == 1) break;
    if (r == -1) {
      r = (exponent % 2 == 0) ? 1 : -1;
      break;
    }
  }
  out = r;
  return true;
}

enum class Outcome { Ok, Undefined, Overflow, Crash };

Outcome apply(BinaryOp op, std::int64_t a, std::int64_t b, std::int64_t& out) {
  switch (op) {
    case BinaryOp::Add: out = a + b; break;
    case BinaryOp::Sub: out = a - b; break;
    case BinaryOp::Mul: out = a * b; break;
    case BinaryOp::Div:
    case BinaryOp::Mod:
      if (b == 0) return Outcome::Undefined;
      if (a == kMin && b == -1) return Outcome::Crash;
      // clingo truncates toward zero, as C++ does.
      out = op == BinaryOp::Div ? a / b : a % b;
      break;
    case BinaryOp::Pow:
      if (a == 0 && b < 0) return Outcome::Undefined;
      if (!power(a, b, out)) return Outcome::Overflow;
      break;
    case BinaryOp::BitAnd: out = a & b; break;
    case BinaryOp::BitOr: out = a | b; break;
    case BinaryOp::BitXor: out = a ^ b; break;
  }
  return inRange(out) ? Outcome::Ok : Outcome::Overflow;
}

std::string rangeText() { return fmt::format("[{}, {}]", kMin, kMax); }

class Evaluator {
 public:
  Evaluator(DiagnosticEngine& diagnostics, const std::map<std::string, Term, std::less<>>& constants)
      : diagnostics_(diagnostics), constants_(constants) {}

  // The same, without reporting (for a second look at a term that was reported on already).
  Value evalQuietly(const Term& t) {
    ++quiet_;
    Value v = eval(t);
    --quiet_;
    return v;
  }

  Value eval(const Term& t) {
    Value v;
    switch (t.kind) {
      case TermKind::Integer:
        if (!inRange(t.value)) {
          diagnostics_
              .report(DiagId::IntegerOutOfRange, t.range,
                      fmt::format("the integer {} is outside clingo's 32-bit integers {}", t.value, rangeText()))
              .note(fmt::format("clingo would silently read it as {}; use a number inside the range",
                                static_cast<std::int32_t>(static_cast<std::uint32_t>(t.value))));
          v.unknown = true;
          return v;
        }
        v.add(t.value);
        return v;
      case TermKind::Constant: {
        auto it = constants_.find(t.name.str());
        if (it == constants_.end() || depth_ >= kMaxConstantDepth) {
          v.symbolic = it == constants_.end();  // a constant like `a`; -c may still define it
          v.unknown = it != constants_.end();
          return v;
        }
        // The value was checked where #const defined it: evaluate it silently here.
        ++depth_;
        ++quiet_;
        v = eval(it->second);
        --quiet_;
        --depth_;
        return v;
      }
      case TermKind::String:
      case TermKind::Function:
      case TermKind::Tuple:
      case TermKind::Supremum:
      case TermKind::Infimum:
        for (const Term& a : t.args) eval(a);
        v.symbolic = true;
        return v;
      case TermKind::Variable:
      case TermKind::Anonymous:
      case TermKind::External:
      case TermKind::MaxInt:
        for (const Term& a : t.args) eval(a);
        v.unknown = true;
        return v;
      case TermKind::Unary: return unary(t);
      case TermKind::Binary: return binary(t);
      case TermKind::Interval: return interval(t);
      case TermKind::Pool:
        for (const Term& a : t.args) v.merge(eval(a));
        v.cap();
        return v;
    }
    return v;
  }

 private:
  Value unary(const Term& t) {
    Value a = eval(t.args[0]);
    Value v;
    v.unknown = a.unknown;
    // `-a` is a term of its own in clingo (the symbol a with a minus); `|a|` and `~a` are undefined.
    if (a.symbolic) {
      if (t.unary_op == UnaryOp::Minus)
        v.symbolic = true;
      else
        undefined(t, "'|...|' and '~' need an integer, but this term is not a number");
    }
    for (std::int64_t x : a.ints) {
      std::int64_t r = t.unary_op == UnaryOp::Minus ? -x : t.unary_op == UnaryOp::Absolute ? (x < 0 ? -x : x) : ~x;
      if (!inRange(r)) {
        overflow(t, fmt::format("this arithmetic evaluates to {}, outside clingo's 32-bit integers {}", r, rangeText()),
                 fmt::format("clingo would silently compute {}", kMin));
        v.unknown = true;
        return v;
      }
      v.add(r);
    }
    return v;
  }

  Value binary(const Term& t) {
    Value l = eval(t.args[0]);
    Value r = eval(t.args[1]);
    Value v;
    v.unknown = l.unknown || r.unknown;
    if ((l.symbolic && (!r.ints.empty() || r.symbolic)) || (r.symbolic && !l.ints.empty()))
      undefined(t, "arithmetic needs integers, but an operand here is a constant, a string or a function term");
    for (std::int64_t x : l.ints)
      for (std::int64_t y : r.ints) {
        std::int64_t out = 0;
        switch (apply(t.binary_op, x, y, out)) {
          case Outcome::Ok: v.add(out); break;
          case Outcome::Undefined:
            undefined(t,
                      y == 0 && (t.binary_op == BinaryOp::Div || t.binary_op == BinaryOp::Mod)
                          ? fmt::format("{} by zero is undefined", t.binary_op == BinaryOp::Div ? "division" : "modulo")
                          : std::string("0 raised to a negative power is undefined"));
            break;
          case Outcome::Crash:
            overflow(t,
                     fmt::format("{} {} -1 overflows clingo's 32-bit integers: clingo 5.4.1 dies of SIGFPE on it", kMin,
                                 t.binary_op == BinaryOp::Div ? "/" : "\\"),
                     "the quotient 2147483648 has no 32-bit value; change the operands");
            v.unknown = true;
            return v;
          case Outcome::Overflow: {
            overflow(t,
                     fmt::format("this arithmetic ({} {} {}) leaves clingo's 32-bit integers {}", x,
                                 ir::spelling(t.binary_op), y, rangeText()),
                     "clingo would silently wrap the result around; compute with smaller numbers");
            v.unknown = true;
            return v;
          }
        }
        if (v.ints.size() > 4 * kMaxValues) v.cap();
      }
    v.cap();
    return v;
  }

  Value interval(const Term& t) {
    Value lo = eval(t.args[0]);
    Value hi = eval(t.args[1]);
    Value v;
    v.unknown = lo.unknown || hi.unknown;
    if (lo.symbolic || hi.symbolic) undefined(t, "the bounds of an interval must be integers");
    for (std::int64_t a : lo.ints)
      for (std::int64_t b : hi.ints) {
        if (b == kMax && a <= b) {
          overflow(t,
                   fmt::format("an interval ending at {} never ends in clingo 5.4.1: its counter wraps around", kMax),
                   fmt::format("end the interval at {} or below", kMax - 1));
          v.unknown = true;
          return v;
        }
        if (b - a + 1 > static_cast<std::int64_t>(kMaxValues)) {
          for (std::int64_t x : {a, a + 1, b - 1, b, std::int64_t(-1), std::int64_t(0), std::int64_t(1)})
            if (x >= a && x <= b) v.add(x);
        } else {
          for (std::int64_t x = a; x <= b; ++x) v.add(x);
        }
      }
    v.cap();
    return v;
  }

  void overflow(const Term& t, std::string message, std::string note) {
    if (quiet_ > 0) return;
    diagnostics_.report(DiagId::IntegerOverflow, t.range, std::move(message)).note(std::move(note));
  }
  void undefined(const Term& t, const std::string& what) {
    if (quiet_ > 0) return;
    diagnostics_
        .report(DiagId::UndefinedArithmetic, t.range,
                fmt::format("{}: clingo makes the literal that holds it false", what))
        .note("a rule with it never fires and a fact with it is not derived; clingo says 'info: operation undefined'");
  }

  DiagnosticEngine& diagnostics_;
  const std::map<std::string, Term, std::less<>>& constants_;
  int depth_ = 0;
  int quiet_ = 0;
};

bool isGround(const std::vector<Literal>& literals);

bool isGround(const Literal& l) {
  bool ground = true;
  auto term = [&](const Term& t) { ground = ground && t.isGround(); };
  switch (l.kind) {
    case LiteralKind::Atom:
      for (const Term& t : l.atom.args) term(t);
      break;
    case LiteralKind::Comparison:
      term(l.comparison.lhs);
      term(l.comparison.rhs);
      break;
    case LiteralKind::Builtin:
      for (const Term& t : l.builtin.args) term(t);
      break;
    case LiteralKind::Aggregate: ground = false; break;  // not worth the trouble inside a condition
    case LiteralKind::Boolean: break;
  }
  return ground && isGround(l.condition);
}

bool isGround(const std::vector<Literal>& literals) {
  return std::all_of(literals.begin(), literals.end(), [](const Literal& l) { return isGround(l); });
}

// A #sum (or #sum+) over ground elements: the weights of the distinct tuples that may all hold.
void checkSum(AggregateFunction function, const std::vector<std::pair<const std::vector<Term>*, bool>>& elements,
              SourceRange where, Evaluator& evaluator, DiagnosticEngine& diagnostics) {
  if (function != AggregateFunction::Sum && function != AggregateFunction::SumPlus) return;
  std::vector<const std::vector<Term>*> seen;
  std::int64_t positive = 0;
  std::int64_t negative = 0;
  for (const auto& element : elements) {
    const std::vector<Term>* tuple = element.first;  // named: clang 14 cannot capture a structured binding
    if (!element.second || tuple->empty()) continue;
    if (std::any_of(seen.begin(), seen.end(), [&](const std::vector<Term>* s) { return *s == *tuple; })) continue;
    seen.push_back(tuple);
    Value w = evaluator.evalQuietly((*tuple)[0]);
    if (w.unknown || w.symbolic || w.ints.size() != 1) continue;
    std::int64_t x = w.ints[0];
    if (x > 0) positive += x;
    if (x < 0 && function == AggregateFunction::Sum) negative += x;
  }
  std::int64_t beyond = positive > kMax ? positive : negative < kMin ? negative : 0;
  if (beyond == 0) return;
  diagnostics
      .report(DiagId::IntegerOverflow, where,
              fmt::format("the weights of this #sum can add up to {}, outside clingo's 32-bit integers {}", beyond,
                          rangeText()))
      .note(
          "clingo 5.4.1 wraps the sum around before comparing it, or stops with 'Integer overflow'; use smaller "
          "weights");
}

class StatementWalker {
 public:
  StatementWalker(Evaluator& evaluator, DiagnosticEngine& diagnostics)
      : evaluator_(evaluator), diagnostics_(diagnostics) {}

  void literals(const std::vector<Literal>& ls) {
    for (const Literal& l : ls) literal(l);
  }
  void literal(const Literal& l) {
    if (l.kind == LiteralKind::Aggregate) {
      std::vector<std::pair<const std::vector<Term>*, bool>> elements;
      for (const AggregateElement& e : l.aggregate.elements) {
        bool ground = std::all_of(e.tuple.begin(), e.tuple.end(), [](const Term& t) { return t.isGround(); }) &&
                      isGround(e.condition);
        elements.emplace_back(&e.tuple, ground);
        literals(e.condition);
      }
      checkSum(l.aggregate.function, elements, l.range, evaluator_, diagnostics_);
    }
    literals(l.condition);
  }
  void head(const Head& h, SourceRange where) {
    if (h.kind == HeadKind::Aggregate) {
      std::vector<std::pair<const std::vector<Term>*, bool>> elements;
      for (const HeadAggregateElement& e : h.head_aggregate_elements) {
        bool ground = std::all_of(e.tuple.begin(), e.tuple.end(), [](const Term& t) { return t.isGround(); }) &&
                      isGround(e.literal) && isGround(e.condition);
        elements.emplace_back(&e.tuple, ground);
        literals(e.condition);
      }
      checkSum(h.function, elements, where, evaluator_, diagnostics_);
    }
    literals(h.disjuncts);
    for (const ChoiceElement& c : h.choices) literals(c.condition);
  }

 private:
  Evaluator& evaluator_;
  DiagnosticEngine& diagnostics_;
};

}  // namespace

bool ArithmeticChecker::check(const Statement& statement) {
  std::size_t errors_before = diagnostics_.errorCount();
  Evaluator evaluator(diagnostics_, constants_);
  forEachTerm(statement, [&](const Term& t) { evaluator.eval(t); });
  bool terms_ok = diagnostics_.errorCount() == errors_before;
  if (terms_ok) {
    // The sum check evaluates the weights again, quietly: their own problems were reported above.
    StatementWalker walker(evaluator, diagnostics_);
    switch (statement.kind) {
      case StatementKind::Rule: {
        const Rule& r = statement.as<Rule>();
        walker.head(r.head, r.head.range);
        walker.literals(r.body);
        break;
      }
      case StatementKind::WeakConstraint: walker.literals(statement.as<WeakConstraint>().body); break;
      case StatementKind::Optimize:
        for (const auto& e : statement.as<Optimize>().elements) walker.literals(e.condition);
        break;
      case StatementKind::Show: walker.literals(statement.as<Show>().body); break;
      default: break;
    }
  }
  bool ok = diagnostics_.errorCount() == errors_before;
  if (ok && statement.kind == StatementKind::Const) {
    const Const& c = statement.as<Const>();
    constants_.emplace(std::string(c.name.str()), c.value);  // the first definition counts
  }
  return ok;
}

}  // namespace humanav::frontend
