// Emitters through the real parser: inline programs -> parse -> emit -> exact text, and the
// meaning checked with the clingo binary (DLV programs translated to clingo; clingo programs sent
// through DLV and back).
#include <gtest/gtest.h>

#include <memory>

#include "ClingoOracle.h"
#include "backend/Emitter.h"
#include "frontend/Parser.h"

namespace humanav::test {
namespace {

struct Result {
  backend::EmitResult emitted;
  std::vector<Diagnostic> parse_diagnostics;
  std::vector<Diagnostic> emit_diagnostics;
  std::string errors() const {
    std::string out;
    for (const auto* list : {&parse_diagnostics, &emit_diagnostics})
      for (const Diagnostic& d : *list)
        if (d.severity >= Severity::Error) out += fmt::format("[{}] {}\n", diagInfo(d.diag).id, d.message);
    return out;
  }
  bool refused(const std::string& fragment) const {
    for (const Diagnostic& d : emit_diagnostics)
      if (d.diag == DiagId::NotExpressible && d.message.find(fragment) != std::string::npos) return true;
    return false;
  }
};

class Emitters : public ::testing::Test {
 protected:
  Result convert(const std::string& text, Dialect from, Dialect to) {
    Result r;
    FileId file = sources_->addBuffer(fmt::format("input{}.lp", ++files_), text);
    DiagnosticEngine parse_engine(*sources_);
    frontend::ParseOptions options;
    options.dialect = from;
    ir::Program program = frontend::parseProgram(file, *sources_, parse_engine, options);
    r.parse_diagnostics = parse_engine.pending();
    DiagnosticEngine emit_engine(*sources_);
    backend::EmitOptions emit_options;
    emit_options.target = to;
    r.emitted = backend::emit(program, emit_options, emit_engine);
    r.emit_diagnostics = emit_engine.pending();
    return r;
  }

  std::string text(const std::string& program, Dialect from, Dialect to) {
    Result r = convert(program, from, to);
    EXPECT_TRUE(r.emitted.ok) << r.errors();
    EXPECT_EQ(r.errors(), "");
    return r.emitted.text;
  }

  // DLV text -> clingo text -> clingo's answer sets.
  void expectDlvMeaning(const std::string& dlv, const std::string& expected, const std::string& extra = "") {
    if (!clingoAvailable()) GTEST_SKIP() << "clingo binary not found at " << kClingo;
    Result r = convert(dlv, Dialect::Dlv, Dialect::Clingo);
    ASSERT_TRUE(r.emitted.ok) << r.errors();
    ASSERT_EQ(r.errors(), "");
    auto got = clingoAnswerSets(r.emitted.text, extra);
    ASSERT_TRUE(got) << "clingo failed on:\n" << r.emitted.text;
    EXPECT_EQ(show(*got), show(sets(expected))) << r.emitted.text;
  }

  // clingo text -> DLV text -> parsed as DLV -> clingo text: the same answer sets as the original
  // (DLV's -filter applied, as DLV would apply it).
  void expectDlvRoundTrip(const std::string& clingo, const std::string& expected) {
    if (!clingoAvailable()) GTEST_SKIP() << "clingo binary not found at " << kClingo;
    auto original = clingoAnswerSets(clingo);
    ASSERT_TRUE(original);
    EXPECT_EQ(show(*original), show(sets(expected))) << "the expectation itself is wrong";
    Result dlv = convert(clingo, Dialect::Clingo, Dialect::Dlv);
    ASSERT_TRUE(dlv.emitted.ok) << dlv.errors();
    Result back = convert(dlv.emitted.text, Dialect::Dlv, Dialect::Clingo);
    ASSERT_TRUE(back.emitted.ok) << back.errors() << dlv.emitted.text;
    ASSERT_EQ(back.errors(), "") << dlv.emitted.text;
    auto through = clingoAnswerSets(back.emitted.text);
    ASSERT_TRUE(through) << back.emitted.text;
    std::set<std::string> names;
    bool filter = false;
    for (const std::string& o : dlv.emitted.dlv_options)
      if (o.rfind("-filter=", 0) == 0) {
        filter = true;
        std::stringstream list(o.substr(8));
        for (std::string n; std::getline(list, n, ',');) names.insert(n);
      }
    AnswerSets projected;
    for (const auto& atoms : *through) {
      std::vector<std::string> kept;
      for (const std::string& a : atoms) {
        std::string name = a.substr(a[0] == '-' ? 1 : 0);
        name = name.substr(0, name.find('('));
        if (!filter || names.count(name)) kept.push_back(a);
      }
      projected.insert(kept);
    }
    EXPECT_EQ(show(projected), show(*original)) << "DLV:\n" << dlv.emitted.text << "back:\n" << back.emitted.text;
  }

