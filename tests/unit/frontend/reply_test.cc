// LLM reply extraction: which text is code, and that locations map back to the reply's line:column.
#include "frontend/Reply.h"

#include <gtest/gtest.h>

#include <string>

namespace humanav::frontend {
namespace {

struct Extracted {
  SourceManager sources;
  std::unique_ptr<DiagnosticEngine> diagnostics;
  CollectingDiagnosticConsumer collected;
  FileId reply = kInvalidFile;
  std::optional<FileId> code;

  explicit Extracted(const std::string& text) {
    diagnostics = std::make_unique<DiagnosticEngine>(sources);
    diagnostics->addConsumer(&collected);
    reply = sources.addBuffer("reply.md", text, Origin::LlmReply);
    code = extractReplyCode(reply, sources, *diagnostics);
    diagnostics->flush();
  }
  std::string text() const { return code ? std::string(sources.text(*code)) : std::string("<none>"); }
  // Where the first occurrence of `needle` in the extracted code is in the reply.
  PresumedLocation whereIs(std::string_view needle) const {
    std::size_t at = sources.text(*code).find(needle);
    EXPECT_NE(at, std::string_view::npos) << needle;
    return sources.presumed(*code, static_cast<std::uint32_t>(at));
  }
};

TEST(Reply, FencedBlockWithTagAndProse) {
  Extracted e(
      "Sure! Here is the program you asked for:\n"
      "\n"
      "```asp\n"
      "cross_left(1).\n"
      ":- not cross_left(1).\n"
      "```\n"
      "\n"
      "It turns left at the first junction.\n");
  EXPECT_EQ(e.text(), "cross_left(1).\n:- not cross_left(1).\n");
  PresumedLocation at = e.whereIs("not");
  EXPECT_EQ(at.file, "reply.md");
  EXPECT_EQ(at.line, 5u);
  EXPECT_EQ(at.column, 4u);
}

TEST(Reply, EveryAspLanguageTagIsCode) {
  for (std::string tag : {"asp", "prolog", "dlv", "clingo", "lp", "ASP", ""}) {
    Extracted e("Rules:\n```" + tag + "\na :- b.\n```\n");
    EXPECT_EQ(e.text(), "a :- b.\n") << "tag '" << tag << "'";
  }
}

TEST(Reply, SeveralBlocksAreJoinedInOrderAndMapBack) {
  Extracted e(
      "First the facts:\n"
      "```\n"
      "b.\n"
      "```\n"
      "Then the rule, which uses them:\n"
      "```clingo\n"
      "a :- b.\n"
      "```\n"
      "That is all.\n");
  EXPECT_EQ(e.text(), "b.\na :- b.\n");
  PresumedLocation rule = e.whereIs("a :-");
  EXPECT_EQ(rule.line, 7u);
  EXPECT_EQ(rule.column, 1u);
  PresumedLocation fact = e.whereIs("b.");
  EXPECT_EQ(fact.line, 3u);
}

TEST(Reply, TildeFences) {
  Extracted e("Here you go:\n~~~dlv\na v b.\n~~~\nDone.\n");
  EXPECT_EQ(e.text(), "a v b.\n");
}

TEST(Reply, BacktickFenceIsNotClosedByTildes) {
  Extracted e("Code:\n```asp\na.\n~~~\nb.\n```\n");
  EXPECT_EQ(e.text(), "a.\n~~~\nb.\n");
}

TEST(Reply, UnterminatedFinalFenceRunsToTheEnd) {
  Extracted e("The rules are as follows:\n```asp\na.\nb :- a");
  EXPECT_EQ(e.text(), "a.\nb :- a");
  EXPECT_EQ(e.whereIs("b :-").line, 4u);
}

TEST(Reply, InlineBackticksAreNotCode) {
  Extracted e(
      "The predicate `cross_left(T)` means a left turn, and ```x``` is inline too.\n"
      "```asp\n"
      "cross_left(1).\n"
      "```\n");
  EXPECT_EQ(e.text(), "cross_left(1).\n");
}

TEST(Reply, ShellAndOutputBlocksAreSkipped) {
  Extracted e(
      "Run it with:\n"
      "```bash\n"
      "clingo rules.lp 0\n"
      "```\n"
      "which prints\n"
      "```\n"
      "Answer: 1\n"
      "a\n"
      "SATISFIABLE\n"
      "```\n"
      "The program:\n"
      "```asp\n"
      "a.\n"
      "```\n");
  EXPECT_EQ(e.text(), "a.\n");
}

TEST(Reply, OnlyCodeWithoutFencesIsTakenWhole) {
  std::string program = "% turn left first\ncross_left(1).\n:- cross_left(T), T > 1,\n   not step(T).\n";
  EXPECT_FALSE(looksLikeReply(program));
  Extracted e(program);
  EXPECT_EQ(e.text(), program);
  EXPECT_EQ(e.whereIs("not").line, 4u);
}

TEST(Reply, ProseWithoutFencesKeepsTheStatementLines) {
  Extracted e(
      "Here are the constraints for the instruction.\n"
      "cross_left(1).\n"
      ":- cross_right(T),\n"
      "   T < 2.\n"
      "These make the car turn left first.\n");
  EXPECT_EQ(e.text(), "cross_left(1).\n:- cross_right(T),\n   T < 2.\n");
  EXPECT_EQ(e.whereIs("T < 2").line, 4u);
  EXPECT_EQ(e.whereIs("T < 2").column, 4u);
}

TEST(Reply, UnfencedReplyKeepsEveryLineThatIsNotProseAndSaysWhatItSkipped) {
  Extracted e(
      "Here is the program for the instruction.\n"
      "a | b.\n"
      "c v d.\n"
      "The disjunctions above say which choices are open.\n"
      "%* a block comment holds many words in a row *%\n"
      "e.\n");
  EXPECT_EQ(e.text(), "a | b.\nc v d.\n%* a block comment holds many words in a row *%\ne.\n");
  ASSERT_EQ(e.collected.diagnostics.size(), 1u);
  EXPECT_EQ(e.collected.diagnostics[0].diag, DiagId::ReplyUnfenced);
  EXPECT_EQ(e.sources.presumedBegin(e.collected.diagnostics[0].range).line, 1u);
  ASSERT_EQ(e.collected.diagnostics[0].notes.size(), 2u);
  EXPECT_EQ(e.sources.presumedBegin(e.collected.diagnostics[0].notes[0].range).line, 4u);
}

TEST(Reply, NoCodeAtAllIsDiagnosed) {
  Extracted e("I am sorry, but I cannot write that program for you.\nPlease ask again later.\n");
  EXPECT_FALSE(e.code.has_value());
  ASSERT_EQ(e.collected.diagnostics.size(), 1u);
  EXPECT_EQ(e.collected.diagnostics[0].diag, DiagId::NoCodeInReply);
  EXPECT_EQ(e.sources.presumedBegin(e.collected.diagnostics[0].range).line, 1u);
}

TEST(Reply, OnlyForeignBlocksIsNoCodeWithANote) {
  Extracted e("Try this:\n```python\nimport clingo\n```\n");
  EXPECT_FALSE(e.code.has_value());
  ASSERT_EQ(e.collected.diagnostics.size(), 1u);
  ASSERT_EQ(e.collected.diagnostics[0].notes.size(), 1u);
  EXPECT_NE(e.collected.diagnostics[0].notes[0].message.find("skipped"), std::string::npos);
}

TEST(Reply, EmptyFencedBlockIsNoCode) {
  Extracted e("Nothing to show here at all:\n```asp\n```\n");
  EXPECT_FALSE(e.code.has_value());
}

TEST(Reply, LooksLikeReplyDistinguishesProseFromCode) {
  EXPECT_TRUE(looksLikeReply("```asp\na.\n```\n"));
  // Prose alone does not make a reply: a program file with a sentence in it is a syntax error there.
  EXPECT_FALSE(looksLikeReply("Here is the answer you wanted.\na.\n"));
  EXPECT_FALSE(looksLikeReply("fox jumps over.\n"));
  EXPECT_FALSE(looksLikeReply("a v b.\nc :- a, not b.\n#show c/0.\n#const n = 3.\n"));
  EXPECT_FALSE(looksLikeReply("% This comment has many words in it\np(\"a string with words\").\n"));
  EXPECT_FALSE(looksLikeReply("1 { take_exit(T, N) : exit(N) } 1 :- junction(T, roundabout).\n"));
  EXPECT_FALSE(looksLikeReply(":~ cross_left(T). [1:1]\nq(X)?\n"));
  EXPECT_FALSE(looksLikeReply("&diff { x - y } <= 3.\n"));
  EXPECT_FALSE(looksLikeReply("far(X, Y) :- pos(X), pos(Y), X - Y > 2.\nnear(a, b, c).\n"));
  EXPECT_FALSE(looksLikeReply("#script (lua)\nfunction main(prg)\n  print(\"it is done now\")\nend\n#end.\na.\n"));
  EXPECT_FALSE(looksLikeReply("%* This block comment holds\nmany words in a row\n*%\na.\n"));
  EXPECT_FALSE(looksLikeReply("%* a comment *%\nAnd then some prose follows here.\n"));
  EXPECT_TRUE(looksLikeReply("%* a comment *%\n~~~\na.\n~~~\n"));
  EXPECT_FALSE(looksLikeReply(""));
}

TEST(Reply, CrlfRepliesMapToTheRightLine) {
  Extracted e("Answer:\r\n```asp\r\na.\r\nb :- a.\r\n```\r\n");
  EXPECT_EQ(e.text(), "a.\r\nb :- a.\r\n");
  EXPECT_EQ(e.whereIs("b :-").line, 4u);
}

}  // namespace
}  // namespace humanav::frontend
