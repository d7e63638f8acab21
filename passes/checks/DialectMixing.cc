#include "passes/checks/DialectMixing.h"

#include <fmt/format.h>

#include <algorithm>

#include "frontend/DialectAdvice.h"
#include "frontend/Parser.h"
#include "ir/Printer.h"
#include "ir/Visitor.h"

namespace humanav::passes {

namespace {

constexpr std::size_t kMaxUsesPerFeature = 64;
enum Family { kClingo = 0, kDlv = 1, kCore2 = 2 };

int familyOf(Dialect d) {
  switch (d) {
    case Dialect::Dlv: return kDlv;
    case Dialect::Dlv2:
    case Dialect::Core2: return kCore2;
    default: return kClingo;
  }
}

std::string print(const ir::Term& t) {
  // ir::dumpTerm is the dialect-neutral spelling: integers, names and infix operators as written.
  return ir::dumpTerm(t);
}

// The global variables of a body, in first-occurrence order (the tuple a DLV weak constraint needs).
std::string tupleOf(const std::vector<ir::Literal>& body) {
  std::vector<Symbol> vars;
  ir::visit(body, ir::Occurrence{}, [&](const ir::Term& t, const ir::Occurrence& o) {
    if (o.local || t.kind != ir::TermKind::Variable) return;
    if (std::find(vars.begin(), vars.end(), t.name) == vars.end()) vars.push_back(t.name);
  });
  std::string out;
  for (Symbol v : vars) out += "," + std::string(v.str());
  return out;
}

// Arithmetic for a DLV built-in, in clingo / ASP-Core-2 infix syntax (nullopt: none keeps the meaning).
std::optional<std::string> infixFor(const ir::Builtin& b, int family) {
  const auto& a = b.args;
  switch (b.kind) {
    case ir::BuiltinKind::Succ: return fmt::format("{} = {}+1", print(a[1]), print(a[0]));
    case ir::BuiltinKind::Prec: return fmt::format("{} = {}-1", print(a[1]), print(a[0]));
    case ir::BuiltinKind::Plus: return fmt::format("{} = {}+{}", print(a[2]), print(a[0]), print(a[1]));
    case ir::BuiltinKind::Times: return fmt::format("{} = {}*{}", print(a[2]), print(a[0]), print(a[1]));
    case ir::BuiltinKind::Mod: return fmt::format("{} = {}\\{}", print(a[2]), print(a[0]), print(a[1]));
    case ir::BuiltinKind::Absdiff:
      if (family != kClingo) return std::nullopt;
      return fmt::format("{} = |{}-{}|", print(a[2]), print(a[0]), print(a[1]));
    case ir::BuiltinKind::Int:
      if (family != kClingo) return std::nullopt;
      return fmt::format("{} = 0..maxint", print(a[0]));
    case ir::BuiltinKind::Rand: return std::nullopt;
  }
  return std::nullopt;
}

// Fix-its per family for one feature use in statement `s`.
std::map<int, std::string> fixesFor(Feature f, SourceRange where, const ir::Statement& s) {
  std::map<int, std::string> fixes;
  switch (f) {
    case Feature::DisjunctionV:
      fixes[kClingo] = ";";
      fixes[kCore2] = "|";
      break;
    case Feature::DisjunctionSemicolon:
    case Feature::DisjunctionComma:
      fixes[kDlv] = " v ";
      fixes[kCore2] = "|";
      break;
    case Feature::EqualsDouble:
      fixes[kDlv] = "=";
      fixes[kCore2] = "=";
      break;
    case Feature::WeakColon:
      if (s.kind == ir::StatementKind::WeakConstraint) {
        const auto& w = s.as<ir::WeakConstraint>();
        std::string level = w.level ? print(*w.level) : "1";
        std::string text = fmt::format("{}@{}{}", print(w.weight), level, tupleOf(w.body));
        fixes[kClingo] = text;
        fixes[kCore2] = text;
      }
      break;
    case Feature::MaxInt:
      if (s.kind == ir::StatementKind::MaxInt) {
        fixes[kClingo] = fmt::format("#const maxint = {}.", s.as<ir::MaxIntDecl>().value);
      } else {
        fixes[kClingo] = "maxint";
      }
      break;
    case Feature::IntBuiltin:
    case Feature::SuccPrec:
    case Feature::ArithmeticPredicate:
    case Feature::ModBuiltin:
    case Feature::AbsdiffBuiltin:
      ir::visit(s, [&](const ir::Literal& l) {
        if (l.kind != ir::LiteralKind::Builtin || l.range.begin != where.begin) return;
        for (int family : {kClingo, kCore2})
          if (auto text = infixFor(l.builtin, family)) fixes[family] = *text;
      });
      break;
    default: break;
  }
  return fixes;
}

// A weak constraint's weight range may include its brackets; the replacement then keeps them.
std::string bracketed(const std::string& text, SourceRange range, const SourceManager& sources) {
  std::string_view written = sources.text(range);
  if (!written.empty() && written.front() == '[' && written.back() == ']') return "[" + text + "]";
  return text;
}

// Features that tell dialects apart (those every dialect has say nothing).
bool distinguishing(Feature f) {
  for (Dialect d : {Dialect::Clingo, Dialect::Dlv, Dialect::Dlv2, Dialect::Core2})
    if (!frontend::frontendSupports(d, f)) return true;
  return false;
}

}  // namespace

void DialectMixingCheck::runOnStatement(const ir::Statement& s, PassContext& context) {
  if (s.kind == ir::StatementKind::MaxInt ||
      (s.kind == ir::StatementKind::Const && s.as<ir::Const>().name.str() == "maxint"))
    bound_declared_ = true;
  if (s.feature_uses.empty()) return;
  for (const ir::FeatureUse& u : s.feature_uses) {
    if (!distinguishing(u.feature)) continue;
    if (context.target) {
      if (frontend::frontendSupports(*context.target, u.feature)) continue;
      Use use{u.range, fixesFor(u.feature, u.range, s)};
      // `#int(X)` -> `X = 0..maxint` keeps the meaning only where a bound is declared, perhaps
      // further down: decided in finish().
      if (u.feature == Feature::IntBuiltin)
        pending_int_.push_back(std::move(use));
      else
        reportForTarget(u.feature, use, *context.target, context);
      continue;
    }
    if (context.requested != Dialect::Auto) continue;  // [dialect-feature] speaks for an explicit --from
    features_.add(u.feature);
    if (u.feature == Feature::BlockComment) block_comments_.push_back(s.range);
    auto& list = uses_[u.feature];
    if (list.size() < kMaxUsesPerFeature) list.push_back(Use{u.range, fixesFor(u.feature, u.range, s)});
  }
}

void DialectMixingCheck::reportForTarget(Feature feature, const Use& use, Dialect target, PassContext& context) {
  Diagnostic& d = context.diagnostics.report(
      DiagId::DialectMixing, use.range,
      fmt::format("{} is not {} syntax, and --to {} asks for {}", featureName(feature),
                  frontend::dialectDisplayName(target), dialectName(target), frontend::dialectDisplayName(target)));
  d.severity = Severity::Error;
  d.note(frontend::dialectAdvice(feature, target));
  auto fix = use.fixes.find(familyOf(target));
  if (fix != use.fixes.end()) d.fix(use.range, bracketed(fix->second, use.range, context.sources));
}

void DialectMixingCheck::dropIntFixWithoutBound(Use& use, const PassContext& context) const {
  // Without `#maxint = N.` or `#const maxint = N.` (or a knowledge base that declares it), clingo
  // reads `maxint` as a symbolic constant and `X = 0..maxint` as empty: the rule would never fire.
  if (!bound_declared_ && !context.knowledge) use.fixes.erase(kClingo);
}

void DialectMixingCheck::finish(PassContext& context) {
  if (context.target) {
    for (Use& use : pending_int_) {
      dropIntFixWithoutBound(use, context);
      reportForTarget(Feature::IntBuiltin, use, *context.target, context);
    }
    return;
  }
  if (context.requested != Dialect::Auto || features_.empty()) return;
  if (auto ints = uses_.find(Feature::IntBuiltin); ints != uses_.end())
    for (Use& use : ints->second) dropIntFixWithoutBound(use, context);
  // The dialect that reads the most of the program, and what it lacks.
  const Dialect order[] = {Dialect::Clingo, Dialect::Dlv, Dialect::Dlv2, Dialect::Core2};
  Dialect best = Dialect::Clingo;
  std::vector<Feature> best_lacking;
  bool first = true;
  for (Dialect d : order) {
    std::vector<Feature> lacking;
    features_.forEach([&](Feature f) {
      if (f != Feature::BlockComment && !frontend::frontendSupports(d, f)) lacking.push_back(f);
    });
    if (first || lacking.size() < best_lacking.size()) {
      best = d;
      best_lacking = std::move(lacking);
      first = false;
    }
  }
  if (!block_comments_.empty()) {
    // '%*' reads differently only when the rest of the program is DLV or DLV2.
    bool dlvish = false;
    features_.forEach([&](Feature f) {
      if (f != Feature::BlockComment && !frontend::frontendSupports(Dialect::Clingo, f) &&
          (frontend::frontendSupports(Dialect::Dlv, f) || frontend::frontendSupports(Dialect::Dlv2, f)))
        dlvish = true;
    });
    if (dlvish)
      for (SourceRange r : block_comments_)
        context.diagnostics
            .report(DiagId::DialectMixing, r,
                    "this statement follows a '%* ... *%' block comment, which clingo skips but DLV and DLV2 read as a "
                    "one-line '%' comment, so there the lines inside the comment are code")
            .note("start every comment line with '%' so that all dialects read the same program");
  }
  if (best_lacking.empty()) return;
  // The dialect the lacking constructs come from, for the message.
  Dialect other = Dialect::Dlv;
  std::size_t other_reads = 0;
  for (Dialect d : order) {
    if (d == best) continue;
    std::size_t reads = 0;
    for (Feature f : best_lacking) reads += frontend::frontendSupports(d, f) ? 1 : 0;
    if (reads > other_reads) {
      other = d;
      other_reads = reads;
    }
  }
  // The first construct of `best` that `other` lacks, to point at as "the rest of the program".
  std::optional<std::pair<Feature, SourceRange>> anchor;
  for (const auto& [f, list] : uses_)
    if (!frontend::frontendSupports(other, f) && frontend::frontendSupports(best, f) && !list.empty())
      if (!anchor || list.front().range.begin < anchor->second.begin) anchor = std::make_pair(f, list.front().range);
  std::optional<std::pair<Feature, SourceRange>> first_other;
  for (Feature f : best_lacking)
    if (!uses_[f].empty() && (!first_other || uses_[f].front().range.begin < first_other->second.begin))
      first_other = std::make_pair(f, uses_[f].front().range);
  std::string best_name(frontend::dialectDisplayName(best));
  std::string other_name(frontend::dialectDisplayName(other));
  for (Feature f : best_lacking) {
    for (const Use& use : uses_[f]) {
      Diagnostic& d = context.diagnostics.report(
          DiagId::DialectMixing, use.range,
          fmt::format("the program mixes dialects: {} is {} syntax, but most of the program is {}, which lacks it",
                      featureName(f), frontend::frontendSupports(other, f) ? other_name : "not " + best_name,
                      best_name));
      if (first_other)
        d.note(fmt::format("the first {} construct: {}", other_name, featureName(first_other->first)),
               first_other->second);
      if (anchor)
        d.note(fmt::format("the first {} construct: {}", best_name, featureName(anchor->first)), anchor->second);
      d.note(frontend::dialectAdvice(f, best) +
             fmt::format(" (or pass --to {} to check against one dialect)", dialectName(best)));
      auto fix = use.fixes.find(familyOf(best));
      if (fix != use.fixes.end()) d.fix(use.range, bracketed(fix->second, use.range, context.sources));
    }
  }
}

}  // namespace humanav::passes
