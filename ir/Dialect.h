// ASP dialects and the features that tell them apart (see docs/dialects.md).
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>
#include <string_view>

namespace humanav {

enum class Dialect : std::uint8_t { Auto, Dlv, Dlv2, Clingo, Core2 };
std::string_view dialectName(Dialect dialect);
std::optional<Dialect> parseDialect(std::string_view name);  // "auto", "dlv", "dlv2", "clingo", "core2"

// One entry per construct whose availability differs between dialects. Recorded on every IR node
// that uses it, by the builder; read by --from auto, the dialect checks and the emitters.
#define HUMANAV_FEATURES(X)                                                \
  X(DisjunctionV, "disjunction 'v'")                                       \
  X(DisjunctionBar, "disjunction '|'")                                     \
  X(DisjunctionSemicolon, "disjunction ';'")                               \
  X(DisjunctionComma, "disjunction ',' (clingo)")                          \
  X(ConditionalHead, "conditional literal in a head")                      \
  X(ConditionalBody, "conditional literal in a body")                      \
  X(BodySemicolon, "';' as conjunction in a body")                         \
  X(DoubleNegation, "'not not'")                                           \
  X(ClassicalNegation, "classical negation '-p'")                          \
  X(EqualsDouble, "'=='")                                                  \
  X(NotEqualsBang, "'!='")                                                 \
  X(NotEqualsDiamond, "'<>'")                                              \
  X(ChoiceRule, "choice rule '{...}'")                                     \
  X(ChoiceBounds, "choice rule bounds")                                    \
  X(ChoiceCondition, "condition in a choice element")                      \
  X(HeadAggregate, "aggregate in a head")                                  \
  X(AggregateCount, "#count")                                              \
  X(AggregateSum, "#sum")                                                  \
  X(AggregateSumPlus, "#sum+")                                             \
  X(AggregateMin, "#min")                                                  \
  X(AggregateMax, "#max")                                                  \
  X(AggregateTimes, "#times")                                              \
  X(AggregateBareBraces, "'{...}' as #count in a body")                    \
  X(AggregateManyElements, "several aggregate elements ';'")               \
  X(AggregateNonVariableTerms, "non-variable terms in an aggregate tuple") \
  X(AggregateAssignment, "aggregate assignment 'X = #f{...}'")             \
  X(AggregateTwoGuards, "aggregate with guards on both sides")             \
  X(WeakColon, "weak constraint '[W:L]'")                                  \
  X(WeakAt, "weak constraint '[W@L,...]'")                                 \
  X(WeakTerms, "terms in a weak constraint tuple")                         \
  X(Minimize, "#minimize / #maximize")                                     \
  X(ShowSignature, "#show p/n")                                            \
  X(ShowTerm, "#show t : B")                                               \
  X(ShowAll, "#show. / #show")                                             \
  X(Const, "#const")                                                       \
  X(MaxInt, "#maxint")                                                     \
  X(IntBuiltin, "#int(X)")                                                 \
  X(SuccPrec, "#succ / #prec")                                             \
  X(ModBuiltin, "#mod(X,Y,Z)")                                             \
  X(AbsdiffBuiltin, "#absdiff(X,Y,Z)")                                     \
  X(RandBuiltin, "#rand(X,Y,Z)")                                           \
  X(ArithmeticPredicate, "+(X,Y,Z) / *(X,Y,Z)")                            \
  X(ArithmeticInfix, "infix arithmetic + - * /")                           \
  X(ModuloInfix, "'\\' modulo")                                            \
  X(Power, "'**'")                                                         \
  X(AbsoluteValue, "'|X|'")                                                \
  X(Bitwise, "bitwise '&' '?' '^' '~'")                                    \
  X(Interval, "interval 'a..b'")                                           \
  X(IntervalSymbolic, "interval with non-literal bounds")                  \
  X(Pool, "pool 'p(1;2)'")                                                 \
  X(Tuple, "tuple term '(a,b)'")                                           \
  X(FunctionTerm, "function term 'f(t)'")                                  \
  X(ExternalFunction, "'@f(...)'")                                         \
  X(InfSup, "#inf / #sup")                                                 \
  X(TrueFalse, "#true / #false")                                           \
  X(Query, "query 'p(X)?'")                                                \
  X(Include, "#include")                                                   \
  X(ProgramDirective, "#program")                                          \
  X(External, "#external")                                                 \
  X(Heuristic, "#heuristic")                                               \
  X(Defined, "#defined")                                                   \
  X(Project, "#project")                                                   \
  X(Edge, "#edge")                                                         \
  X(Script, "#script")                                                     \
  X(BlockComment, "'%* ... *%' block comment")                             \
  X(StringEscape, "escape in a string")                                    \
  X(NonDecimalNumber, "hexadecimal, octal or binary number")               \
  X(NegativeInteger, "a negative integer or unary minus '-t'")             \
  X(PrimedIdentifier, "identifier with a prime or a leading '_'")          \
  X(Annotation, "DLV2 annotation '%@'")                                    \
  X(PredicateVariableOrString, "variable or string as a predicate name")   \
  X(ComparisonHead, "comparison in a rule head")                           \
  X(PrefixComparison, "prefix comparison '<(X,Y)'")

enum class Feature : std::uint8_t {
#define HUMANAV_FEATURE_ENUM(Name, Text) Name,
  HUMANAV_FEATURES(HUMANAV_FEATURE_ENUM)
#undef HUMANAV_FEATURE_ENUM
      Count
};

std::string_view featureName(Feature feature);  // e.g. "disjunction 'v'"
std::string_view featureId(Feature feature);    // e.g. "DisjunctionV"

class FeatureSet {
 public:
  void add(Feature f) { bits_.set(static_cast<std::size_t>(f)); }
  bool has(Feature f) const { return bits_.test(static_cast<std::size_t>(f)); }
  void merge(const FeatureSet& other) { bits_ |= other.bits_; }
  bool empty() const { return bits_.none(); }
  template <class F>
  void forEach(F&& f) const {
    for (std::size_t i = 0; i < static_cast<std::size_t>(Feature::Count); ++i)
      if (bits_.test(i)) f(static_cast<Feature>(i));
  }

 private:
  std::bitset<static_cast<std::size_t>(Feature::Count)> bits_;
};

// Whether `dialect` has the construct (the table in docs/dialects.md, from ../shared/DIALECTS.md).
bool dialectSupports(Dialect dialect, Feature feature);

}  // namespace humanav
