// llm/Eval.h: the suite format (tests/data/instructions.tsv's, with optional ids), recorded replies
// and one evaluation row.
#include "llm/Eval.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace humanav::llm {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::filesystem::path kData = std::filesystem::path(HUMANAV_SOURCE_DIR) / "tests" / "data";

TEST(Suite, TheInstructionTableIsASuiteAsItIs) {
  Suite suite = parseSuite(slurp(kData / "instructions.tsv"));
  for (const auto& e : suite.errors) ADD_FAILURE() << "line " << e.line << ": " << e.message;
  ASSERT_GT(suite.entries.size(), 120u);
  for (const auto& entry : suite.entries) EXPECT_EQ(entry.id, "L" + std::to_string(entry.line));
}

TEST(Suite, ThePaperSuiteHasItsIdsAndTheScenarioOfId3) {
  Suite suite = parseSuite(slurp(kData / "paper-suite.tsv"));
  ASSERT_TRUE(suite.errors.empty());
  ASSERT_EQ(suite.entries.size(), 4u);
  EXPECT_EQ(suite.entries[0].id, "ID0");
  EXPECT_EQ(suite.entries[1].expected, "left,straight,right");
  EXPECT_EQ(suite.entries[3].scenario,
            "{\"step\": 1, \"junction\": \"intersection\"}\n{\"step\": 1, \"blocked\": \"straight\"}\n");
}

TEST(Suite, BrokenLinesAreNamedWithTheirNumbers) {
  Suite suite = parseSuite(
      "# comment\nID0\tturn left\tleft\nno tab here\nID1\tturn right\tsideways\nID0\tturn left\tleft\n"
      "a\tb\tc\td\te\n\n");
  ASSERT_EQ(suite.errors.size(), 4u);
  EXPECT_EQ(suite.errors[0].line, 3u);
  EXPECT_EQ(suite.errors[1].line, 4u);
  EXPECT_NE(suite.errors[1].message.find("'sideways'"), std::string::npos) << suite.errors[1].message;
  EXPECT_NE(suite.errors[2].message.find("used twice"), std::string::npos);
  EXPECT_EQ(suite.errors[3].line, 6u);
  EXPECT_EQ(suite.entries.size(), 1u);
}

TEST(ModelDirectoryName, NeverAPathNeverHidden) {
  EXPECT_EQ(modelDirectoryName("gpt-4o"), "gpt-4o");
  EXPECT_EQ(modelDirectoryName("meta-llama/llama-4-scout"), "meta-llama_llama-4-scout");
  EXPECT_EQ(modelDirectoryName("../../etc"), "_.._.._etc");
  EXPECT_EQ(modelDirectoryName(".."), "_..");
  EXPECT_EQ(modelDirectoryName("."), "_.");
  EXPECT_EQ(modelDirectoryName(".hidden"), "_.hidden");
  EXPECT_EQ(modelDirectoryName("/abs"), "_abs");
  EXPECT_EQ(modelDirectoryName("a\\b\nc d"), "a_b_c_d");
  EXPECT_EQ(modelDirectoryName("qwen2.5:7b"), "qwen2.5_7b");
  EXPECT_EQ(modelDirectoryName(""), "");
  EXPECT_EQ(modelDirectoryName(std::string(201, 'x')), "");
  EXPECT_EQ(modelDirectoryName(std::string(200, 'x')), std::string(200, 'x'));
}

TEST(Suite, ARowWhoseScenarioIsBrokenOrWhoseIdNamesNoFileIsRefused) {
  Suite suite = parseSuite(
      "A\tturn left\tleft\t{\"step\":1,\"landmark\":\"a\\\").#script\"}\n"
      "B\tturn left\tleft\t{\"step\":\n"
      "C\tturn left\tleft\t{\"step\": 1, \"junction\": \"intersection\"}\n"
      "a/b\tturn left\tleft\n");
  ASSERT_EQ(suite.errors.size(), 3u);
  EXPECT_EQ(suite.errors[0].line, 1u);
  EXPECT_THAT(suite.errors[0].message, ::testing::HasSubstr("the scenario is not valid: "));
  EXPECT_THAT(suite.errors[0].message, ::testing::HasSubstr("[scenario-bad-value]"));
  EXPECT_THAT(suite.errors[1].message, ::testing::HasSubstr("[scenario-syntax]"));
  EXPECT_EQ(suite.errors[2].line, 4u);
  EXPECT_THAT(suite.errors[2].message, ::testing::HasSubstr("the id 'a/b' is not valid: it holds a '/'"));
  ASSERT_EQ(suite.entries.size(), 1u);
  EXPECT_EQ(suite.entries[0].id, "C");
}

TEST(Suite, CrlfEmptyAndBinary) {
  Suite crlf = parseSuite("ID0\tturn left\tleft\r\n");
  ASSERT_EQ(crlf.entries.size(), 1u);
  EXPECT_EQ(crlf.entries[0].expected, "left");
  EXPECT_EQ(parseSuite("# only a comment\n").errors.size(), 1u);
  EXPECT_EQ(parseSuite(std::string("ID0\tturn\0left\tleft\n", 19)).errors.size(), 1u);
}

TEST(RecordedReplies, ModelsAreTheSubdirectoriesSorted) {
  std::string error;
  auto replies = RecordedReplies::open((kData / "replies").string(), 1 << 20, &error);
  ASSERT_TRUE(replies) << error;
  EXPECT_EQ(replies->models(), (std::vector<std::string>{"fixture-broken", "fixture-fixable", "fixture-good"}));
  SuiteEntry id3;
  id3.id = "ID3";
  EXPECT_EQ(replies->reply("fixture-broken", id3).status, ReplyText::Status::Missing);
  EXPECT_EQ(replies->reply("fixture-good", id3).status, ReplyText::Status::Ok);
  EXPECT_FALSE(RecordedReplies::open((kData / "paper-suite.tsv").string(), 1 << 20, &error));
  EXPECT_NE(error.find("not a directory"), std::string::npos);
}

TEST(Evaluate, ARowFromARecordedReply) {
  std::string error;
  auto replies = RecordedReplies::open((kData / "replies").string(), 1 << 20, &error);
  ASSERT_TRUE(replies);
  Suite suite = parseSuite(slurp(kData / "paper-suite.tsv"));
  EvalRow row = evaluate(suite.entries[0], "fixture-fixable", *replies, {});
  EXPECT_EQ(row.status, "assessed");
  EXPECT_EQ(row.rounds, 0);
  ASSERT_TRUE(row.assessment);
  EXPECT_FALSE(row.assessment->reply.syntax_valid);
  EXPECT_TRUE(row.assessment->repaired.semantic_correct);
  nlohmann::ordered_json j = evalRowToJson(row);
  EXPECT_EQ(j["before"]["diagnostics"], nlohmann::ordered_json::array({"missing-period"}));
  EXPECT_EQ(j["after"]["verdict"], "correct");
  EvalRow missing = evaluate(suite.entries[3], "fixture-broken", *replies, {});
  EXPECT_EQ(missing.status, "missing");
  EXPECT_TRUE(evalRowToJson(missing)["before"].is_null());
}

}  // namespace
}  // namespace humanav::llm