  std::unique_ptr<SourceManager> sources_ = std::make_unique<SourceManager>();
  int files_ = 0;
};

// ---------------------------------------------------------------- text

TEST_F(Emitters, ClingoIsPrintedInOneConsistentStyle) {
  EXPECT_EQ(text("a;b.  c :- a ; b.\np(X):-q(X),X==1 , X<>2.", Dialect::Clingo, Dialect::Clingo),
            "a | b.\nc :- a, b.\np(X) :- q(X), X = 1, X != 2.\n");
}

TEST_F(Emitters, ConditionalLiteralInABodyKeepsItsConditionApart) {
  // `, s` after a condition would join the condition; clingo needs `;` there.
  EXPECT_EQ(text("t :- p(X) : r(X); s.", Dialect::Clingo, Dialect::Clingo), "t :- p(X) : r(X); s.\n");
}

TEST_F(Emitters, DlvIsPrintedWithItsOwnSpelling) {
  EXPECT_EQ(text("a | b :- c. :~ a. [2@1, a]", Dialect::Clingo, Dialect::Dlv), "a v b :- c.\n:~ a. [2:1]\n");
  EXPECT_EQ(text("a v b. :~ a. [1:2]", Dialect::Dlv, Dialect::Dlv), "a v b.\n:~ a. [1:2]\n");
}

TEST_F(Emitters, PoolArgumentsKeepTheirParentheses) {
  EXPECT_EQ(text("edge(a,(b;c)).", Dialect::Clingo, Dialect::Clingo), "edge(a,(b;c)).\n");
  EXPECT_EQ(text("edge(a,(b;c)).", Dialect::Clingo, Dialect::Dlv), "edge(a,b).\nedge(a,c).\n");
}

TEST_F(Emitters, CommentsAboveStatementsAreKept) {
  EXPECT_EQ(text("% the road\nroad(1).\n", Dialect::Dlv, Dialect::Clingo), "% the road\nroad(1).\n");
}

TEST_F(Emitters, DlvBuiltinsBecomeArithmeticText) {
  EXPECT_EQ(text("#maxint=3. n(X) :- #int(X).", Dialect::Dlv, Dialect::Clingo),
            "#const maxint = 3.\nn(X) :- X = 0..maxint.\n");
}

TEST_F(Emitters, MaxintGoesBackToDlv) {
  std::string clingo = text("#maxint=3. n(X) :- #int(X). s(X,Y) :- #succ(X,Y).", Dialect::Dlv, Dialect::Clingo);
  EXPECT_EQ(text(clingo, Dialect::Clingo, Dialect::Dlv),
            "#maxint = 3.\nn(X) :- #int(X).\ns(X,Y) :- #int(X), Y = X+1, Y <= #maxint.\n");
}

TEST_F(Emitters, RefusalsNameTheConstructAndTheLine) {
  Result r = convert("a.\n#external b.\n", Dialect::Clingo, Dialect::Dlv);
  EXPECT_FALSE(r.emitted.ok);
  EXPECT_TRUE(r.refused("#external")) << r.errors();
  EXPECT_TRUE(r.refused("(line 2)")) << r.errors();
  Result sum_plus = convert("p(1). s(S) :- S = #sum+{X : p(X)}.", Dialect::Clingo, Dialect::Dlv);
  EXPECT_TRUE(sum_plus.refused("#sum+")) << sum_plus.errors();
  Result times = convert("p(2). big :- not #times{X : p(X)} > 1.", Dialect::Dlv, Dialect::Clingo);
  EXPECT_TRUE(times.refused("negated #times")) << times.errors();
  for (const char* clingo_only :
       {"#program step(t).", "#external e.", "#heuristic a. [1,sign]", "a :- b : c.", "#project a/0."}) {
    Result c = convert(clingo_only, Dialect::Clingo, Dialect::Dlv);
    EXPECT_FALSE(c.emitted.ok) << clingo_only;
    EXPECT_TRUE(c.refused("")) << clingo_only << "\n" << c.errors();
  }
}

TEST_F(Emitters, Dlv2AndCore2HaveNoConstantsOrIntervals) {
  const char* program =
      "#const n = 2. p(1..n). q(X+1) :- p(X). :- #count{X : p(X); X : q(X)} > 5. #minimize{X : q(X)}.";
  EXPECT_EQ(text(program, Dialect::Clingo, Dialect::Dlv2),
            "p(1..2).\nq(X+1) :- p(X).\n:- #count{X : p(X); X : q(X)} > 5.\n:~ q(X). [X]\n");
  EXPECT_EQ(text(program, Dialect::Clingo, Dialect::Core2),
            "hv_range(1).\nhv_range(2).\np(R1) :- hv_range(R1).\nq(X+1) :- p(X).\n"
            ":- #count{X : p(X); X : q(X)} > 5.\n#minimize{X : q(X)}.\n");
  Result mod = convert("p(X\\2) :- q(X).", Dialect::Clingo, Dialect::Core2);
  EXPECT_TRUE(mod.refused("modulo")) << mod.errors();
  EXPECT_EQ(text("p(X\\2) :- q(X).", Dialect::Clingo, Dialect::Dlv2), "p(X\\2) :- q(X).\n");
}

TEST_F(Emitters, ShowNothingFiltersOnANameThatNeverHolds) {
  Result r = convert("a. #show.", Dialect::Clingo, Dialect::Dlv);
  ASSERT_TRUE(r.emitted.ok) << r.errors();
  EXPECT_EQ(r.emitted.text, "a.\n");
  EXPECT_EQ(r.emitted.dlv_options, std::vector<std::string>{"-filter=hv_nothing"});
}

TEST_F(Emitters, DlvFilterCannotShowOnlySomeArities) {
  Result r = convert("p(1). p(1,2). #show p/1.", Dialect::Clingo, Dialect::Dlv);
  EXPECT_FALSE(r.emitted.ok);
  EXPECT_TRUE(r.refused("some arities")) << r.errors();
  EXPECT_TRUE(r.emitted.dlv_options.empty());
}

TEST_F(Emitters, ChoiceRulesBecomeDisjunctionsForDlvExceptThroughNonMonotoneAggregates) {
  Result plain = convert("p(1..2). 1 {q(X) : p(X)} 1.", Dialect::Clingo, Dialect::Dlv);
  ASSERT_TRUE(plain.emitted.ok) << plain.errors();
  EXPECT_NE(plain.emitted.text.find("q(X) v hv_not_q(X) :- p(X)."), std::string::npos) << plain.emitted.text;
  EXPECT_EQ(plain.emitted.dlv_options, std::vector<std::string>{"-filter=p,q"});
  EXPECT_TRUE(plain.emitted.dlv_options_for_aux);
  // gringo's reify/example1.lp: through `1 {r; s; not t} 2` a disjunction has one more answer set.
  Result reify = convert("1 { p; t } :- 1 { r; s; not t } 2.", Dialect::Clingo, Dialect::Dlv);
  EXPECT_FALSE(reify.emitted.ok);
  EXPECT_TRUE(reify.refused("aggregate other than")) << reify.errors();
}

TEST_F(Emitters, VariablesAsPredicateNamesAreRenamedForClingo) {
  // DLV and DLV2 name predicates with variables and strings; clingo and ASP-Core-2 get a fresh
  // lowercase spelling, and the result says which, so that answer sets can be shown as written.
  Result r = convert("Q :- a. a. \"kevin alone\" :- Q. q.", Dialect::Dlv2, Dialect::Clingo);
  ASSERT_TRUE(r.emitted.ok) << r.errors();
  EXPECT_EQ(r.emitted.text, "q_2 :- a.\na.\nkevin_alone :- q_2.\nq.\n");
  EXPECT_EQ(r.emitted.renamed_predicates,
            (std::vector<std::pair<std::string, std::string>>{{"kevin_alone", "\"kevin alone\""}, {"q_2", "Q"}}));
  EXPECT_EQ(text("Q :- a. a.", Dialect::Dlv2, Dialect::Dlv2), "Q :- a.\na.\n");
  EXPECT_EQ(text("Q :- a. a.", Dialect::Dlv, Dialect::Dlv), "Q :- a.\na.\n");
}

// ---------------------------------------------------------------- DLV meaning, solved by clingo

TEST_F(Emitters, DlvWeakConstraintCountsEveryGroundInstance) {
  // x pays twice (two instances), y once: y alone is optimal. Without tuple terms clingo would
  // collapse x's violations to one and find both optimal.
  expectDlvMeaning("p(1). p(2). x v y. :~ x, p(X). [1:1] :~ y. [1:1]", "{p(1) p(2) y}");
}

TEST_F(Emitters, DlvWeakConstraintCountsAnonymousInstances) {
  expectDlvMeaning("p(1,a). p(1,b). x v y. :~ x, p(X,_). [1:1] :~ y. [1:1]", "{p(1,a) p(1,b) y}");
}

TEST_F(Emitters, DistinctDlvWeakConstraintsNeverCollapse) {
  // a pays 2+2, b pays 3: b is optimal in DLV (clingo without tags: a pays 2 only).
  expectDlvMeaning("a v b. c. :~ a. [2:1] :~ a, c. [2:1] :~ b. [3:1]", "{b c}");
}

TEST_F(Emitters, DlvWeakConstraintLevels) {
  // Level 2 matters more than any weight at level 1.
  expectDlvMeaning("a v b. :~ a. [1:2] :~ b. [5:1]", "{b}");
}

TEST_F(Emitters, DlvIntAndMaxint) { expectDlvMeaning("#maxint=3. n(X) :- #int(X).", "{n(0) n(1) n(2) n(3)}"); }

TEST_F(Emitters, DlvSuccAndPrec) {
  expectDlvMeaning("#maxint=2. s(X,Y) :- #succ(X,Y). p(X,Y) :- #prec(X,Y).", "{s(0,1) s(1,2) p(1,0) p(2,1)}");
}

TEST_F(Emitters, DlvArithmeticPredicatesStayWithinMaxint) {
  expectDlvMeaning("#maxint=2. p(X,Y,Z) :- +(X,Y,Z).", "{p(0,0,0) p(0,1,1) p(1,0,1) p(0,2,2) p(1,1,2) p(2,0,2)}");
  expectDlvMeaning("#maxint=2. t(X,Y,Z) :- *(X,Y,Z).",
                   "{t(0,0,0) t(0,1,0) t(0,2,0) t(1,0,0) t(2,0,0) t(1,1,1) t(1,2,2) t(2,1,2)}");
}

TEST_F(Emitters, DlvModAndAbsdiff) {
  expectDlvMeaning("#maxint=5. m(Z) :- #mod(5,3,Z). d(Z) :- #absdiff(1,4,Z).", "{m(2) d(3)}");
}

TEST_F(Emitters, DlvDisjunctionNegationAndInequality) {
  expectDlvMeaning("a v b. -c :- a. d :- b, X = 1, Y = 2, X <> Y. e :- not a.", "{a -c; b d e}");
}

TEST_F(Emitters, DlvAggregates) {
  expectDlvMeaning(
      "p(1). p(3). c(N) :- N = #count{X : p(X)}. s(S) :- S = #sum{X : p(X)}. "
      "lo(M) :- M = #min{X : p(X)}. hi(M) :- M = #max{X : p(X)}. two :- 2 <= #count{X : p(X)} <= 2.",
      "{p(1) p(3) c(2) s(4) lo(1) hi(3) two}");
}

TEST_F(Emitters, DlvQueryAsksForBraveOrCautiousConsequences) {
  if (!clingoAvailable()) GTEST_SKIP() << "clingo binary not found";
  Result r = convert("p(1). p(2) v q. p(X)?", Dialect::Dlv, Dialect::Clingo);
  ASSERT_TRUE(r.emitted.ok) << r.errors();
  EXPECT_TRUE(r.emitted.has_query);
  EXPECT_EQ(r.emitted.shown, std::vector<std::string>{"p/1"});
  auto brave = clingoAnswerSets(r.emitted.text, "--enum-mode=brave");
  auto cautious = clingoAnswerSets(r.emitted.text, "--enum-mode=cautious");
  ASSERT_TRUE(brave && cautious) << r.emitted.text;
  // Consequences are reported as the last model of each mode.
  EXPECT_TRUE(brave->count({"p(1)", "p(2)"})) << show(*brave);
  EXPECT_TRUE(cautious->count({"p(1)"})) << show(*cautious);
}

// ---------------------------------------------------------------- clingo -> DLV -> clingo

TEST_F(Emitters, RoundTripIntervalsAndConstants) {
  expectDlvRoundTrip("#const n = 4. p(1..3). q(X) :- p(X), X > 1. r(Y) :- Y = 2..n.",
                     "{p(1) p(2) p(3) q(2) q(3) r(2) r(3) r(4)}");
}

TEST_F(Emitters, RoundTripSeveralAggregateElementsAreAUnion) {
  expectDlvRoundTrip("p(1;2). q(2;3). c(N) :- N = #count{X : p(X); X : q(X)}.", "{p(1) p(2) q(2) q(3) c(3)}");
}

TEST_F(Emitters, RoundTripAggregateSetSemantics) {
  expectDlvRoundTrip("p(1,2). p(2,2). s(S) :- S = #sum{W : p(X,W)}. t(S) :- S = #sum{W,X : p(X,W)}.",
                     "{p(1,2) p(2,2) s(2) t(4)}");
}

TEST_F(Emitters, RoundTripAggregateWithGlobalVariables) {
  expectDlvRoundTrip("n(1..2). e(1,a). e(1,b). f(1,a). f(2,c). c(N,K) :- n(N), K = #count{Y : e(N,Y); Y : f(N,Y)}.",
                     "{n(1) n(2) e(1,a) e(1,b) f(1,a) f(2,c) c(1,2) c(2,1)}");
}

TEST_F(Emitters, RoundTripCountOfLiterals) {
  expectDlvRoundTrip("p(1..3). ok :- 2 { p(1..3); q } 3.", "{p(1) p(2) p(3) ok}");
}

TEST_F(Emitters, RoundTripInequalityGuardAndMinMax) {
  expectDlvRoundTrip("p(3;5). ok :- #count{X : p(X)} != 3. lo(M) :- M = #min{X : p(X)}. hi(M) :- M = #max{X : p(X)}.",
                     "{p(3) p(5) ok lo(3) hi(5)}");
}

TEST_F(Emitters, RoundTripWeakConstraintTuplesCollapseAsInClingo) {
  // clingo: a pays the tuple (1@1) once although p has two instances; b pays 2. a is optimal.
  expectDlvRoundTrip("p(1..2). a | b. :~ a, p(X). [1@1] :~ b. [2@1]", "{p(1) p(2) a}");
}

TEST_F(Emitters, RoundTripMinimizeWithSharedTuples) {
  // Every y(X) pays the same tuple (1,y): choosing y everywhere costs 1.
  expectDlvRoundTrip("p(1..3). x(X) | y(X) :- p(X). #minimize{X,x : x(X); 1,y : y(X)}.",
                     "{p(1) p(2) p(3) y(1) y(2) y(3)}");
}

TEST_F(Emitters, MaximizeIsRefusedForDlv) {
  // Maximising needs negated weights, and DLV's integers are non-negative.
  Result r = convert("a | b. #maximize{2 : a; 1 : b}.", Dialect::Clingo, Dialect::Dlv);
  EXPECT_FALSE(r.emitted.ok);
  EXPECT_TRUE(r.refused("#maximize")) << r.errors();
}

TEST_F(Emitters, RoundTripShowTermsAndSignatures) {
  // A term shown alone hides nothing.
  expectDlvRoundTrip("p(1..3). #show q(X) : p(X), X > 1.", "{p(1) p(2) p(3) q(2) q(3)}");
  expectDlvRoundTrip("p(1..3). #show q(X) : p(X), X > 1. #show r/0.", "{q(2) q(3)}");
  expectDlvRoundTrip("a. b. #show. #show a/0.", "{a}");
}

TEST_F(Emitters, RoundTripArithmetic) {
  expectDlvRoundTrip("n(1..3). sq(X,X*X+1) :- n(X). m(X,X\\2) :- n(X). d(X,|X-3|) :- n(X).",
                     "{n(1) n(2) n(3) sq(1,2) sq(2,5) sq(3,10) m(1,1) m(2,0) m(3,1) d(1,2) d(2,1) d(3,0)}");
}

TEST_F(Emitters, RoundTripNegation) { expectDlvRoundTrip("-a. b :- -a. c :- not b.", "{-a b}"); }

}  // namespace
}  // namespace humanav::test
