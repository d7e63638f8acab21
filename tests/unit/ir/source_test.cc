#include "ir/Source.h"

#include <gtest/gtest.h>

#include <sstream>

#include "ir/Diagnostic.h"
#include "ir/Symbol.h"

using namespace humanav;

TEST(SourceManager, LineAndColumnAreOneBased) {
  SourceManager sm;
  FileId f = sm.addBuffer("a.lp", "p.\nq(X) :- r(X).\n");
  PresumedLocation loc = sm.presumed(f, 3);
  EXPECT_EQ(loc.file, "a.lp");
  EXPECT_EQ(loc.line, 2u);
  EXPECT_EQ(loc.column, 1u);
  EXPECT_EQ(sm.lineText(f, 2), "q(X) :- r(X).");
}

TEST(SourceManager, LineTextEndsAtEveryKindOfLineEnd) {
  SourceManager sm;
  FileId f = sm.addBuffer("e.lp", "a.\r\nb.\rc.\n\nd.");
  EXPECT_EQ(sm.lineText(f, 1), "a.");
  EXPECT_EQ(sm.lineText(f, 2), "b.");
  EXPECT_EQ(sm.lineText(f, 3), "c.");
  EXPECT_EQ(sm.lineText(f, 4), "");
  EXPECT_EQ(sm.lineText(f, 5), "d.");  // the last line has no line end
  EXPECT_EQ(sm.lineText(f, 6), "");
}

TEST(DiagnosticEngine, SuppressionFoundBeyondALongLine) {
  // The marker index is built once per file; a marker after a long line still applies.
  SourceManager sm;
  std::string text = std::string(100000, ' ') + "a.\n% humanav-ignore(singleton-variable)\np(X) :- q.\n";
  FileId f = sm.addBuffer("long.lp", text);
  DiagnosticEngine engine(sm);
  std::uint32_t at = static_cast<std::uint32_t>(text.find("p(X)"));
  engine.report(DiagId::SingletonVariable, {f, at + 2, at + 3}, "X once");
  engine.report(DiagId::SingletonVariable, {f, 0, 1}, "not suppressed");
  EXPECT_EQ(engine.warningCount(), 1u);
}

TEST(SourceManager, ExtractedBufferMapsToParent) {
  SourceManager sm;
  std::string reply = "Here you go:\n```asp\na :- b.\n```\nand\n```\nc.\n```\n";
  FileId parent = sm.addBuffer("reply.md", reply, Origin::LlmReply);
  std::uint32_t first = static_cast<std::uint32_t>(reply.find("a :-"));
  std::uint32_t second = static_cast<std::uint32_t>(reply.find("c."));
  FileId code = sm.addExtracted(parent, "reply.md", "a :- b.\nc.\n", {{0, first, 8}, {8, second, 3}});
  PresumedLocation loc = sm.presumed(code, 8);  // 'c'
  EXPECT_EQ(loc.line, 7u);
  EXPECT_EQ(loc.column, 1u);
  EXPECT_EQ(sm.buffer(code).origin, Origin::LlmReply);
}

TEST(Symbol, InternsByText) {
  EXPECT_EQ(Symbol::intern("cross_left"), Symbol::intern(std::string("cross_") + "left"));
  EXPECT_NE(Symbol::intern("a"), Symbol::intern("b"));
  EXPECT_EQ(Symbol::intern("abc").str(), "abc");
}

TEST(DiagnosticEngine, TextFormatLikeClingo) {
  SourceManager sm;
  FileId f = sm.addBuffer("r.lp", ":- turn_left(T), T > 2.\n");
  DiagnosticEngine engine(sm);
  std::ostringstream out;
  TextDiagnosticConsumer text(out);
  engine.addConsumer(&text);
  engine.report(DiagId::SyntaxError, {f, 3, 15}, "something is off").note("see here").fix({f, 3, 12}, "cross_left");
  EXPECT_EQ(engine.errorCount(), 1u);
  engine.finish();
  EXPECT_EQ(out.str(),
            "r.lp:1:4-16: error: something is off [syntax-error]\n"
            "    1 | :- turn_left(T), T > 2.\n"
            "      |    ^~~~~~~~~~~~\n"
            "note: see here\n"
            "fix-it: replace 'turn_left' with 'cross_left'\n");
}

TEST(DiagnosticEngine, SortsAndSuppressesInline) {
  SourceManager sm;
  FileId f = sm.addBuffer("r.lp", "a.\n% humanav-ignore(empty-input)\nb.\n");
  DiagnosticEngine engine(sm);
  CollectingDiagnosticConsumer collect;
  engine.addConsumer(&collect);
  engine.report(DiagId::EmptyInput, {f, 33, 35}, "suppressed warning");
  engine.report(DiagId::SyntaxError, {f, 0, 1}, "first");
  engine.report(DiagId::EmptyInput, {f, 0, 2}, "not suppressed");
  engine.finish();
  ASSERT_EQ(collect.diagnostics.size(), 2u);
  EXPECT_EQ(collect.diagnostics[0].message, "first");
  EXPECT_EQ(collect.diagnostics[1].message, "not suppressed");
}

TEST(DiagnosticEngine, JsonHasDocumentedFields) {
  SourceManager sm;
  FileId f = sm.addBuffer("r.lp", "a :- b\n");
  DiagnosticEngine engine(sm);
  std::ostringstream out;
  JsonDiagnosticConsumer json(out);
  engine.addConsumer(&json);
  engine.report(DiagId::MissingPeriod, {f, 6, 6}, "expected '.'").fix({f, 6, 6}, ".");
  engine.finish();
  std::string s = out.str();
  for (const char* field :
       {"\"id\"", "\"severity\"", "\"file\"", "\"line\"", "\"column\"", "\"end_line\"", "\"end_column\"", "\"message\"",
        "\"notes\"", "\"fixits\"", "\"replacement\"", "\"errors\": 1", "\"warnings\": 0"})
    EXPECT_NE(s.find(field), std::string::npos) << field << " in " << s;
}
