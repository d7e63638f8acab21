// Every construct of the union grammar (issue 2, item 2) parses into the right IR, with its
// dialect features recorded on the statement and the program.
#include "ParseTestSupport.h"

namespace humanav::frontend::testing {
namespace {

struct Case {
  const char* text;
  Dialect dialect;
  const char* dump;               // ir::dumpProgram of the result
  std::vector<Feature> features;  // must be recorded
};

class Constructs : public ::testing::TestWithParam<Case> {};

TEST_P(Constructs, ParseIntoTheExpectedIr) {
  const Case& c = GetParam();
  ParseOptions options;
  options.allow_scripts = true;  // `@f(...)` is refused in untrusted input (errors_test); here it is read
  Parsed p = parseOk(c.text, c.dialect, options);
  EXPECT_EQ(p.dump(), c.dump) << c.text;
  for (Feature f : c.features) {
    EXPECT_TRUE(p.program.features.has(f)) << c.text << ": missing " << featureName(f);
    bool on_statement = false;
    for (const auto& s : p.program.statements) on_statement = on_statement || s.features.has(f);
    EXPECT_TRUE(on_statement) << c.text << ": no statement records " << featureName(f);
  }
}

const Case kCases[] = {
    // facts, rules, constraints
    {"p.", Dialect::Auto, "rule p.\n", {}},
    {"edge(1,2,\"n3\").", Dialect::Auto, "rule edge(1,2,\"n3\").\n", {}},
    {"p(X) :- q(X), not r(X).", Dialect::Auto, "rule p(X) :- q(X), not r(X).\n", {}},
    {":- p(X), q(X).", Dialect::Auto, "rule :- p(X), q(X).\n", {}},
    // disjunction in all three spellings
    {"a v b :- c.", Dialect::Dlv, "rule a | b :- c.\n", {Feature::DisjunctionV}},
    {"a | b :- c.", Dialect::Dlv2, "rule a | b :- c.\n", {Feature::DisjunctionBar}},
    {"a ; b :- c.", Dialect::Clingo, "rule a | b :- c.\n", {Feature::DisjunctionSemicolon}},
    {"a, b :- c.", Dialect::Clingo, "rule a | b :- c.\n", {Feature::DisjunctionComma}},
    {"a : c, b :- d.", Dialect::Clingo, "rule a:c, b :- d.\n", {Feature::ConditionalHead}},
    {"p(v). v :- a.", Dialect::Clingo, "rule p(v).\nrule v :- a.\n", {}},
    // weak constraints, both forms
    {":~ p(X). [1@2, X]", Dialect::Clingo, "weak-constraint :~ p(X). [1@2,X]\n", {Feature::WeakAt, Feature::WeakTerms}},
    {":~ p(X). [3:2]", Dialect::Dlv, "weak-constraint :~ p(X). [3@2] (dlv)\n", {Feature::WeakColon}},
    {":~ p(X). [3:]", Dialect::Dlv, "weak-constraint :~ p(X). [3] (dlv)\n", {Feature::WeakColon}},
    {":~ p(X).", Dialect::Dlv, "weak-constraint :~ p(X). [1] (dlv)\n", {Feature::WeakColon}},
    // choice rules
    {"{a; b}.", Dialect::Clingo, "rule {a; b}.\n", {Feature::ChoiceRule}},
    {"1 {a; b} 2 :- c.",
     Dialect::Clingo,
     "rule 1 <= {a; b} <= 2 :- c.\n",
     {Feature::ChoiceRule, Feature::ChoiceBounds}},
    {"{p(X) : q(X)} = 1.",
     Dialect::Clingo,
     "rule {p(X):q(X)} = 1.\n",
     {Feature::ChoiceCondition, Feature::ChoiceBounds}},
    {"1 < {a; b}.", Dialect::Dlv2, "rule 1 < {a; b}.\n", {Feature::ChoiceRule}},
    // conditional literals
    {"p(X) : q(X) :- r.", Dialect::Clingo, "rule p(X):q(X) :- r.\n", {Feature::ConditionalHead}},
    {"a :- p(X) : q(X).", Dialect::Clingo, "rule a :- p(X):q(X).\n", {Feature::ConditionalBody}},
    // aggregates
    {":- #count{T : cross_left(T)} = 0.",
     Dialect::Dlv,
     "rule :- #count{T:cross_left(T)} = 0.\n",
     {Feature::AggregateCount}},
    {"s(S) :- S = #sum{W,X : p(X,W)}.",
     Dialect::Clingo,
     "rule s(S) :- S = #sum{W,X:p(X,W)}.\n",
     {Feature::AggregateSum, Feature::AggregateAssignment}},
    {"s :- #sum+{W : p(W)} > 1.", Dialect::Clingo, "rule s :- #sum+{W:p(W)} > 1.\n", {Feature::AggregateSumPlus}},
    {"m(M) :- #min{X : p(X)} = M.",
     Dialect::Dlv,
     "rule m(M) :- #min{X:p(X)} = M.\n",
     {Feature::AggregateMin, Feature::AggregateAssignment}},
    {"m :- 1 < #max{X : p(X)} < 5.",
     Dialect::Dlv,
     "rule m :- 1 < #max{X:p(X)} < 5.\n",
     {Feature::AggregateMax, Feature::AggregateTwoGuards}},
    {"t(T) :- T = #times{X : p(X)}.", Dialect::Dlv, "rule t(T) :- T = #times{X:p(X)}.\n", {Feature::AggregateTimes}},
    {"c :- #count{X : p(X) ; Y : q(Y)} > 1.",
     Dialect::Clingo,
     "rule c :- #count{X:p(X); Y:q(Y)} > 1.\n",
     {Feature::AggregateManyElements}},
    {"c :- #count{1,a : p} > 0.",
     Dialect::Clingo,
     "rule c :- #count{1,a:p} > 0.\n",
     {Feature::AggregateNonVariableTerms}},
    {"c :- {p(X) : q(X)} > 1.",
     Dialect::Clingo,
     "rule c :- #count{p(X):p(X), q(X)} > 1.\n",
     {Feature::AggregateBareBraces}},
    {"#count{X : p(X) : q(X)} = 1 :- r.",
     Dialect::Clingo,
     "rule #count{X:p(X):q(X)} = 1 :- r.\n",
     {Feature::HeadAggregate}},
    // comparisons
    {"a :- X = Y, X == Y, X != Y, X <> Y, X < Y, X <= Y, X > Y, X >= Y, p(X,Y).",
     Dialect::Clingo,
     "rule a :- X=Y, X=Y, X!=Y, X!=Y, X<Y, X<=Y, X>Y, X>=Y, p(X,Y).\n",
     {Feature::EqualsDouble, Feature::NotEqualsBang, Feature::NotEqualsDiamond}},
    // arithmetic
    {"a(Z) :- p(X,Y), Z = X+Y*2-X/Y.",
     Dialect::Dlv,
     "rule a(Z) :- p(X,Y), Z=((X+(Y*2))-(X/Y)).\n",
     {Feature::ArithmeticInfix}},
    {"a(Z) :- p(X,Y), Z = X\\Y.", Dialect::Clingo, "rule a(Z) :- p(X,Y), Z=(X\\Y).\n", {Feature::ModuloInfix}},
    {"a(Z) :- p(X), Z = X**2**3.", Dialect::Clingo, "rule a(Z) :- p(X), Z=(X**(2**3)).\n", {Feature::Power}},
    {"a(Z) :- p(X), Z = |X-3|.", Dialect::Clingo, "rule a(Z) :- p(X), Z=|(X-3)|.\n", {Feature::AbsoluteValue}},
    {"a(Z) :- p(X), Z = -X.", Dialect::Clingo, "rule a(Z) :- p(X), Z=-(X).\n", {}},
    {"a(-3).", Dialect::Clingo, "rule a(-3).\n", {}},
    {"a(Z) :- p(X), Z = @f(X).", Dialect::Clingo, "rule a(Z) :- p(X), Z=@f(X).\n", {Feature::ExternalFunction}},
    {"a(Z) :- p(X), Z = (X & 3) ? (X ^ 1).",
     Dialect::Clingo,
     "rule a(Z) :- p(X), Z=((X&3)?(X^1)).\n",
     {Feature::Bitwise}},
    // intervals and pools
    {"p(1..3).", Dialect::Dlv, "rule p((1..3)).\n", {Feature::Interval}},
    {"p(1..n).", Dialect::Clingo, "rule p((1..n)).\n", {Feature::Interval, Feature::IntervalSymbolic}},
    {"p(1;2).", Dialect::Clingo, "rule p((1;2)).\n", {Feature::Pool}},
    {"p(1,2;3,4).", Dialect::Clingo, "rule p(1,2).\nrule p(3,4).\n", {Feature::Pool}},
    {"p((1,2)).", Dialect::Clingo, "rule p((1,2)).\n", {Feature::Tuple}},
    {"p(f(a)).", Dialect::Dlv, "rule p(f(a)).\n", {Feature::FunctionTerm}},
    // strings
    {"p(\"a\\\"b\").", Dialect::Clingo, "rule p(\"a\\\"b\").\n", {Feature::StringEscape}},
    // negation
    {"-p(X) :- q(X).", Dialect::Dlv, "rule -p(X) :- q(X).\n", {Feature::ClassicalNegation}},
    {"a :- not not b.", Dialect::Clingo, "rule a :- not not b.\n", {Feature::DoubleNegation}},
    {"a :- b; c.", Dialect::Clingo, "rule a :- b, c.\n", {Feature::BodySemicolon}},
    // DLV built-ins
    {"n(X) :- #int(X).", Dialect::Dlv, "rule n(X) :- #int(X).\n", {Feature::IntBuiltin}},
    {"n(X,Y) :- #succ(X,Y), #prec(Y,X), n(X).",
     Dialect::Dlv,
     "rule n(X,Y) :- #succ(X,Y), #prec(Y,X), n(X).\n",
     {Feature::SuccPrec}},
    {"m(Z) :- #mod(7,3,Z).", Dialect::Dlv, "rule m(Z) :- #mod(7,3,Z).\n", {Feature::ModBuiltin}},
    {"m(Z) :- #absdiff(7,3,Z).", Dialect::Dlv, "rule m(Z) :- #absdiff(7,3,Z).\n", {Feature::AbsdiffBuiltin}},
    {"m(Z) :- +(1,2,Z), *(2,3,W), p(W).",
     Dialect::Dlv,
     "rule m(Z) :- +(1,2,Z), *(2,3,W), p(W).\n",
     {Feature::ArithmeticPredicate}},
    {"#maxint = 10.", Dialect::Dlv, "maxint #maxint = 10.\n", {Feature::MaxInt}},
    {"p(X) :- X = #maxint.", Dialect::Dlv, "rule p(X) :- X=#maxint.\n", {Feature::MaxInt}},
    // queries
    {"p(X)?", Dialect::Dlv, "query p(X)?\n", {Feature::Query}},
    // directives
    {"#const n = 3.", Dialect::Clingo, "const #const n = 3.\n", {Feature::Const}},
    {"#show p/2.", Dialect::Clingo, "show #show p/2.\n", {Feature::ShowSignature}},
    {"#show -p/2.", Dialect::Clingo, "show #show -p/2.\n", {Feature::ShowSignature}},
    {"#show.", Dialect::Clingo, "show #show.\n", {Feature::ShowAll}},
    {"#show f(X) : p(X).", Dialect::Clingo, "show #show f(X) : p(X).\n", {Feature::ShowTerm}},
    {"#program step(t).", Dialect::Clingo, "program #program step(t).\n", {Feature::ProgramDirective}},
    {"#external e(X) : p(X). [true]", Dialect::Clingo, "external #external e(X) : p(X). [true]\n", {Feature::External}},
    {"#minimize{ W@1,X : p(X,W) }.", Dialect::Clingo, "optimize #minimize{W@1,X:p(X,W)}.\n", {Feature::Minimize}},
    {"#maximize{ W,X : p(X,W) }.", Dialect::Clingo, "optimize #maximize{W,X:p(X,W)}.\n", {Feature::Minimize}},
    {"#heuristic a : b. [1@2, sign]",
     Dialect::Clingo,
     "heuristic #heuristic a : b. [1@2,sign]\n",
     {Feature::Heuristic}},
    {"#defined p/1.", Dialect::Clingo, "defined #defined p/1.\n", {Feature::Defined}},
    {"#project p/1.", Dialect::Clingo, "project-signature #project p/1.\n", {Feature::Project}},
    {"#project p(X) : q(X).", Dialect::Clingo, "project-atom #project p(X) : q(X).\n", {Feature::Project}},
    {"#edge (a,b) ; (c,d) : e.", Dialect::Clingo, "edge #edge (a,b); (c,d) : e.\n", {Feature::Edge}},
    {"#include <incmode>.", Dialect::Clingo, "include #include <incmode>.\n", {Feature::Include}},
    {"a :- #true. b :- not #false.",
     Dialect::Clingo,
     "rule a :- #true.\nrule b :- not #false.\n",
     {Feature::TrueFalse}},
    {"a(#inf). a(#sup).", Dialect::Clingo, "rule a(#inf).\nrule a(#sup).\n", {Feature::InfSup}},
    // comments
    {"%* block\n comment *% a.", Dialect::Clingo, "rule a.\n", {Feature::BlockComment}},
    // DLV2 specifics
    {"Q :- P(a).", Dialect::Dlv2, "rule Q :- P(a).\n", {Feature::PredicateVariableOrString}},
};

INSTANTIATE_TEST_SUITE_P(Grammar, Constructs, ::testing::ValuesIn(kCases));

TEST(ConditionalLiterals, ConditionExtendsOverCommasAsInClingo) {
  // clingo: the condition of `p(X) : not q(Y), r(X)` is `not q(Y), r(X)`; ';' ends it.
  Parsed p = parseOk("a :- p(X) : not q(Y), r(X).\nb :- p(X) : q(X); r.", Dialect::Clingo);
  const auto& first = p.program.statements.at(0).as<ir::Rule>().body;
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(first[0].conditional);
  ASSERT_EQ(first[0].condition.size(), 2u);
  EXPECT_EQ(first[0].condition[0].sign, ir::NafSign::Not);
  const auto& second = p.program.statements.at(1).as<ir::Rule>().body;
  ASSERT_EQ(second.size(), 2u);
  EXPECT_EQ(second[0].condition.size(), 1u);
}

TEST(Comments, PercentLinesDirectlyAboveAreKept) {
  Parsed p = parseOk("% unrelated\n\n% The car must turn left.\n% Exactly once.\n:- p.\nq. % trailing\nr.\n");
  ASSERT_EQ(p.program.statements.size(), 3u);
  EXPECT_EQ(p.program.statements[0].comments, (std::vector<std::string>{"The car must turn left.", "Exactly once."}));
  EXPECT_TRUE(p.program.statements[1].comments.empty());
  EXPECT_TRUE(p.program.statements[2].comments.empty());  // "% trailing" belongs to q's line
  EXPECT_EQ(p.program.statements[1].trailing_comments, std::vector<std::string>{"trailing"});
  EXPECT_TRUE(p.program.statements[2].trailing_comments.empty());
}

TEST(Comments, CommentsOnAStatementsLinesAndAfterTheLastOneAreKept) {
  Parsed p =
      parseOk("p :- q, % inside\n  r. % after\ns.% tight\n%* block *% t.\n% end one\n\n% end two\n", Dialect::Clingo);
  ASSERT_EQ(p.program.statements.size(), 3u);
  EXPECT_EQ(p.program.statements[0].trailing_comments, (std::vector<std::string>{"inside", "after"}));
  EXPECT_EQ(p.program.statements[1].trailing_comments, std::vector<std::string>{"tight"});
  EXPECT_TRUE(p.program.statements[2].trailing_comments.empty());  // a block comment is not kept
  EXPECT_EQ(p.program.end_comments, (std::vector<std::string>{"end one", "end two"}));
  // Comments between statements are not end comments; `%@` after a statement is DLV2's annotation
  // of the next one where DLV2 may be meant, a comment for DLV.
  Parsed between = parseOk("% above\na.\n% between\nb.\n", Dialect::Clingo);
  EXPECT_TRUE(between.program.end_comments.empty());
  Parsed dlv = parseOk("a. %@note\nb.\n", Dialect::Dlv);
  EXPECT_EQ(dlv.program.statements[0].trailing_comments, std::vector<std::string>{"@note"});
}

TEST(Ranges, StatementAndTermRangesAreByteOffsets) {
  Parsed p = parseOk("a.\n  p(X, \"ü\", 12) :- q(X).\n");
  ASSERT_EQ(p.program.statements.size(), 2u);
  const auto& s = p.program.statements[1];
  EXPECT_EQ(p.sources->text(s.range), "p(X, \"ü\", 12) :- q(X).");
  const auto& head = s.as<ir::Rule>().head.disjuncts.at(0).atom;
  EXPECT_EQ(p.sources->text(head.args[1].range), "\"ü\"");
  EXPECT_EQ(p.sources->text(head.args[2].range), "12");  // after a non-ASCII string: code points vs bytes
  auto loc = p.sources->presumedBegin(head.args[2].range);
  EXPECT_EQ(loc.line, 2u);
  EXPECT_EQ(loc.column, 13u);  // ranges are bytes, columns code points (ü is one column)
}

}  // namespace
}  // namespace humanav::frontend::testing
