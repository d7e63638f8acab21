// Dialect selection: explicit --from refuses what the dialect lacks (naming the construct, its
// line and what to write instead); --from auto infers the dialect and says why.
#include "ParseTestSupport.h"

namespace humanav::frontend::testing {
namespace {

struct FeatureErrorCase {
  const char* text;
  Dialect dialect;
  const char* where;
  const char* advice;  // a part of the note
};

class DialectFeatures : public ::testing::TestWithParam<FeatureErrorCase> {};

TEST_P(DialectFeatures, NameTheConstructAndWhatToWrite) {
  const auto& c = GetParam();
  Parsed p = parse(c.text, c.dialect);
  const Diagnostic* d = p.first(DiagId::DialectFeature);
  ASSERT_NE(d, nullptr) << c.text << "\n" << p.describe();
  EXPECT_EQ(p.where(*d), c.where) << c.text;
  ASSERT_FALSE(d->notes.empty());
  EXPECT_NE(d->notes[0].message.find(c.advice), std::string::npos) << d->notes[0].message;
  EXPECT_NE(d->message.find(std::string(dialectName(c.dialect)) == "dlv" ? "DLV" : ""), std::string::npos);
}

const FeatureErrorCase kFeatureCases[] = {
    {"a.\nb v c :- a.", Dialect::Clingo, "2:3", "write '|' or ';'"},
    {"b v c.", Dialect::Dlv2, "1:3", "write '|'"},
    {"#maxint = 5.", Dialect::Clingo, "1:1", "#const maxint"},
    {"p(X) :- #int(X).", Dialect::Clingo, "1:9", "0..maxint"},
    {"{a; b}.", Dialect::Dlv, "1:1", "DLV has no choice rules"},
    {":~ p. [1:1]", Dialect::Clingo, "1:7", "[W@L"},
    {":~ p. [1@1]", Dialect::Dlv, "1:7", "[W:L]"},
    {"p(X)?", Dialect::Clingo, "1:5", "#show"},
    {"#minimize{1 : p}.", Dialect::Dlv, "1:1", "weak constraint"},
    {"a :- b ; c.", Dialect::Dlv, "1:8", "','"},
    {"Q :- p.", Dialect::Clingo, "1:1", "--from dlv"},
};

INSTANTIATE_TEST_SUITE_P(Dialects, DialectFeatures, ::testing::ValuesIn(kFeatureCases));

TEST(Dialects, VInClingoIsRefusedButPVIsAConstant) { parseOk("p(v). v :- p(v).", Dialect::Clingo); }

TEST(Dialects, Dlv2PercentStarIsALineComment) {
  const char* text = "a. %*(X,Y,Z), #int(Y).\nb.\n";
  Parsed dlv2 = parseOk(text, Dialect::Dlv2);
  EXPECT_EQ(dlv2.dump(), "rule a.\nrule b.\n");
  Parsed clingo = parse(text, Dialect::Clingo);
  EXPECT_EQ(clingo.count(DiagId::UnterminatedComment), 1u) << clingo.describe();
  // auto reads an unclosed '%*' the DLV2 way instead of swallowing the file
  Parsed automatic = parseOk(text);
  EXPECT_EQ(automatic.dump(), "rule a.\nrule b.\n");
}

TEST(Dialects, Dlv2AnnotationsAreRecordedAndAreCommentsElsewhere) {
  const char* text = "%@rule_partial_order(@before={a(X)},@after={b(X)}).\nc(X) :- a(X), b(X).\n";
  Parsed dlv2 = parseOk(text, Dialect::Dlv2);
  EXPECT_TRUE(dlv2.program.features.has(Feature::Annotation));
  Parsed clingo = parseOk(text, Dialect::Clingo);
  EXPECT_FALSE(clingo.program.features.has(Feature::Annotation));
  EXPECT_EQ(clingo.dump(), "rule c(X) :- a(X), b(X).\n");
}

TEST(Dialects, Dlv2StringsHaveNoEscapes) {
  Parsed p = parseOk("p(\"a\\\\\").", Dialect::Dlv2);
  EXPECT_EQ(p.program.statements.size(), 1u);
}

struct InferenceCase {
  const char* text;
  Dialect expected;
  bool note;
  const char* reason;  // part of the note, if any
};

class Inference : public ::testing::TestWithParam<InferenceCase> {};

TEST_P(Inference, ChoosesTheDialectAndSaysWhy) {
  const auto& c = GetParam();
  Parsed p = parseOk(c.text);
  EXPECT_EQ(p.summary.dialect, c.expected) << c.text;
  EXPECT_EQ(p.program.dialect, c.expected) << c.text;
  const Diagnostic* note = p.first(DiagId::DialectInferred);
  EXPECT_EQ(note != nullptr, c.note) << c.text << "\n" << p.describe();
  if (note) {
    EXPECT_EQ(note->severity, Severity::Note);
    EXPECT_NE(note->message.find(c.reason), std::string::npos) << note->message;
  }
}

const InferenceCase kInferenceCases[] = {
    {"a | b :- c. :- #count{X : p(X)} > 2.", Dialect::Clingo, false, ""},
    {"{a; b}. #show a/0.", Dialect::Clingo, false, ""},
    {"a v b :- c.", Dialect::Dlv, true, "disjunction 'v'"},
    {"#maxint = 3. n(X) :- #int(X).", Dialect::Dlv, true, "#maxint"},
    {":~ p(X). [1:2]", Dialect::Dlv, true, "[W:L]"},
    {"{a; b}. a?", Dialect::Dlv2, true, "query"},
    {"Q :- P.", Dialect::Dlv, true, "predicate name"},  // classic DLV reads it too, and comes first
};

INSTANTIATE_TEST_SUITE_P(Dialects, Inference, ::testing::ValuesIn(kInferenceCases));

TEST(Dialects, InferenceNotePointsAtTheDecidingConstruct) {
  Parsed p = parseOk("p(1).\nq(2).\na v b :- p(1).\n");
  const Diagnostic* note = p.first(DiagId::DialectInferred);
  ASSERT_NE(note, nullptr);
  EXPECT_EQ(p.where(*note), "3:3");
}

TEST(Dialects, InferDialectFromFeaturesDirectly) {
  FeatureSet none;
  EXPECT_EQ(inferDialect(none).dialect, Dialect::Clingo);
  EXPECT_TRUE(inferDialect(none).reason.empty());
  FeatureSet mixed;
  mixed.add(Feature::DisjunctionV);
  mixed.add(Feature::Script);
  DialectGuess guess = inferDialect(mixed);
  EXPECT_NE(guess.reason.find("mixes"), std::string::npos) << guess.reason;
}

TEST(Dialects, FileNameBreaksATie) {
  FeatureSet none;  // plain rules: every dialect reads them
  DialectGuess dl = inferDialect(none, "dir/rules.dl");
  EXPECT_EQ(dl.dialect, Dialect::Dlv);
  EXPECT_TRUE(dl.by_file_name);
  EXPECT_NE(dl.reason.find("the file name 'rules.dl' decides"), std::string::npos) << dl.reason;
  EXPECT_EQ(inferDialect(none, "rules.dlv").dialect, Dialect::Dlv);
  EXPECT_EQ(inferDialect(none, "rules.asp").dialect, Dialect::Dlv2);
  EXPECT_EQ(inferDialect(none, "rules.lp").dialect, Dialect::Clingo);
  EXPECT_TRUE(inferDialect(none, "rules.lp").reason.empty());  // clingo is the default anyway
  EXPECT_EQ(inferDialect(none, "reply.md").dialect, Dialect::Clingo);
  // The name never overrides the text: `v` is DLV whatever the file is called.
  FeatureSet v;
  v.add(Feature::DisjunctionV);
  EXPECT_EQ(inferDialect(v, "rules.lp").dialect, Dialect::Dlv);
  // A choice rule fits clingo, DLV2 and ASP-Core-2 but not DLV: `.dl` cannot decide, `.asp` can.
  FeatureSet choice;
  choice.add(Feature::ChoiceRule);
  EXPECT_EQ(inferDialect(choice, "rules.dl").dialect, Dialect::Clingo);
  EXPECT_EQ(inferDialect(choice, "rules.asp").dialect, Dialect::Dlv2);
}

TEST(Dialects, FileNameTieIsSaidInTheNote) {
  SourceManager sources;
  DiagnosticEngine engine(sources);
  FileId file = sources.addBuffer("rules.dl", "p(1).\nq(X) :- p(X).\n");
  ParseSummary summary;
  parseProgram(file, sources, engine, ParseOptions{}, &summary);
  EXPECT_EQ(summary.dialect, Dialect::Dlv);
  const Diagnostic* note = nullptr;
  for (const Diagnostic& d : engine.pending())
    if (d.diag == DiagId::DialectInferred) note = &d;
  ASSERT_NE(note, nullptr);
  EXPECT_NE(note->message.find("reading the input as DLV"), std::string::npos) << note->message;
  EXPECT_NE(note->message.find("'rules.dl'"), std::string::npos) << note->message;
}

TEST(Dialects, DlvReadsItsOwnSpellings) {
  // `==`, prefix comparisons, upper-case and quoted predicate names and a `v ;` mix are DLV.
  for (const char* text : {"q(X) :- s(X), X == 5.", "q(X) :- s(X), <=(X,5).", "q(X) :- s(X), !=(X,5).",
                           "Strategic(X) :- c(X).", "\"kevin alone\".", "a v b ; c."}) {
    Parsed p = parse(text, Dialect::Dlv);
    EXPECT_EQ(p.first(DiagId::DialectFeature), nullptr) << text << "\n" << p.describe();
    EXPECT_EQ(p.errors(), 0u) << text << "\n" << p.describe();
  }
  // A prefix comparison is DLV only.
  Parsed clingo = parse("q(X) :- s(X), <(X,5).", Dialect::Clingo);
  EXPECT_NE(clingo.first(DiagId::DialectFeature), nullptr) << clingo.describe();
}

TEST(Dialects, ComparisonHeadsAreClingoOnly) {
  for (const char* text : {"X < 3 :- p(X).", "q(X) ; X = 1 :- p(X).", "{X = 1; Y = 2} = 1 :- p(X), p(Y)."}) {
    Parsed ok = parse(text, Dialect::Clingo);
    EXPECT_EQ(ok.errors(), 0u) << text << "\n" << ok.describe();
    for (Dialect d : {Dialect::Dlv, Dialect::Dlv2, Dialect::Core2}) {
      Parsed refused = parse(text, d);
      bool named = false;  // the first [dialect-feature] may be another construct (`;`, `{...}`)
      for (const Diagnostic& diagnostic : refused.diagnostics)
        named |= diagnostic.diag == DiagId::DialectFeature &&
                 diagnostic.message.find("comparison in a rule head") != std::string::npos;
      EXPECT_TRUE(named) << text << "\n" << refused.describe();
    }
  }
  Parsed builtin = parse("#succ(X,Y) :- p(X).", Dialect::Dlv);
  EXPECT_GT(builtin.errors(), 0u);
}

}  // namespace
}  // namespace humanav::frontend::testing
