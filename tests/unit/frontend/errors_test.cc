// The deliberate error alternatives (Prolog-isms, gringo 3 leftovers), recovery, and refusals:
// each gives its id, its location, and a fix-it where the replacement is mechanical.
#include "ParseTestSupport.h"

namespace humanav::frontend::testing {
namespace {

struct ErrorCase {
  const char* text;
  DiagId id;
  const char* where;       // line:col of the diagnostic
  const char* fix;         // expected replacement of the first fix-it, or nullptr for none
  const char* fixed_text;  // the text that the fix-it replaces, or nullptr
};

class ErrorAlternatives : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ErrorAlternatives, NameWhatWasMeant) {
  const ErrorCase& c = GetParam();
  Parsed p = parse(c.text);
  const Diagnostic* d = p.first(c.id);
  ASSERT_NE(d, nullptr) << c.text << "\n" << p.describe();
  EXPECT_EQ(p.where(*d), c.where) << c.text;
  EXPECT_FALSE(d->notes.empty()) << "every diagnostic says how to fix it: " << c.text;
  if (c.fix) {
    ASSERT_FALSE(d->fixits.empty()) << c.text;
    EXPECT_EQ(d->fixits[0].replacement, c.fix) << c.text;
    if (c.fixed_text) {
      EXPECT_EQ(p.sources->text(d->fixits[0].range), c.fixed_text) << c.text;
    }
  } else {
    EXPECT_TRUE(d->fixits.empty()) << c.text;
  }
  auto problems = ir::verifyProgram(p.program, *p.sources);
  EXPECT_TRUE(problems.empty()) << c.text;
}

const ErrorCase kErrorCases[] = {
    // Prolog
    {"q(Y) :- p(X), Y is X + 1.", DiagId::PrologSyntax, "1:17", "=", "is"},
    {"X is Y + 1.", DiagId::PrologSyntax, "1:3", "=", "is"},
    {"a :- \\+ b.", DiagId::PrologSyntax, "1:6", "not", "\\+"},
    {"a :- \\+b.", DiagId::PrologSyntax, "1:6", "not ", "\\+"},
    {"a :- p(X), X =< 3.", DiagId::PrologSyntax, "1:14", "<=", "=<"},
    {"a :- p(X), X \\= 3.", DiagId::PrologSyntax, "1:14", "!=", "\\="},
    {"a :- p(X), X =:= 3.", DiagId::PrologSyntax, "1:14", "=", "=:="},
    {"a :- b, !, c.", DiagId::PrologSyntax, "1:9", nullptr, nullptr},
    {"p([H|T]) :- q(H,T).", DiagId::PrologSyntax, "1:3", nullptr, nullptr},
    {"p([1,2]).", DiagId::PrologSyntax, "1:3", nullptr, nullptr},
    {":- dynamic p/1.", DiagId::PrologSyntax, "1:1", "", ":- dynamic p/1."},
    // gringo 3
    {"#hide.", DiagId::Gringo3Syntax, "1:1", "#show", "#hide"},
    {"#hide p/1.", DiagId::Gringo3Syntax, "1:1", nullptr, nullptr},
    {"#domain d(X).", DiagId::Gringo3Syntax, "1:1", nullptr, nullptr},
    {"#compute 2 { a, b }.", DiagId::Gringo3Syntax, "1:1", nullptr, nullptr},
    {"a :- #sum[p=2, q] > 1.", DiagId::Gringo3Syntax, "1:6", "#sum{2,p : p; 1,q : q}", "#sum[p=2, q]"},
    {"#minimize[p=2].", DiagId::Gringo3Syntax, "1:1", "#minimize{2,p : p}", "#minimize[p=2]"},
    {"{a, b}.", DiagId::Gringo3Syntax, "1:3", ";", ","},
    {"1 {a, b, c} 2.", DiagId::Gringo3Syntax, "1:5", ";", ","},
    {"a :- X = #avg{Y : p(Y)}.", DiagId::Gringo3Syntax, "1:10", nullptr, nullptr},
    // refused constructs
    {"#theory t { }.", DiagId::TheoryUnsupported, "1:1", nullptr, nullptr},
    {"&diff{ a - b } <= 3.", DiagId::TheoryUnsupported, "1:1", nullptr, nullptr},
    {"\\E Y father(Y,X) :- person(X).", DiagId::UnsupportedConstruct, "1:1", nullptr, nullptr},
    {"#import_sql(db, \"u\", \"p\", \"q\", t).", DiagId::UnsupportedConstruct, "1:1", nullptr, nullptr},
    {"a :- b. #foo.", DiagId::SyntaxError, "1:9", nullptr, nullptr},
    // a rule without its final '.': reported at the END of that statement, fix-it inserts '.'
    {"a :- b\nc :- d.\n", DiagId::MissingPeriod, "1:6", ".", ""},
    {"p(1)\np(2).\n", DiagId::MissingPeriod, "1:4", ".", ""},
    {"p(1).\np(2)\n", DiagId::MissingPeriod, "2:4", ".", ""},
    {"q :- p(X), X > 1", DiagId::MissingPeriod, "1:16", ".", ""},
    // syntax errors name what was expected
    {"p(X) :- q(X.", DiagId::SyntaxError, "1:12", nullptr, nullptr},
    {"a :- b, ^.", DiagId::SyntaxError, "1:9", nullptr, nullptr},
};

INSTANTIATE_TEST_SUITE_P(Grammar, ErrorAlternatives, ::testing::ValuesIn(kErrorCases));

TEST(SyntaxErrors, SayWhatWasExpected) {
  Parsed unclosed = parse("p(X) :- q(X.");
  const Diagnostic* d = unclosed.first(DiagId::SyntaxError);
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find("the '(' at 1:10 is never closed; expected ')'"), std::string::npos) << d->message;
  Parsed missing_brace = parse(":- #count{X : p(X) > 1.");
  d = missing_brace.first(DiagId::SyntaxError);
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find("expected '}'"), std::string::npos) << d->message;
  Parsed juxtaposed = parse("p(X) :- q(X) r(X).");
  d = juxtaposed.first(DiagId::SyntaxError);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message, "unexpected identifier 'r', expected '.'");
}

