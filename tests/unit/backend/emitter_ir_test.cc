// Emitters on hand-built IR: exact text for every target and every conversion trap, independent of
// the parser.
#include <gtest/gtest.h>

#include "IrBuilder.h"
#include "backend/Emitter.h"

namespace humanav::test {
namespace {

using backend::emit;
using backend::EmitOptions;
using backend::EmitResult;

struct Emitted {
  EmitResult result;
  std::vector<Diagnostic> diagnostics;
};

class EmitterIr : public ::testing::Test {
 protected:
  Emitted run(const Program& program, Dialect target, bool keep_comments = true) {
    DiagnosticEngine engine(sources_);
    EmitOptions options;
    options.target = target;
    options.keep_comments = keep_comments;
    Emitted out{emit(program, options, engine), engine.pending()};
    return out;
  }
  std::string text(const Program& program, Dialect target) {
    Emitted e = run(program, target);
    EXPECT_TRUE(e.result.ok) << e.result.text;
    for (const Diagnostic& d : e.diagnostics) ADD_FAILURE() << d.message;
    return e.result.text;
  }
  SourceManager sources_;
};

bool hasNotExpressible(const Emitted& e, const std::string& fragment) {
  for (const Diagnostic& d : e.diagnostics)
    if (d.diag == DiagId::NotExpressible && d.message.find(fragment) != std::string::npos) return true;
  return false;
}

TEST_F(EmitterIr, RulesFactsAndConstraintsInEveryTarget) {
  Program p = Prog({
      Fact(A("node", {I(1)})),
      Rl({Pos(A("a")), Pos(A("b"))}, {Pos(A("c"))}),
      Rl({}, {Pos(A("p", {V("X")})), Not(A("q", {V("X")})), Cmp(CompareOp::Ne, V("X"), I(2))}),
      Fact(A("q", {I(1)}, true)),
  });
  EXPECT_EQ(text(p, Dialect::Clingo), "node(1).\na | b :- c.\n:- p(X), not q(X), X != 2.\n-q(1).\n");
  EXPECT_EQ(text(p, Dialect::Dlv), "node(1).\na v b :- c.\n:- p(X), not q(X), X != 2.\n-q(1).\n");
  EXPECT_EQ(text(p, Dialect::Core2), "node(1).\na | b :- c.\n:- p(X), not q(X), X <> 2.\n-q(1).\n");
}

TEST_F(EmitterIr, TermsKeepPrecedenceWithMinimalParentheses) {
  Term sum = Term::binary(BinaryOp::Add, V("X"), Term::binary(BinaryOp::Mul, V("Y"), I(2)));
  Term product = Term::binary(BinaryOp::Mul, Term::binary(BinaryOp::Add, V("X"), V("Y")), I(2));
  Term minus = Term::binary(BinaryOp::Sub, V("X"), Term::binary(BinaryOp::Sub, V("Y"), I(-1)));
  Program p = Prog({Rl({Pos(A("p", {sum, product, minus}))}, {Pos(A("q", {V("X"), V("Y")}))})});
  EXPECT_EQ(text(p, Dialect::Clingo), "p(X+Y*2,(X+Y)*2,X-(Y-(-1))) :- q(X,Y).\n");
}

TEST_F(EmitterIr, DlvWeakConstraintGetsTheGlobalVariablesAsTuple) {
  // DLV pays every violated instance; without the tuple clingo would pay once.
  Program p = Prog({Weak({Pos(A("p", {V("X"), Anon()})), Not(A("q", {V("X")}))}, I(1), I(2), {}, true)});
  EXPECT_EQ(text(p, Dialect::Clingo), ":~ p(X,Anon1), not q(X). [1@2,X,Anon1]\n");
}

TEST_F(EmitterIr, SeveralDlvWeakConstraintsAreTaggedApart) {
  Program p =
      Prog({Weak({Pos(A("a"))}, I(1), std::nullopt, {}, true), Weak({Pos(A("b"))}, I(1), std::nullopt, {}, true)});
  EXPECT_EQ(text(p, Dialect::Clingo), ":~ a. [1@1,1]\n:~ b. [1@1,2]\n");
  EXPECT_EQ(text(p, Dialect::Dlv), ":~ a. [1:]\n:~ b. [1:]\n");
}

TEST_F(EmitterIr, ClingoWeakConstraintWhoseTupleDeterminesTheInstanceStaysDirectInDlv) {
  Program p = Prog({Weak({Pos(A("p", {V("X")}))}, I(3), I(1), {V("X")}, false)});
  EXPECT_EQ(text(p, Dialect::Dlv), ":~ p(X). [3:1]\n");
}

TEST_F(EmitterIr, ClingoWeakConstraintsThatShareTuplesAreProjected) {
  // Both constraints pay the tuple (1,1,()) once in clingo: DLV must see one projected instance.
  Program p = Prog({Weak({Pos(A("p", {V("X")}))}, I(1), I(1), {}, false), Weak({Pos(A("b"))}, I(1), I(1), {}, false)});
  EXPECT_EQ(text(p, Dialect::Dlv), "hv_cost(1,2) :- p(X).\nhv_cost(1,2) :- b.\n:~ hv_cost(W1,L1). [W1:L1]\n");
}

TEST_F(EmitterIr, MinimizeAndMaximizeBecomeWeakConstraintsForDlv) {
  Program p = Prog({
      Minimize({OptElem(V("C"), I(1), {V("X")}, {Pos(A("cost", {V("X"), V("C")}))}),
                OptElem(I(2), std::nullopt, {}, {Pos(A("late"))})}),
      Minimize({OptElem(V("C"), I(1), {V("X")}, {Pos(A("gain", {V("X"), V("C")}))})}, true),
  });
  // Classic DLV: #minimize becomes a projected cost; #maximize would need negated weights, which
  // DLV's integers (0..#maxint) cannot hold, so only the minimize part is expressible.
  Program minimize_only = Prog({
      Minimize({OptElem(V("C"), I(1), {V("X")}, {Pos(A("cost", {V("X"), V("C")}))}),
                OptElem(I(2), std::nullopt, {}, {Pos(A("late"))})}),
  });
  EXPECT_EQ(text(minimize_only, Dialect::Dlv),
            "hv_cost(C,2,1,X) :- cost(X,C).\n"
            "hv_cost(2,1,0,0) :- late.\n"
            ":~ hv_cost(W1,L1,N1,T1). [W1:L1]\n");
  // DLV2 would silently ignore #minimize: it gets weak constraints too.
  EXPECT_EQ(text(p, Dialect::Dlv2), ":~ cost(X,C). [C@1,X]\n:~ late. [2]\n:~ gain(X,C). [-C@1,X]\n");
  EXPECT_EQ(text(p, Dialect::Clingo), "#minimize{C@1,X : cost(X,C); 2 : late}.\n#maximize{C@1,X : gain(X,C)}.\n");
}

TEST_F(EmitterIr, MaxintAndIntBecomeAConstantAndAnInterval) {
  Program p = Prog({MaxInt(5), Rl({Pos(A("num", {V("X")}))}, {Bi(BuiltinKind::Int, {V("X")})})});
  EXPECT_EQ(text(p, Dialect::Clingo), "#const maxint = 5.\nnum(X) :- X = 0..maxint.\n");
  EXPECT_EQ(text(p, Dialect::Dlv), "#maxint = 5.\nnum(X) :- #int(X).\n");
}

TEST_F(EmitterIr, IntWithoutMaxintIsRefused) {
  Program p = Prog({Rl({Pos(A("num", {V("X")}))}, {Bi(BuiltinKind::Int, {V("X")})})});
  Emitted e = run(p, Dialect::Clingo);
  EXPECT_FALSE(e.result.ok);
  EXPECT_TRUE(hasNotExpressible(e, "#int")) << e.result.text;
  EXPECT_EQ(e.result.text, "");
}

TEST_F(EmitterIr, ArithmeticBuiltinsGetDomainGuards) {
  Program p = Prog({
      MaxInt(9),
      Rl({Pos(A("next", {V("X"), V("Y")}))}, {Pos(A("n", {V("X")})), Bi(BuiltinKind::Succ, {V("X"), V("Y")})}),
      Rl({Pos(A("s", {V("Z")}))},
         {Pos(A("n", {V("X")})), Pos(A("n", {V("Y")})), Bi(BuiltinKind::Plus, {V("X"), V("Y"), V("Z")})}),
      Rl({Pos(A("m", {V("Z")}))}, {Pos(A("n", {V("X")})), Bi(BuiltinKind::Mod, {V("X"), I(3), V("Z")})}),
      Rl({Pos(A("d", {V("Z")}))}, {Pos(A("n", {V("X")})), Bi(BuiltinKind::Absdiff, {V("X"), I(4), V("Z")})}),
  });
  EXPECT_EQ(text(p, Dialect::Clingo),
            "#const maxint = 9.\n"
            "next(X,Y) :- n(X), X = 0..maxint, Y = X+1, Y <= maxint.\n"
            "s(Z) :- n(X), n(Y), X = 0..maxint, Y = 0..maxint, Z = X+Y, Z <= maxint.\n"
            "m(Z) :- n(X), X = 0..maxint, Z = X\\3.\n"
            "d(Z) :- n(X), X = 0..maxint, Z = |X-4|.\n");
}

TEST_F(EmitterIr, ClingoArithmeticIsFlattenedForDlv) {
  Term next = Term::binary(BinaryOp::Add, V("T"), I(1));
  Program p = Prog({
      Rl({Pos(A("at", {next}))}, {Pos(A("at", {V("T")})), Pos(A("step", {next}))}),
      Rl({Pos(A("r", {V("Z")}))},
         {Pos(A("n", {V("X")})), Cmp(CompareOp::Eq, V("Z"), Term::binary(BinaryOp::Mod, V("X"), I(2)))}),
      Rl({Pos(A("r", {Term::binary(BinaryOp::Add, I(1), I(2))}))}, {}),
  });
  EXPECT_EQ(text(p, Dialect::Dlv),
            "at(E2) :- at(T), step(E1), E1 = T+1, E2 = T+1.\n"
            "r(Z) :- n(X), #mod(X,2,Z).\n"
            "r(3).\n");
}

TEST_F(EmitterIr, DlvQueryBecomesShowAndAsksForBraveOrCautiousReasoning) {
  Program p = Prog({Fact(A("p", {I(1)})), QueryOf(A("p", {V("X")}))});
  Emitted e = run(p, Dialect::Clingo);
  EXPECT_TRUE(e.result.ok);
  EXPECT_TRUE(e.result.has_query);
  EXPECT_EQ(e.result.shown, std::vector<std::string>{"p/1"});
  EXPECT_EQ(e.result.text, "p(1).\n#show p/1.\n");
  Program partial = Prog({QueryOf(A("q", {C("a"), V("X")}))});
  EXPECT_EQ(text(partial, Dialect::Clingo), "#show q(a,X) : q(a,X).\n");
  EXPECT_EQ(text(partial, Dialect::Dlv), "q(a,X)?\n");
}

TEST_F(EmitterIr, ChoiceRuleBecomesADisjunctionWithAFreshComplementForDlv) {
  FileId file = sources_.addBuffer("choice.lp", "a.\n{ b }.\n");
  Program p = Prog({Fact(A("a"), SourceRange{file, 0, 2}), Choice({A("b")}, {}, SourceRange{file, 3, 9})});
  Emitted e = run(p, Dialect::Dlv);
  EXPECT_TRUE(e.result.ok);
  EXPECT_EQ(e.result.text, "a.\nb v hv_not_b.\n");
  EXPECT_EQ(e.result.dlv_options, std::vector<std::string>{"-filter=a,b"});  // hides hv_not_b
  EXPECT_EQ(text(p, Dialect::Clingo), "a.\n{b}.\n");
}

TEST_F(EmitterIr, SeveralAggregateElementsAreUnionedThroughAnAuxiliaryPredicate) {
  // #count{X : p(X); X : q(X)} counts the union: p(1), q(1) give 1, so no tag keeps them apart.
  Literal count =
      Agg(AggregateFunction::Count, {Elem({V("X")}, {Pos(A("p", {V("X")}))}), Elem({V("X")}, {Pos(A("q", {V("X")}))})},
          std::nullopt, Guard{CompareOp::Ge, I(2)});
  Program p = Prog({Rl({Pos(A("many"))}, {count})});
  EXPECT_EQ(text(p, Dialect::Dlv), "hv_agg(X) :- p(X).\nhv_agg(X) :- q(X).\nmany :- #count{T1 : hv_agg(T1)} >= 2.\n");
  EXPECT_EQ(text(p, Dialect::Clingo), "many :- #count{X : p(X); X : q(X)} >= 2.\n");
}

TEST_F(EmitterIr, AggregateProjectionKeepsGlobalVariablesAndTupleLengths) {
  Literal sum =
      Agg(AggregateFunction::Sum,
          {Elem({V("W"), V("Y")}, {Pos(A("e", {V("N"), V("Y"), V("W")}))}), Elem({I(1)}, {Pos(A("bonus", {V("N")}))})},
          std::nullopt, Guard{CompareOp::Gt, I(3)});
  Program p = Prog({Rl({}, {Pos(A("node", {V("N")})), sum})});
  EXPECT_EQ(text(p, Dialect::Dlv),
            "hv_agg(N,2,W,Y) :- e(N,Y,W), node(N).\n"
            "hv_agg(N,1,1,0) :- bonus(N), node(N).\n"
            ":- node(N), #sum{T1,N1,T2 : hv_agg(N,N1,T1,T2)} > 3.\n");
}

TEST_F(EmitterIr, InequalityGuardIsANegatedEqualityInDlv) {
  Literal count = Agg(AggregateFunction::Count, {Elem({V("C")}, {Pos(A("color", {V("N"), V("C")}))})}, std::nullopt,
                      Guard{CompareOp::Ne, I(1)});
  Program p = Prog({Rl({}, {Pos(A("node", {V("N")})), count})});
  EXPECT_EQ(text(p, Dialect::Dlv), ":- node(N), not #count{C : color(N,C)} = 1.\n");
  EXPECT_EQ(text(p, Dialect::Clingo), ":- node(N), #count{C : color(N,C)} != 1.\n");
}

TEST_F(EmitterIr, FreshNamesNeverClashWithTheProgram) {
  Program p = Prog({Fact(A("hv_cost", {I(1)})), Weak({Pos(A("a"))}, I(1), std::nullopt, {}, false),
                    Weak({Pos(A("b"))}, I(1), std::nullopt, {}, false)});
  EXPECT_EQ(text(p, Dialect::Dlv),
            "hv_cost(1).\nhv_cost_2(1,1) :- a.\nhv_cost_2(1,1) :- b.\n:~ hv_cost_2(W1,L1). [W1:L1]\n");
}

TEST_F(EmitterIr, IntervalsAndPoolsForDlv) {
  Program p = Prog({
      ConstDecl("n", I(3)),
      Fact(A("row", {Term::interval(I(1), C("n"))})),
      Rl({Pos(A("cell", {V("X"), Term::interval(I(1), I(2))}))}, {Pos(A("row", {V("X")}))}),
      Fact(A("col", {Pool({C("a"), C("b")})})),
  });
  EXPECT_EQ(text(p, Dialect::Dlv),
            "hv_range(1..2).\n"
            "#const n = 3.\n"
            "row(1..3).\n"
            "cell(X,R1) :- row(X), hv_range(R1).\n"
            "col(a).\n"
            "col(b).\n");
  EXPECT_EQ(text(p, Dialect::Clingo), "#const n = 3.\nrow(1..n).\ncell(X,1..2) :- row(X).\ncol(a;b).\n");
}

TEST_F(EmitterIr, ShowBecomesADlvFilterOption) {
  Program p = Prog({Fact(A("p", {I(1)})), Fact(A("q")), ShowSig("p", 1)});
  Emitted e = run(p, Dialect::Dlv);
  EXPECT_TRUE(e.result.ok);
  EXPECT_EQ(e.result.text, "p(1).\nq.\n");
  EXPECT_EQ(e.result.dlv_options, std::vector<std::string>{"-filter=p"});
  EXPECT_EQ(text(p, Dialect::Dlv2), "p(1).\nq.\n#show p/1.\n");
}

TEST_F(EmitterIr, TimesAggregateBecomesARecursiveProductForClingo) {
  Literal times = Agg(AggregateFunction::Times, {Elem({V("X")}, {Pos(A("p", {V("X")}))})}, std::nullopt,
                      Guard{CompareOp::Gt, I(6)});
  Program p = Prog({Rl({Pos(A("big"))}, {times})});
  Emitted e = run(p, Dialect::Clingo);
  EXPECT_TRUE(e.result.ok);
  EXPECT_NE(e.result.text.find("hv_times_acc(U1,P1*W1) :- hv_times_acc(T1,P1), hv_times_next(T1,U1)"),
            std::string::npos)
      << e.result.text;
  EXPECT_NE(e.result.text.find("big :- hv_times(Prod1), Prod1 > 6."), std::string::npos) << e.result.text;
  EXPECT_NE(e.result.text.find("#show big/0."), std::string::npos) << e.result.text;  // the product stays hidden
  Literal negated = times;
  negated.sign = NafSign::Not;
  Emitted refused = run(Prog({Rl({Pos(A("big"))}, {negated})}), Dialect::Clingo);
  EXPECT_FALSE(refused.result.ok);
  EXPECT_TRUE(hasNotExpressible(refused, "#times"));
  EXPECT_EQ(text(p, Dialect::Dlv), "big :- #times{X : p(X)} > 6.\n");
}

TEST_F(EmitterIr, CommentsAreKeptAndNeverOpenABlockOrAnAnnotation) {
  Statement s = Fact(A("a"));
  s.comments = {" plain", "* not a block", "@annotation"};
  Program p = Prog({s});
  EXPECT_EQ(text(p, Dialect::Clingo), "% plain\n% * not a block\n% @annotation\na.\n");
  EXPECT_EQ(text(p, Dialect::Dlv2), "% plain\n% * not a block\n% @annotation\na.\n");
  Emitted bare = run(p, Dialect::Clingo, /*keep_comments=*/false);
  EXPECT_EQ(bare.result.text, "a.\n");
}

TEST_F(EmitterIr, TrailingAndEndCommentsAreKeptOnTheirLines) {
  Statement s = Fact(A("a"));
  s.trailing_comments = {" humanav-ignore(singleton-variable)", "*x"};
  Program p = Prog({s});
  p.end_comments = {"the end", "@not an annotation"};
  EXPECT_EQ(text(p, Dialect::Clingo),
            "a. % humanav-ignore(singleton-variable) % *x\n% the end\n% @not an annotation\n");
  Emitted bare = run(p, Dialect::Dlv, /*keep_comments=*/false);
  EXPECT_EQ(bare.result.text, "a.\n");
}

TEST_F(EmitterIr, SourceMapPointsEveryLineAtItsStatement) {
  FileId file = sources_.addBuffer("map.dl", "a.\nb :- a.\n");
  SourceRange first{file, 0, 2}, second{file, 3, 10};
  Statement a = Fact(A("a"), first);
  a.comments = {" the fact"};
  Program p = Prog({a, Rl({Pos(A("b"))}, {Pos(A("a"))}, second)});
  Emitted e = run(p, Dialect::Clingo);
  ASSERT_EQ(e.result.text, "% the fact\na.\nb :- a.\n");
  EXPECT_EQ(e.result.map.lookup(1).begin, first.begin);
  EXPECT_EQ(e.result.map.lookup(2).begin, first.begin);
  EXPECT_EQ(e.result.map.lookup(3).begin, second.begin);
  EXPECT_EQ(e.result.map.lookup(3).end, second.end);
  EXPECT_FALSE(e.result.map.lookup(4).valid());
}

TEST_F(EmitterIr, ClingoOnlyDirectivesAreRefusedForDlv) {
  ProgramPart part;
  part.name = Symbol::intern("step");
  ExternalDecl external;
  external.atom = A("e");
  Program p = Prog({Stmt(StatementKind::Program, part), Stmt(StatementKind::External, external)});
  Emitted e = run(p, Dialect::Dlv);
  EXPECT_FALSE(e.result.ok);
  EXPECT_TRUE(hasNotExpressible(e, "#program"));
  EXPECT_TRUE(hasNotExpressible(e, "#external"));
  EXPECT_EQ(text(p, Dialect::Clingo), "#program step.\n#external e.\n");
}

}  // namespace
}  // namespace humanav::test
