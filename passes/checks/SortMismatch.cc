#include "passes/checks/SortMismatch.h"

#include <fmt/format.h>

#include <cctype>

#include "ir/Printer.h"
#include "ir/Sort.h"
#include "ir/Visitor.h"
#include "kb/Schema.h"

namespace humanav::passes {

namespace {

using ir::Sort;

// Sorts whose values mix: a stage is a step or 0; a side is a direction; the traffic side is a side.
int sortGroup(Sort s) {
  switch (s) {
    case Sort::Step:
    case Sort::Stage: return 0;
    case Sort::Direction:
    case Sort::Side:
    case Sort::TrafficSide: return 1;
    default: return 2 + static_cast<int>(s);
  }
}

bool integerSort(Sort s) { return ir::sortIntegerRange(s).has_value(); }

// `t`, `t1`, `x`, `step`: what an LLM writes for a variable in lower case.
bool looksLikeVariable(std::string_view name) {
  if (name.empty() || name.size() > 6) return false;
  if (name.size() == 1) return true;
  bool digits = true;
  for (char c : name.substr(1)) digits = digits && std::isdigit(static_cast<unsigned char>(c));
  return digits || name == "step" || name == "time" || name == "exit";
}

std::string capitalised(std::string_view name) {
  std::string out(name);
  if (!out.empty()) out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

std::string article(Sort s) {
  std::string_view name = ir::sortName(s);
  bool vowel = !name.empty() && std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", name);
}

std::string expected(Sort s, int horizon) {
  if (s == Sort::Step && horizon > 0) return fmt::format("a step (a junction, 1..{})", horizon);
  return fmt::format("{} ({})", article(s), ir::sortDescription(s));
}

struct VarSort {
  Symbol name;
  Sort sort;
  SourceRange range;
  std::string in;  // "cross_left/1"
};

class Checker {
 public:
  Checker(const Knowledge& knowledge, PassContext& context) : knowledge_(knowledge), context_(context) {}

  void statement(const ir::Statement& s) {
    std::vector<const ir::Literal*> comparisons;
    ir::visit(
        s, [&](const ir::Atom& a) { atom(a); },
        [&](const ir::Literal& l) {
          if (l.kind == ir::LiteralKind::Comparison) comparisons.push_back(&l);
        });
    for (const ir::Literal* l : comparisons) comparison(*l);
  }

 private:
  void atom(const ir::Atom& a) {
    if (a.classical_negation) return;
    const ir::PredicateSignature* sig = knowledge_.signature(a.predicate, a.arity());
    if (!sig) return;
    for (std::size_t i = 0; i < a.args.size(); ++i) argument(a, *sig, i);
  }

  void argument(const ir::Atom& a, const ir::PredicateSignature& sig, std::size_t i) {
    const ir::Term& t = a.args[i];
    Sort sort = sig.arguments[i];
    if (t.kind == ir::TermKind::Variable) {
      for (const VarSort& v : vars_) {
        if (v.name != t.name) continue;
        if (sortGroup(v.sort) != sortGroup(sort)) {
          context_.diagnostics
              .report(DiagId::SortMismatch, t.range,
                      fmt::format("variable '{}' is {} here in '{}', but {} in '{}'", t.name.str(), expected(sort, 0),
                                  sig.display(), expected(v.sort, 0), v.in))
              .note(fmt::format("'{}' first gets its sort here", t.name.str()), v.range);
        }
        return;
      }
      vars_.push_back({t.name, sort, t.range, sig.display()});
      return;
    }
    if (!t.isGround() || ir::sortAdmits(sort, t, context_.horizon)) return;
    if (sort == Sort::Landmark) return;  // an open sort
    std::string written = ir::dumpTerm(t);
    Diagnostic& d = context_.diagnostics.report(DiagId::SortMismatch, t.range,
                                                fmt::format("argument {} of '{}' must be {}, not '{}'", i + 1,
                                                            sig.typed(), expected(sort, context_.horizon), written));
    if (t.kind == ir::TermKind::Constant && integerSort(sort) && looksLikeVariable(t.name.str())) {
      d.note(fmt::format("'{}' is a constant: ASP variables start with an upper-case letter; did you mean '{}'?",
                         t.name.str(), capitalised(t.name.str())));
      d.fix(t.range, capitalised(t.name.str()));
    } else if (t.kind == ir::TermKind::Constant && !ir::sortConstants(sort).empty()) {
      std::string_view best;
      std::size_t best_distance = 0;
      for (std::string_view c : ir::sortConstants(sort)) {
        std::size_t dist = kb::editDistance(t.name.str(), c);
        if (best.empty() || dist < best_distance) {
          best = c;
          best_distance = dist;
        }
      }
      if (best_distance * 3 <= std::max(best.size(), t.name.str().size())) {
        d.note(fmt::format("did you mean '{}'?", best));
        d.fix(t.range, std::string(best));
      } else {
        std::string all;
        for (std::string_view c : ir::sortConstants(sort)) all += (all.empty() ? "" : ", ") + std::string(c);
        d.note(fmt::format("the knowledge base knows {}", all));
      }
    } else if (t.kind == ir::TermKind::Integer && sort == Sort::Exit) {
      d.note("the roundabouts of the knowledge base have four exits, numbered 1 to 4");
    } else if (t.kind == ir::TermKind::Integer && sort == Sort::Step && context_.horizon > 0) {
      d.note(fmt::format("--horizon {} plans {} junctions; a larger step never happens", context_.horizon,
                         context_.horizon));
    }
  }

  const VarSort* sortOf(const ir::Term& t) const {
    if (t.kind != ir::TermKind::Variable) return nullptr;
    for (const VarSort& v : vars_)
      if (v.name == t.name) return &v;
    return nullptr;
  }

  void comparison(const ir::Literal& l) {
    const ir::Comparison& c = l.comparison;
    const VarSort* a = sortOf(c.lhs);
    const VarSort* b = sortOf(c.rhs);
    if (a && b) {
      if (sortGroup(a->sort) != sortGroup(b->sort))
        context_.diagnostics
            .report(DiagId::SortMismatch, l.range,
                    fmt::format("this compares '{}', {}, with '{}', {}", a->name.str(), expected(a->sort, 0),
                                b->name.str(), expected(b->sort, 0)))
            .note(fmt::format("'{}' is {} in '{}'", a->name.str(), article(a->sort), a->in), a->range)
            .note(fmt::format("'{}' is {} in '{}'", b->name.str(), article(b->sort), b->in), b->range);
      return;
    }
    const VarSort* v = a ? a : b;
    const ir::Term& other = a ? c.rhs : c.lhs;
    if (!v || other.kind != ir::TermKind::Constant) return;
    // `T = left` with T a step, `K = left` with K a junction kind.
    ir::Term constant = other;
    if (ir::sortAdmits(v->sort, constant)) return;
    if (v->sort == Sort::Landmark) return;
    context_.diagnostics
        .report(DiagId::SortMismatch, l.range,
                fmt::format("'{}' is {}, so it never equals the constant '{}'", v->name.str(), expected(v->sort, 0),
                            other.name.str()))
        .note(fmt::format("'{}' gets its sort in '{}'", v->name.str(), v->in), v->range);
  }

  const Knowledge& knowledge_;
  PassContext& context_;
  std::vector<VarSort> vars_;
};

}  // namespace

void SortMismatchCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  if (!context.knowledge) return;
  Checker(*context.knowledge, context).statement(s);
}

}  // namespace humanav::passes
