// llm/Assess.h: one reply against an expected sequence, as written and after humanav's repairs, with
// the verdict from the solver (planner::verify) and the counterexample the repair loop sends back.
#include "llm/Assess.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace humanav::llm {
namespace {

std::string reply(const std::string& model, const std::string& id) {
  std::ifstream in(std::filesystem::path(HUMANAV_SOURCE_DIR) / "tests" / "data" / "replies" / model / (id + ".md"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_FALSE(text.str().empty()) << model << "/" << id;
  return text.str();
}

ir::ManeuverSequence expect(const std::string& text) {
  std::string error;
  auto sequence = ir::parseManeuverList(text, &error);
  EXPECT_TRUE(sequence) << error;
  return sequence ? *sequence : ir::ManeuverSequence{};
}

bool hasId(const Stage& stage, const std::string& id) {
  for (const auto& f : stage.diagnostics)
    if (f.id == id) return true;
  return false;
}

TEST(Assess, ACorrectReplyIsValidAndCorrectAsWritten) {
  Assessment a = assessReply(reply("fixture-good", "ID1"), "ID1.md", expect("left,straight,right"));
  EXPECT_TRUE(a.reply.has_code);
  EXPECT_TRUE(a.reply.syntax_valid);
  EXPECT_TRUE(a.reply.semantic_correct);
  ASSERT_TRUE(a.reply.verify);
  EXPECT_EQ(a.reply.verify->verdict, planner::Verdict::Correct);
  // The claim covers every route from the sequence's three junctions on, and every sensor report.
  EXPECT_EQ(a.reply.verify->scope.from, 3);
  EXPECT_FALSE(a.reply.verify->scope.to);
  EXPECT_FALSE(a.reply.verify->scope.exact);
  EXPECT_TRUE(a.reply.verify->scope.every_report);
  EXPECT_TRUE(a.reply.verify->scope.not_proven.empty());
  EXPECT_EQ(a.reply.lines, 3u);  // three statements; comments and blank lines are not code
  EXPECT_EQ(a.horizon, 3);
  EXPECT_TRUE(a.repaired.semantic_correct);
  EXPECT_EQ(counterexample(a.reply), nullptr);
  EXPECT_EQ(assessmentToJson(a)["reply"]["verdict"], "correct");
}

// The paper's Listing 1 ("exactly one left/straight/right", in order) is right on exactly three
// junctions only: on four it admits a U-turn at 3 then the right at 4, and excludes a right at 4.
TEST(Assess, ThePapersListing1IsWrongOnARouteOfFourJunctions) {
  std::ifstream in(std::filesystem::path(HUMANAV_SOURCE_DIR) / "tests" / "llm" / "replies" / "horizon-listing1.md");
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty());
  Assessment a = assessReply(text.str(), "horizon-listing1.md", expect("left,straight,right"));
  EXPECT_TRUE(a.reply.syntax_valid);
  EXPECT_FALSE(a.reply.semantic_correct);
  ASSERT_TRUE(a.reply.verify);
  EXPECT_EQ(a.reply.verify->verdict, planner::Verdict::Wrong);
  ASSERT_TRUE(a.reply.verify->counterexample_witness);
  ASSERT_TRUE(a.reply.verify->missing_witness);
  EXPECT_EQ(a.reply.verify->counterexample_witness->plan.steps.size(), 4u);
  EXPECT_EQ(a.reply.verify->missing_witness->plan.steps.size(), 4u);
  EXPECT_FALSE(a.reply.verify->missing_witness->violated.empty());
  EXPECT_FALSE(a.repaired.semantic_correct);  // the repairs keep the meaning: still wrong
}

TEST(Assess, AMissingPeriodIsASyntaxErrorThatTheRepairsFix) {
  Assessment a = assessReply(reply("fixture-fixable", "ID0"), "ID0.md", expect("straight,right"));
  EXPECT_TRUE(a.reply.has_code);
  EXPECT_FALSE(a.reply.syntax_valid);
  EXPECT_FALSE(a.reply.semantic_correct);
  EXPECT_FALSE(a.reply.verify);
  EXPECT_TRUE(hasId(a.reply, "missing-period"));
  // The diagnostic points at the reply's own line and carries the offending text and the fix-it.
  const Finding* period = nullptr;
  for (const auto& f : a.reply.diagnostics)
    if (f.id == "missing-period") period = &f;
  ASSERT_NE(period, nullptr);
  EXPECT_EQ(period->file, "ID0.md");
  EXPECT_EQ(period->line, 5u);
  ASSERT_FALSE(period->fixits.empty());
  EXPECT_EQ(period->fixits[0].replacement, ".");
  EXPECT_TRUE(a.repaired.syntax_valid);
  EXPECT_TRUE(a.repaired.semantic_correct);
  ASSERT_FALSE(a.changes.empty());
  bool inserted = false;
  for (const auto& c : a.changes) inserted |= c.id == "missing-period";
  EXPECT_TRUE(inserted);
}

TEST(Assess, WrongOrderGivesTheCounterexamplePlanAsData) {
  Assessment a = assessReply(reply("fixture-broken", "ID1"), "ID1.md", expect("left,straight,right"));
  EXPECT_TRUE(a.reply.syntax_valid);
  EXPECT_FALSE(a.reply.semantic_correct);
  ASSERT_TRUE(a.reply.verify);
  EXPECT_EQ(a.reply.verify->verdict, planner::Verdict::Wrong);
  const planner::Plan* plan = counterexample(a.reply);
  ASSERT_NE(plan, nullptr);
  EXPECT_FALSE(planner::planFollows(*plan, expect("left,straight,right")));
  nlohmann::ordered_json feedback = feedbackJson(a.repaired);
  EXPECT_EQ(feedback["verdict"], "wrong");
  EXPECT_TRUE(feedback["counterexample"].is_object()) << feedback.dump();
  EXPECT_FALSE(a.repaired.semantic_correct);  // the repairs keep the meaning: still wrong
}

TEST(Assess, ContradictoryConstraintsAreInconsistentWithTheirConflict) {
  Assessment a = assessReply(reply("fixture-broken", "ID0"), "ID0.md", expect("straight,right"));
  ASSERT_TRUE(a.reply.verify);
  EXPECT_EQ(a.reply.verify->verdict, planner::Verdict::Inconsistent);
  EXPECT_EQ(a.reply.verify->conflict.size(), 2u);
  EXPECT_EQ(feedbackJson(a.reply)["conflict"].size(), 2u);
}

TEST(Assess, ProseWithoutCodeHasNoCode) {
  Assessment a = assessReply("I am sorry, I cannot write DLV.\n", "r.md", expect("left"));
  EXPECT_FALSE(a.reply.has_code);
  EXPECT_FALSE(a.reply.syntax_valid);
  EXPECT_TRUE(hasId(a.reply, "no-code-in-reply"));
  EXPECT_FALSE(a.repaired.has_code);
  EXPECT_EQ(feedbackJson(a.reply)["verdict"], "no-code");
}

TEST(Assess, ATooLargeReplyIsRefusedUnread) {
  AssessOptions options;
  options.max_reply_bytes = 16;
  Assessment a = assessReply(":- not cross_left(1).\n", "r.lp", expect("left"), options);
  EXPECT_FALSE(a.reply.has_code);
  EXPECT_TRUE(hasId(a.reply, "limit-exceeded"));
}

TEST(Assess, BinaryIsASyntaxErrorNotACrash) {
  std::string binary(
      "\x7f"
      "ELF\0\0\x01\x02:- \xff\xfe",
      13);
  Assessment a = assessReply(binary, "r.bin", expect("left"));
  EXPECT_FALSE(a.reply.syntax_valid);
  EXPECT_GT(a.reply.errors, 0u);
  EXPECT_NO_THROW(assessmentToJson(a).dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

TEST(Assess, TheScenarioTheSequenceAssumes) {
  AssessOptions options;
  options.scenario = "{\"step\": 1, \"junction\": \"intersection\"}\n{\"step\": 1, \"blocked\": \"straight\"}\n";
  Assessment a = assessReply(reply("fixture-good", "ID3"), "ID3.md", expect("intersection:straight"), options);
  EXPECT_TRUE(a.reply.semantic_correct) << assessmentToJson(a).dump(1);
  options.scenario = "{\"step\": 1, \"junction\": \"castle\"}\n";
  Assessment bad = assessReply(reply("fixture-good", "ID3"), "ID3.md", expect("intersection:straight"), options);
  EXPECT_FALSE(bad.reply.verify);
  EXPECT_GT(bad.reply.errors, 0u);
}

TEST(Assess, CodeLines) {
  EXPECT_EQ(codeLines(""), 0u);
  EXPECT_EQ(codeLines("a.\n\n  % comment\nb :- a.\n"), 2u);
  EXPECT_EQ(codeLines("%* block\n still *%\na.\n%* x *% b.\n"), 2u);
  EXPECT_EQ(codeLines("a.\nb."), 2u);
}

TEST(Assess, TheDialectTheFencesClaim) {
  EXPECT_EQ(claimedDialect("```dlv\na.\n```\n"), Dialect::Dlv);
  EXPECT_EQ(claimedDialect("text\n  ```Clingo {.lp}\na.\n```\n```clingo\nb.\n```\n"), Dialect::Clingo);
  EXPECT_EQ(claimedDialect("```dlv\na.\n```\n```clingo\nb.\n```\n"), Dialect::Auto);  // they disagree
  EXPECT_EQ(claimedDialect("```asp\na.\n```\n"), Dialect::Auto);
  EXPECT_EQ(claimedDialect("```\na.\n```\n"), Dialect::Auto);
  EXPECT_EQ(claimedDialect("no fence at all"), Dialect::Auto);
}

TEST(Assess, DialectMixingIsASyntaxErrorInTheClaimedDialectThatTheRepairsRewrite) {
  Assessment a = assessReply(reply("fixture-fixable", "ID1"), "ID1.md", expect("left,straight,right"));
  EXPECT_EQ(a.claimed, Dialect::Clingo);
  EXPECT_FALSE(a.reply.syntax_valid);  // #succ is DLV, not clingo
  EXPECT_TRUE(hasId(a.reply, "dialect-feature"));
  EXPECT_TRUE(a.repaired.syntax_valid);
  EXPECT_EQ(a.repaired.dialect, Dialect::Clingo);
  EXPECT_TRUE(a.repaired.semantic_correct);
  EXPECT_NE(a.repaired.code.find("T = 1+1"), std::string::npos) << a.repaired.code;
  EXPECT_NE(a.repaired.code.find("T = 2+1"), std::string::npos) << a.repaired.code;
}

}  // namespace
}  // namespace humanav::llm
