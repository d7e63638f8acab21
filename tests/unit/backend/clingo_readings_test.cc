// Where humanav reads a text differently from how clingo 5.4.1 reads it, and says so: the clingo
// binary is the oracle for what the original means (or that it refuses it), and for the answer sets
// of what humanav emits.
#include <gtest/gtest.h>

#include <memory>

#include "ClingoOracle.h"
#include "backend/Emitter.h"
#include "frontend/Parser.h"

namespace humanav::test {
namespace {

class ClingoReadings : public ::testing::Test {
 protected:
  struct Read {
    std::vector<Diagnostic> diagnostics;
    std::string clingo;  // humanav's emitted clingo program
    bool ok = false;
    const Diagnostic* first(DiagId id) const {
      for (const Diagnostic& d : diagnostics)
        if (d.diag == id) return &d;
      return nullptr;
    }
  };

  Read read(const std::string& text, const std::string& name, Dialect from = Dialect::Auto) {
    Read r;
    FileId file = sources_->addBuffer(name, text);
    DiagnosticEngine engine(*sources_);
    frontend::ParseOptions options;
    options.dialect = from;
    ir::Program program = frontend::parseProgram(file, *sources_, engine, options);
    r.diagnostics = engine.pending();
    DiagnosticEngine emit_engine(*sources_);
    backend::EmitOptions emit_options;
    emit_options.target = Dialect::Clingo;
    backend::EmitResult emitted = backend::emit(program, emit_options, emit_engine);
    r.ok = emitted.ok && !engine.hasErrors() && !emit_engine.hasErrors();
    r.clingo = emitted.text;
    return r;
  }

  // The text with each fix-it of `d` applied (they do not overlap).
  std::string applied(const std::string& text, const Diagnostic& d) {
    std::string out = text;
    std::vector<FixIt> fixes = d.fixits;
    std::sort(fixes.begin(), fixes.end(), [](const FixIt& a, const FixIt& b) { return a.range.begin > b.range.begin; });
    for (const FixIt& f : fixes) out.replace(f.range.begin, f.range.end - f.range.begin, f.replacement);
    return out;
  }

  std::unique_ptr<SourceManager> sources_ = std::make_unique<SourceManager>();
};

// ---------------------------------------------------------------- item 6: an unclosed '%*'

TEST_F(ClingoReadings, AnUnclosedPercentStarIsReadAsDlvDoesWithAWarningAtIt) {
  if (!clingoAvailable()) GTEST_SKIP() << "clingo binary not found at " << kClingo;
  const std::string text = "p.\nq :- p. %* never closed\nr :- q.\n";
  EXPECT_FALSE(clingoAnswerSets(text)) << "clingo 5.4.1 refuses an unclosed block comment";
  Read r = read(text, "unclosed.lp");
  ASSERT_TRUE(r.ok);
  const Diagnostic* d = r.first(DiagId::PercentStarLineComment);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, Severity::Warning);
  EXPECT_EQ(d->range.begin, text.find("%*"));
  EXPECT_NE(d->message.find("the DLV way"), std::string::npos) << d->message;
  // humanav's reading: the lines after the comment are code, as DLV reads them.
  auto emitted = clingoAnswerSets(r.clingo);
  ASSERT_TRUE(emitted) << r.clingo;
  EXPECT_EQ(show(*emitted), show(sets("{p q r}")));
  // The fix-it makes the file mean the same to clingo.
  ASSERT_EQ(d->fixits.size(), 1u);
  auto fixed = clingoAnswerSets(applied(text, *d));
  ASSERT_TRUE(fixed) << applied(text, *d);
  EXPECT_EQ(show(*fixed), show(*emitted));
}

TEST_F(ClingoReadings, OnlyTheFirstUnclosedPercentStarIsNamedAndDlvFilesAreNotWarned) {
  Read twice = read("a. %* one\nb. %* two\n", "twice.lp");
  std::size_t warnings = 0;
  for (const Diagnostic& d : twice.diagnostics) warnings += d.diag == DiagId::PercentStarLineComment;
  EXPECT_EQ(warnings, 1u);
  for (const char* name : {"program.dl", "program.dlv", "program.asp"}) {
    Read dlv = read("a. %* a DLV line comment\n", name);
    EXPECT_TRUE(dlv.ok) << name;
    EXPECT_EQ(dlv.first(DiagId::PercentStarLineComment), nullptr) << name;
  }
  // A closed block comment is clingo's, and an explicit dialect says what '%*' is.
  EXPECT_EQ(read("a. %* closed *% b.\n", "closed.lp").first(DiagId::PercentStarLineComment), nullptr);
  EXPECT_EQ(read("a. %* line\n", "explicit.lp", Dialect::Dlv).first(DiagId::PercentStarLineComment), nullptr);
  EXPECT_NE(read("a. %* line\n", "explicit.lp", Dialect::Clingo).first(DiagId::UnterminatedComment), nullptr);
}

TEST_F(ClingoReadings, AnUnclosedPercentStarInsideAStatementIsWarnedToo) {
  // Between two literals of one rule: the rest of that line is the comment.
  const std::string text = "q.\np :- q, %* comment\n  q.\n";
  Read r = read(text, "inside.lp");
  ASSERT_TRUE(r.ok);
  const Diagnostic* d = r.first(DiagId::PercentStarLineComment);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->range.begin, text.find("%*"));
  if (!clingoAvailable()) GTEST_SKIP() << "clingo binary not found at " << kClingo;
  auto emitted = clingoAnswerSets(r.clingo);
  ASSERT_TRUE(emitted) << r.clingo;
  EXPECT_EQ(show(*emitted), show(sets("{p q}")));
  auto fixed = clingoAnswerSets(applied(text, *d));
  ASSERT_TRUE(fixed);
  EXPECT_EQ(show(*fixed), show(*emitted));
}

}  // namespace
}  // namespace humanav::test
