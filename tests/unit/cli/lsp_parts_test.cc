// The language server's pieces that need no client: comments as formatting compares them, UTF-16
// positions, file URIs, the formatting refusals, the handbook index.
#include <gtest/gtest.h>

#include <string>

#include "cli/LspEmit.h"
#include "cli/LspHandbook.h"
#include "cli/LspText.h"
#include "kb/KnowledgeBase.h"

namespace humanav::cli::lsp {
namespace {

TEST(LspComments, LineBlockAndTrailingCommentsInOrderStringsAreNone) {
  std::string text = "% one\na :- b. %  two  words\n%* a\n   block *%\np(\"50% off\").\n%\n";
  EXPECT_EQ(commentsOf(text), (std::vector<std::string>{"one", "two words", "a block"}));
  // An unclosed %* is a line comment (DLV reads it as one).
  EXPECT_EQ(commentsOf("%* open\na."), (std::vector<std::string>{"* open"}));
  EXPECT_TRUE(commentsOf("q(\"%* not *%\").").empty());
  // A string that is not closed ends at its line: the next line's comment is one.
  EXPECT_EQ(commentsOf("q(\"open %\n% next\n"), (std::vector<std::string>{"next"}));
}

TEST(LspLineIndex, Utf16UnitsAndClamping) {
  std::string text = "é😀x\nab";
  LineIndex index(text);
  // é is one unit, 😀 two: x is at character 3 of line 0 (byte 6).
  EXPECT_EQ(index.position(6), (Json{{"line", 0}, {"character", 3}}));
  EXPECT_EQ(index.offset(Json{{"line", 0}, {"character", 3}}), 6U);
  EXPECT_EQ(index.offset(Json{{"line", 0}, {"character", 1000}}), 7U);  // the end of its line
  EXPECT_EQ(index.offset(Json{{"line", 99}, {"character", 0}}), text.size());
  EXPECT_EQ(index.line(8), 2U);
  EXPECT_THROW(index.offset(Json{{"line", -1}, {"character", 0}}), ParamsError);
  EXPECT_THROW(index.offset(Json{{"line", "0"}, {"character", 0}}), ParamsError);
}

TEST(LspUri, RoundTripOfOddNames) {
  for (std::string path : {"/w/a b.lp", "/w/100%.lp", "/w/é#?.md"}) EXPECT_EQ(uriToPath(pathToUri(path)), path);
  EXPECT_EQ(pathToUri("/w/a b.lp"), "file:///w/a%20b.lp");
}

TEST(LspFormat, KeepsCommentsAndRefusesWhatWouldLoseText) {
  auto formatted = formatDocument("x.lp", "% c\np(X):-q(X).  % t\nq(1).\n% end\n", Dialect::Auto);
  ASSERT_TRUE(formatted.ok) << formatted.problem;
  EXPECT_EQ(formatted.text, "% c\np(X) :- q(X). % t\nq(1).\n% end\n");
  // A block comment on its own line comes out as a line comment with the same words.
  auto block = formatDocument("x.lp", "a.\n%* kept? *%\nb :- a.\n", Dialect::Auto);
  ASSERT_TRUE(block.ok) << block.problem;
  EXPECT_EQ(block.text, "a.\n% kept?\nb :- a.\n");
  // One inside a statement is blanked by the scanner: formatting would lose it, so it is refused.
  auto inside = formatDocument("x.lp", "a.\nb :- %* gone? *% a.\n", Dialect::Auto);
  EXPECT_FALSE(inside.ok);
  EXPECT_NE(inside.problem.find("gone?"), std::string::npos) << inside.problem;
  auto broken = formatDocument("x.lp", "a :- b\n", Dialect::Auto);
  EXPECT_FALSE(broken.ok);
  EXPECT_NE(broken.problem.find("errors"), std::string::npos) << broken.problem;
  auto reply = formatDocument("x.md", "Here:\n\n```\na.\n```\n", Dialect::Auto);
  EXPECT_FALSE(reply.ok);
  EXPECT_NE(reply.problem.find("LLM reply"), std::string::npos) << reply.problem;
}

TEST(LspHandbook, TheEmbeddedHandbookDefinesItsOutputs) {
  auto index = HandbookIndex::build("builtin", "");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->text(), std::string(kb::handbookText()));
  EXPECT_TRUE(index->uri().empty());  // no checkout file given
  EXPECT_TRUE(index->defines("cross_left", 1));
  EXPECT_FALSE(index->defines("landmark", 2));  // an input: the scenario reports it
  for (const auto& use : index->uses()) {
    EXPECT_EQ(index->text().compare(use.begin, use.name.size(), use.name), 0) << use.name;
    const auto& rule = index->rules()[use.rule];
    EXPECT_TRUE(use.begin >= rule.begin && use.end <= rule.end) << use.name;
  }
  EXPECT_EQ(HandbookIndex::build("/nonexistent/kb.dl", ""), nullptr);
}

}  // namespace
}  // namespace humanav::cli::lsp