TEST(ErrorAlternatives, MechanicalFixesStillBuildTheMeantIr) {
  Parsed p = parse("q(Y) :- p(X), Y is X + 1, not r(X), X =< 3.\nr(1) :- \\+ s.");
  EXPECT_EQ(p.count(DiagId::PrologSyntax), 3u) << p.describe();
  EXPECT_EQ(p.dump(), "rule q(Y) :- p(X), Y=(X+1), not r(X), X<=3.\nrule r(1) :- not s.\n");
}

TEST(Recovery, EveryErrorInTheFileIsReported) {
  Parsed p = parse(
      "a :- b, !.\n"
      "good(1).\n"
      "p(X) :- q(X.\n"
      "#hide.\n"
      "also_good :- good(X), X =< 2.\n"
      "r :- s(\n"
      "last(1).\n");
  EXPECT_EQ(p.count(DiagId::PrologSyntax), 2u) << p.describe();
  EXPECT_EQ(p.count(DiagId::Gringo3Syntax), 1u) << p.describe();
  EXPECT_GE(p.count(DiagId::SyntaxError), 2u) << p.describe();
  // The good statements are still there.
  std::string dump = p.dump();
  EXPECT_NE(dump.find("good(1)."), std::string::npos) << dump;
  EXPECT_NE(dump.find("also_good :- good(X), X<=2."), std::string::npos) << dump;
  EXPECT_NE(dump.find("last(1)."), std::string::npos) << dump;
  EXPECT_FALSE(p.summary.ok);
}

TEST(Recovery, MissingPeriodKeepsBothStatements) {
  Parsed p = parse("% facts\nedge(1,2)\nedge(2,3).\npath(X,Y) :- edge(X,Y)\npath(X,Z) :- path(X,Y), edge(Y,Z).\n");
  EXPECT_EQ(p.count(DiagId::MissingPeriod), 2u) << p.describe();
  EXPECT_EQ(p.count(DiagId::SyntaxError), 0u) << p.describe();
  EXPECT_EQ(
      p.dump(),
      "rule edge(1,2).\nrule edge(2,3).\nrule path(X,Y) :- edge(X,Y).\nrule path(X,Z) :- path(X,Y), edge(Y,Z).\n");
  const Diagnostic* d = p.first(DiagId::MissingPeriod);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(p.where(*d), "2:9");  // the last character of "edge(1,2)", not the next line
  EXPECT_NE(d->message.find("expected '.'"), std::string::npos);
}

TEST(UntrustedInput, ScriptIsRefusedUnlessAllowed) {
  const char* text = "#script (python)\ndef f(x):\n    return x.number + 1\n#end.\np(@f(1)).\n";
  Parsed refused = parse(text);
  const Diagnostic* d = refused.first(DiagId::ScriptRefused);
  ASSERT_NE(d, nullptr) << refused.describe();
  EXPECT_EQ(refused.where(*d), "1:1");
  // The fact calls the refused script: the call is refused too, and the statement left out.
  EXPECT_EQ(refused.count(DiagId::ScriptRefused), 2u) << refused.describe();
  EXPECT_EQ(refused.program.statements.size(), 0u);

  ParseOptions options;
  options.allow_scripts = true;
  Parsed kept = parseOk(text, Dialect::Auto, options);
  ASSERT_EQ(kept.program.statements.size(), 2u);
  ASSERT_EQ(kept.program.statements[0].kind, ir::StatementKind::Script);
  const auto& script = kept.program.statements[0].as<ir::Script>();
  EXPECT_EQ(script.language.str(), "python");
  EXPECT_EQ(script.code, "\ndef f(x):\n    return x.number + 1\n");
  EXPECT_TRUE(kept.program.features.has(Feature::Script));
}

}  // namespace
}  // namespace humanav::frontend::testing
