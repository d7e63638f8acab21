// The repair loop with a scripted transport (no sockets here; the client over real sockets is
// client_test.cc, the loop end to end tests/llm/run_llm_tests.py). Replies are written for tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kb/KnowledgeBase.h"
#include "llm/RepairLoop.h"

namespace humanav::llm {
namespace {

using ::testing::HasSubstr;

// Answers each request with the next reply text, as a chat completion; keeps the requests.
class ScriptedTransport : public Transport {
 public:
  explicit ScriptedTransport(std::vector<std::string> replies) : replies_(std::move(replies)) {}
  HttpResponse post(const HttpRequest& request) override {
    bodies.push_back(nlohmann::json::parse(request.body));
    HttpResponse response;
    response.status = 200;
    nlohmann::json j;
    j["id"] = "written-for-tests";
    j["choices"] = nlohmann::json::array(
        {{{"message", {{"role", "assistant"}, {"content", replies_[std::min(next_, replies_.size() - 1)]}}}}});
    ++next_;
    response.body = j.dump();
    return response;
  }
  std::vector<nlohmann::json> bodies;

 private:
  std::vector<std::string> replies_;
  std::size_t next_ = 0;
};

const char* const kReversed =
    "```\n:- #count{T : cross_left(T)} != 1.\n:- #count{T : cross_straight(T)} != 1.\n"
    ":- #count{T : cross_right(T)} != 1.\n:- cross_right(T1), cross_straight(T2), T1 >= T2.\n"
    ":- cross_straight(T2), cross_left(T3), T2 >= T3.\n```\n";
const char* const kMissingPeriod =
    "```\n:- not cross_left(1).\n:- not cross_straight(2).\n:- not cross_right(3)\n```\n";

struct LoopRun {
  SourceManager sources;
  DiagnosticEngine engine{sources};
  CollectingDiagnosticConsumer collected;
  ScriptedTransport transport;
  std::vector<int> idle, resumed;
  explicit LoopRun(std::vector<std::string> replies) : transport(std::move(replies)) { engine.addConsumer(&collected); }
  LoopResult run(int rounds) {
    ClientOptions options;
    options.base_url = "http://127.0.0.1:9/v1";
    options.model = "test-model";
    options.sleep = [](double) {};
    ChatClient client(options, transport);
    PromptInput prompt;
    prompt.handbook = kb::handbookText();
    prompt.instruction = "Turn left at the next junction, then go straight, then turn right.";
    LoopOptions loop;
    loop.rounds = rounds;
    loop.before_request = [this](int r) { idle.push_back(r); };
    loop.after_reply = [this](int r) { resumed.push_back(r); };
    std::string error;
    auto expected = ir::parseManeuverList("left,straight,right", &error);
    EXPECT_TRUE(expected) << error;
    LoopResult result = runRepairLoop(client, initialMessages(prompt), *expected, loop, engine);
    engine.flush();
    return result;
  }
};

TEST(RepairLoop, RepairsWhatHumanavCanInTheSameRound) {
  LoopRun run({kMissingPeriod});
  LoopResult result = run.run(3);
  EXPECT_TRUE(result.correct);
  EXPECT_EQ(result.succeeded_round, 1);
  EXPECT_EQ(result.verdict, "correct");
  EXPECT_THAT(result.constraints, HasSubstr(":- not cross_right(3)."));
  ASSERT_EQ(result.rounds.size(), 1u);
  EXPECT_FALSE(result.rounds[0].correct_as_written);
  EXPECT_THAT(result.rounds[0].summary, HasSubstr("[missing-period]"));
  EXPECT_EQ(run.transport.bodies.size(), 1u);
  EXPECT_TRUE(run.collected.diagnostics.empty());
  EXPECT_EQ(run.idle, std::vector<int>{1});
  EXPECT_EQ(run.resumed, std::vector<int>{1});
}

TEST(RepairLoop, SendsTheCounterexampleBackAndSucceedsInALaterRound) {
  LoopRun run({kReversed, kMissingPeriod});
  LoopResult result = run.run(3);
  EXPECT_TRUE(result.correct);
  EXPECT_EQ(result.succeeded_round, 2);
  ASSERT_EQ(run.transport.bodies.size(), 2u);
  const auto& messages = run.transport.bodies[1]["messages"];
  ASSERT_EQ(messages.size(), 4u);
  EXPECT_EQ(messages[2]["role"], "assistant");
  EXPECT_EQ(messages[2]["content"], kReversed);
  std::string feedback = messages[3]["content"];
  EXPECT_THAT(feedback, HasSubstr("Verdict: wrong."));
  EXPECT_THAT(feedback, HasSubstr("A plan that your constraints allow but that does not follow the instruction:\n"
                                  "On 3 junctions: 1 intersection: right, 2 intersection: straight, 3 "
                                  "intersection: left\n  sensor report: nothing reported"));
  EXPECT_THAT(feedback, HasSubstr("A plan that follows the instruction but that your constraints exclude:"));
  EXPECT_EQ(feedback, result.rounds[0].feedback);
}

TEST(RepairLoop, StopsAtTheRoundsWithAnHonestVerdict) {
  LoopRun run({kReversed});
  LoopResult result = run.run(2);
  EXPECT_FALSE(result.correct);
  EXPECT_EQ(result.succeeded_round, 0);
  EXPECT_EQ(result.verdict, "wrong");
  EXPECT_TRUE(result.constraints.empty());
  EXPECT_EQ(result.rounds.size(), 2u);
  EXPECT_EQ(run.transport.bodies.size(), 2u);
  EXPECT_TRUE(result.rounds[1].feedback.empty());  // nothing is sent after the last round
  ASSERT_EQ(run.collected.diagnostics.size(), 1u);
  EXPECT_EQ(run.collected.diagnostics[0].diag, DiagId::LlmNotCorrect);
  EXPECT_THAT(run.collected.diagnostics[0].message,
              HasSubstr("no round of 2 gave constraints that mean 'left,straight,right': after 2 rounds the last "
                        "reply is wrong"));
}

TEST(RepairLoop, TheDiagnosticsOfTheReplyGoBackAsJson) {
  LoopRun run({"```\n:- not cross_left(1).\n:- not go_straight(2).\n```\n"});
  LoopResult result = run.run(1);
  ASSERT_EQ(result.rounds.size(), 1u);
  ASSERT_TRUE(result.rounds[0].assessment);
  RepairFeedback feedback = feedbackFor(*result.rounds[0].assessment, Dialect::Dlv);
  bool found = false;
  for (const auto& d : feedback.diagnostics)
    if (d["id"] == "undefined-predicate") {
      found = true;
      EXPECT_EQ(d["text"], "go_straight(2)");
      EXPECT_EQ(d["fixit"], "cross_straight");
      EXPECT_EQ(d["line"], 3);  // the reply's own line
    }
  EXPECT_TRUE(found) << feedback.diagnostics.dump();
}

}  // namespace
}  // namespace humanav::llm
