#include "ir/Dialect.h"

#include <array>

namespace humanav {

std::string_view dialectName(Dialect dialect) {
  switch (dialect) {
    case Dialect::Auto: return "auto";
    case Dialect::Dlv: return "dlv";
    case Dialect::Dlv2: return "dlv2";
    case Dialect::Clingo: return "clingo";
    case Dialect::Core2: return "core2";
  }
  return "unknown";
}

std::optional<Dialect> parseDialect(std::string_view name) {
  if (name == "auto") return Dialect::Auto;
  if (name == "dlv") return Dialect::Dlv;
  if (name == "dlv2") return Dialect::Dlv2;
  if (name == "clingo" || name == "gringo" || name == "lp") return Dialect::Clingo;
  if (name == "core2" || name == "asp-core-2" || name == "aspcore2") return Dialect::Core2;
  return std::nullopt;
}

namespace {
struct FeatureText {
  std::string_view id;
  std::string_view name;
};
constexpr std::array<FeatureText, static_cast<std::size_t>(Feature::Count)> kFeatures = {{
#define HUMANAV_FEATURE_TEXT(Name, Text) {#Name, Text},
    HUMANAV_FEATURES(HUMANAV_FEATURE_TEXT)
#undef HUMANAV_FEATURE_TEXT
}};

// Support per dialect: D = DLV classic, 2 = DLV2, C = clingo 5, A = ASP-Core-2 (docs/dialects.md).
struct Support {
  Feature feature;
  bool dlv, dlv2, clingo, core2;
};
constexpr Support kSupport[] = {
    {Feature::DisjunctionV, true, false, false, false},
    {Feature::DisjunctionBar, true, true, true, true},
    {Feature::DisjunctionSemicolon, true, false, true, false},
    // clingo reads `a, b :- c.` as `a ; b :- c.` (gringo's grammar: `disjunctionsep`).
    {Feature::DisjunctionComma, false, false, true, false},
    {Feature::ConditionalHead, false, false, true, false},
    {Feature::ConditionalBody, false, false, true, false},
    {Feature::BodySemicolon, false, false, true, false},
    {Feature::DoubleNegation, false, false, true, false},
    {Feature::ClassicalNegation, true, true, true, true},
    {Feature::EqualsDouble, true, true, true, false},
    {Feature::NotEqualsBang, true, true, true, true},
    {Feature::NotEqualsDiamond, true, true, true, true},
    {Feature::ChoiceRule, false, true, true, true},
    {Feature::ChoiceBounds, false, true, true, true},
    {Feature::ChoiceCondition, false, true, true, true},
    {Feature::HeadAggregate, false, false, true, false},
    {Feature::AggregateCount, true, true, true, true},
    {Feature::AggregateSum, true, true, true, true},
    {Feature::AggregateSumPlus, false, false, true, false},
    {Feature::AggregateMin, true, true, true, true},
    {Feature::AggregateMax, true, true, true, true},
    {Feature::AggregateTimes, true, false, false, false},
    {Feature::AggregateBareBraces, false, false, true, false},
    {Feature::AggregateManyElements, false, true, true, true},
    {Feature::AggregateNonVariableTerms, false, true, true, true},
    {Feature::AggregateAssignment, true, true, true, true},
    {Feature::AggregateTwoGuards, true, true, true, true},
    {Feature::WeakColon, true, false, false, false},
    {Feature::WeakAt, false, true, true, true},
    {Feature::WeakTerms, false, true, true, true},
    {Feature::Minimize, false, false, true, true},
    {Feature::ShowSignature, false, true, true, false},
    {Feature::ShowTerm, false, false, true, false},
    {Feature::ShowAll, false, false, true, false},
    {Feature::Const, true, false, true, false},
    {Feature::MaxInt, true, false, false, false},
    {Feature::IntBuiltin, true, false, false, false},
    {Feature::SuccPrec, true, false, false, false},
    {Feature::ModBuiltin, true, false, false, false},
    {Feature::AbsdiffBuiltin, true, false, false, false},
    {Feature::RandBuiltin, true, false, false, false},
    {Feature::ArithmeticPredicate, true, false, false, false},
    {Feature::ArithmeticInfix, true, true, true, true},
    {Feature::ModuloInfix, false, true, true, false},
    {Feature::Power, false, false, true, false},
    {Feature::AbsoluteValue, false, false, true, false},
    {Feature::Bitwise, false, false, true, false},
    {Feature::Interval, true, true, true, false},
    {Feature::IntervalSymbolic, false, false, true, false},
    {Feature::Pool, false, false, true, false},
    {Feature::Tuple, false, false, true, false},
    {Feature::FunctionTerm, true, true, true, true},
    {Feature::ExternalFunction, false, false, true, false},
    {Feature::InfSup, false, false, true, false},
    {Feature::TrueFalse, false, false, true, false},
    {Feature::Query, true, true, false, true},
    {Feature::Include, false, false, true, false},
    {Feature::ProgramDirective, false, false, true, false},
    {Feature::External, false, false, true, false},
    {Feature::Heuristic, false, false, true, false},
    {Feature::Defined, false, false, true, false},
    {Feature::Project, false, false, true, false},
    {Feature::Edge, false, false, true, false},
    {Feature::Script, false, false, true, false},
    {Feature::BlockComment, false, false, true, true},
    {Feature::StringEscape, true, false, true, true},
    {Feature::NonDecimalNumber, false, false, true, false},
    // DLV's integers are 0..#maxint: it has no negative numbers (DLV manual, "Arithmetic").
    {Feature::NegativeInteger, false, true, true, true},
    {Feature::PrimedIdentifier, false, false, true, false},
    {Feature::Annotation, false, true, false, false},
    {Feature::PredicateVariableOrString, true, true, false, false},
    {Feature::ComparisonHead, false, false, true, false},
    {Feature::PrefixComparison, true, false, false, false},
};
}  // namespace

std::string_view featureName(Feature feature) { return kFeatures[static_cast<std::size_t>(feature)].name; }
std::string_view featureId(Feature feature) { return kFeatures[static_cast<std::size_t>(feature)].id; }

bool dialectSupports(Dialect dialect, Feature feature) {
  for (const Support& s : kSupport) {
    if (s.feature != feature) continue;
    switch (dialect) {
      case Dialect::Auto: return true;
      case Dialect::Dlv: return s.dlv;
      case Dialect::Dlv2: return s.dlv2;
      case Dialect::Clingo: return s.clingo;
      case Dialect::Core2: return s.core2;
    }
  }
  return true;  // a feature without a row is common to all dialects
}

}  // namespace humanav
