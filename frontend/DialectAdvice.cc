#include "frontend/DialectAdvice.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <vector>

#include "frontend/Parser.h"

namespace humanav::frontend {

std::string_view dialectDisplayName(Dialect dialect) {
  switch (dialect) {
    case Dialect::Dlv: return "DLV";
    case Dialect::Dlv2: return "DLV2";
    case Dialect::Clingo: return "clingo";
    case Dialect::Core2: return "ASP-Core-2";
    case Dialect::Auto: break;
  }
  return "auto";
}

bool frontendSupports(Dialect dialect, Feature feature) { return dialectSupports(dialect, feature); }

namespace {

// Dialects in the order --from auto prefers them when several fit.
constexpr std::array<Dialect, 4> kPreference = {Dialect::Clingo, Dialect::Dlv, Dialect::Dlv2, Dialect::Core2};

std::string readWith(Feature feature) {
  for (Dialect d : kPreference)
    if (frontendSupports(d, feature))
      return fmt::format("if the program is written in {}, pass --from {}", dialectDisplayName(d), dialectName(d));
  return "humanav cannot read it in any dialect; rewrite it";
}

std::string specific(Feature feature, Dialect dialect) {
  const bool dlv = dialect == Dialect::Dlv;
  switch (feature) {
    case Feature::DisjunctionV:
      return dialect == Dialect::Clingo ? "write '|' or ';' between the head atoms"
                                        : "write '|' between the head atoms";
    case Feature::DisjunctionSemicolon:
      return dlv ? "write 'v' or '|' between the head atoms" : "write '|' between the head atoms";
    case Feature::DisjunctionBar: return "write 'v' between the head atoms";
    case Feature::DisjunctionComma:
      return dlv ? "',' between head atoms is clingo's 'or': write 'v' for 'or', or one rule per atom for 'and'"
                 : "',' between head atoms is clingo's 'or': write '|' for 'or', or one rule per atom for 'and'";
    case Feature::BodySemicolon: return "write ',' between the body literals";
    case Feature::DoubleNegation: return "introduce an auxiliary atom: write 'not aux' with 'aux :- not p.'";
    case Feature::EqualsDouble: return "write '=' instead of '=='";
    case Feature::ComparisonHead:
      return "a comparison in a head is the constraint with the negated comparison: write ':- body, not (X < 3).' as "
             "':- body, X >= 3.'";
    case Feature::PrefixComparison: return "write the comparison infix: 'X < Y' for '<(X,Y)'";
    case Feature::NotEqualsDiamond: return "write '!=' instead of '<>'";
    case Feature::NotEqualsBang: return "write '<>' instead of '!='";
    case Feature::ChoiceRule:
    case Feature::ChoiceBounds:
    case Feature::ChoiceCondition:
      return dlv ? "DLV has no choice rules: write a disjunction 'a v na.' with a complementary atom, or pass --from "
                   "clingo"
                 : readWith(feature);
    case Feature::WeakColon:
      return "write the weight as [W@L, X1,...,Xn], listing the body's variables so that every ground instance counts";
    case Feature::WeakAt:
    case Feature::WeakTerms: return "write the weight as [W:L] (DLV counts every ground instance)";
    case Feature::Minimize:
      return "write a weak constraint ':~ B. [W@L]' for each element (#maximize: negate the weight)";
    case Feature::MaxInt: return "write '#const maxint = N.' and use the interval 0..maxint";
    case Feature::IntBuiltin: return "write 'X = 0..maxint' with '#const maxint = N.'";
    case Feature::SuccPrec: return "write 'Y = X+1' (#succ) or 'Y = X-1' (#prec), with a domain atom for X";
    case Feature::ModBuiltin: return "write 'Z = X\\Y'";
    case Feature::AbsdiffBuiltin: return dialect == Dialect::Clingo ? "write 'Z = |X-Y|'" : readWith(feature);
    case Feature::ArithmeticPredicate: return "write 'Z = X+Y' for +(X,Y,Z) and 'Z = X*Y' for *(X,Y,Z)";
    case Feature::AggregateTimes: return "there is no product aggregate; compute it with rules or pass --from dlv";
    case Feature::AggregateSumPlus: return "write '#sum' over non-negative weights";
    case Feature::Query:
      return dialect == Dialect::Clingo ? "write '#show p/n.' and solve with brave or cautious reasoning "
                                          "(clingo --enum-mode=brave|cautious)"
                                        : readWith(feature);
    case Feature::Const: return "substitute the constant's value where it is used";
    case Feature::BlockComment: return "start every comment line with '%'";
    case Feature::NegativeInteger:
      return dlv ? "DLV's integers are 0..#maxint: shift the values so that they are non-negative, or pass "
                   "--from dlv2 or --from clingo if the program is written in one of them"
                 : readWith(feature);
    case Feature::Interval:
    case Feature::IntervalSymbolic:
      return dlv ? "DLV only has intervals of literal numbers in facts; use '#int(X)' with '#maxint'"
                 : "use literal numbers for both bounds, e.g. 1..10";
    default: return readWith(feature);
  }
}

}  // namespace

std::string dialectAdvice(Feature feature, Dialect dialect) { return specific(feature, dialect); }

std::optional<Dialect> dialectOfFileName(std::string_view name) {
  auto ends = [&](std::string_view suffix) {
    return name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
  };
  if (ends(".lp")) return Dialect::Clingo;
  if (ends(".dl") || ends(".dlv")) return Dialect::Dlv;
  if (ends(".asp")) return Dialect::Dlv2;
  return std::nullopt;
}

DialectGuess inferDialect(const FeatureSet& features, std::string_view file_name) {
  DialectGuess best;
  std::size_t best_missing = static_cast<std::size_t>(-1);
  std::vector<Feature> best_lacking;
  std::vector<Dialect> tied;  // the dialects that fit as well as the best one
  for (Dialect d : kPreference) {
    std::vector<Feature> lacking;
    features.forEach([&](Feature f) {
      if (!frontendSupports(d, f)) lacking.push_back(f);
    });
    if (lacking.size() < best_missing) {
      best_missing = lacking.size();
      best.dialect = d;
      best_lacking = std::move(lacking);
      tied = {d};
    } else if (lacking.size() == best_missing) {
      tied.push_back(d);
    }
  }
  // The file name decides between dialects that read the text equally well.
  std::optional<Dialect> named = dialectOfFileName(file_name);
  if (named && *named != best.dialect && std::find(tied.begin(), tied.end(), *named) != tied.end()) {
    std::vector<std::string> others;
    for (Dialect d : tied)
      if (d != *named) others.emplace_back(dialectDisplayName(d));
    std::string_view base =
        file_name.substr(file_name.find_last_of('/') == std::string_view::npos ? 0 : file_name.find_last_of('/') + 1);
    best.dialect = *named;
    std::string listed;
    for (std::size_t i = 0; i < others.size(); ++i)
      listed += (i == 0 ? "" : i + 1 == others.size() ? " and " : ", ") + others[i];
    best.reason = fmt::format("the program fits {} as well as {}; the file name '{}' decides", listed,
                              dialectDisplayName(*named), base);
    best.by_file_name = true;
    return best;
  }
  // Nothing to say when clingo reads everything: that is the default.
  if (best.dialect == Dialect::Clingo && best_missing == 0) return best;

  std::vector<Feature> deciding;  // what clingo lacks and the chosen dialect has
  features.forEach([&](Feature f) {
    if (!frontendSupports(Dialect::Clingo, f) && frontendSupports(best.dialect, f)) deciding.push_back(f);
  });
  if (best.dialect != Dialect::Clingo && best.dialect != Dialect::Dlv) {
    // DLV2 over DLV: name what DLV lacks too.
    features.forEach([&](Feature f) {
      if (!frontendSupports(Dialect::Dlv, f) && frontendSupports(best.dialect, f) &&
          std::find(deciding.begin(), deciding.end(), f) == deciding.end())
        deciding.push_back(f);
    });
  }
  auto list = [](const std::vector<Feature>& items) {
    std::string text;
    for (std::size_t i = 0; i < items.size() && i < 4; ++i) {
      if (i > 0) text += i + 1 == std::min<std::size_t>(items.size(), 4) ? " and " : ", ";
      text += featureName(items[i]);
    }
    if (items.size() > 4) text += fmt::format(" (and {} more)", items.size() - 4);
    return text;
  };
  if (best_missing == 0) {
    best.reason = fmt::format("the program uses {}, which {} has", list(deciding), dialectDisplayName(best.dialect));
  } else {
    best.reason = fmt::format("the program mixes dialects; {} fits best but lacks {}", dialectDisplayName(best.dialect),
                              list(best_lacking));
  }
  return best;
}

}  // namespace humanav::frontend
