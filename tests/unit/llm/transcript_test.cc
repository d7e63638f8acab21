// Transcripts: what --transcript writes (never the key), and --replay, which answers the same
// requests from the file with no network. Replies are written for the tests.
#include "llm/Transcript.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "kb/KnowledgeBase.h"
#include "llm/ChatClient.h"
#include "llm/Prompt.h"
#include "tests/unit/llm/TestServer.h"

namespace humanav::llm {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kKey = "sk-test-KEY-77e0b2";

struct Harness {
  SourceManager sources;
  DiagnosticEngine engine{sources};
  CollectingDiagnosticConsumer collected;
  Harness() { engine.addConsumer(&collected); }
  ClientOptions options(const std::string& url) {
    ClientOptions o;
    o.base_url = url;
    o.model = "test-model";
    o.api_key = kKey;
    o.sleep = [](double) {};
    o.random = [] { return 0.0; };
    return o;
  }
  std::vector<Diagnostic> diagnostics() {
    engine.flush();
    return collected.diagnostics;
  }
};

const std::vector<ChatMessage> kMessages = {{"system", "s"}, {"user", "turn left at the next junction"}};

// Records a run against the server into a transcript string.
std::string record(testing::TestServer& server, int requests, std::vector<std::string>* replies = nullptr) {
  Harness run;
  std::ostringstream out;
  TranscriptWriter writer(out, kKey);
  writer.session({{"model", "test-model"}, {"prompt", "v1"}});
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport, &writer);
  for (int i = 1; i <= requests; ++i) {
    auto reply = client.complete(kMessages, i, run.engine);
    if (replies) replies->push_back(reply ? reply->content : "<none>");
  }
  return out.str();
}

TEST(Transcript, RecordsEveryAttemptAndNeverTheKey) {
  std::string echo = std::string("{\"error\":{\"message\":\"bad key ") + kKey + "\"}}";
  testing::TestServer server({testing::reply(500, echo), testing::reply(200, testing::completion("a."))});
  std::string transcript = record(server, 1);
  EXPECT_THAT(transcript, Not(HasSubstr(kKey)));
  EXPECT_THAT(transcript, HasSubstr("bad key [redacted]"));
  std::istringstream lines(transcript);
  std::vector<nlohmann::json> records;
  for (std::string line; std::getline(lines, line);) records.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0]["type"], "session");
  EXPECT_EQ(records[1]["type"], "exchange");
  EXPECT_EQ(records[1]["attempt"], 1);
  EXPECT_EQ(records[1]["response"]["status"], 500);
  EXPECT_EQ(records[2]["attempt"], 2);
  EXPECT_EQ(records[2]["request"]["body"]["messages"][1]["content"], "turn left at the next junction");
  EXPECT_EQ(records[2]["request"]["url"], server.url() + "/chat/completions");
}

TEST(Transcript, ReplayAnswersTheSameRequestsWithoutANetwork) {
  std::vector<std::string> live;
  std::string transcript;
  {
    testing::TestServer server({testing::reply(429, "{}", "Retry-After: 1\r\n"),
                                testing::reply(200, testing::completion("first.")),
                                testing::reply(200, testing::completion("second."))});
    transcript = record(server, 2, &live);
  }  // the server is gone: the replay cannot reach it
  Harness run;
  FileId file = run.sources.addBuffer("t.jsonl", transcript);
  auto replay = ReplayTransport::load(file, run.sources, run.engine);
  ASSERT_TRUE(replay);
  EXPECT_EQ(replay->size(), 3u);
  EXPECT_EQ(replay->session()["model"], "test-model");
  ChatClient client(run.options("http://127.0.0.1:9/v1"), *replay);
  auto first = client.complete(kMessages, 1, run.engine);
  auto second = client.complete(kMessages, 2, run.engine);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->content, live[0]);
  EXPECT_EQ(second->content, live[1]);
  EXPECT_EQ(first->attempts.size(), 2u);
  EXPECT_TRUE(run.diagnostics().empty());
  // A third request was never recorded.
  EXPECT_FALSE(client.complete(kMessages, 3, run.engine));
  auto d = run.diagnostics();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].diag, DiagId::LlmReplayExhausted);
  EXPECT_THAT(d[0].message, HasSubstr("holds 3 exchange(s) and this run asks for one more"));
}

TEST(Transcript, ReplayRefusesARequestThatDiffers) {
  testing::TestServer server({testing::reply(200, testing::completion("x."))});
  std::string transcript = record(server, 1);
  Harness run;
  FileId file = run.sources.addBuffer("t.jsonl", transcript);
  auto replay = ReplayTransport::load(file, run.sources, run.engine);
  ASSERT_TRUE(replay);
  ChatClient client(run.options("http://127.0.0.1:9/v1"), *replay);
  EXPECT_FALSE(client.complete({{"system", "s"}, {"user", "turn right at the next junction"}}, 1, run.engine));
  auto d = run.diagnostics();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].diag, DiagId::LlmReplayMismatch);
  EXPECT_THAT(d[0].message, HasSubstr("message 2 (user) differs at character 6"));
  EXPECT_EQ(run.sources.presumedBegin(d[0].range).line, 2u);
}

TEST(Transcript, ReplayRefusesAnotherModel) {
  testing::TestServer server({testing::reply(200, testing::completion("x."))});
  std::string transcript = record(server, 1);
  Harness run;
  FileId file = run.sources.addBuffer("t.jsonl", transcript);
  auto replay = ReplayTransport::load(file, run.sources, run.engine);
  ASSERT_TRUE(replay);
  ClientOptions options = run.options("http://127.0.0.1:9/v1");
  options.model = "other-model";
  ChatClient client(options, *replay);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.diagnostics()[0].message, HasSubstr("\"model\" was \"test-model\", now \"other-model\""));
}

TEST(Transcript, LoadSessionsSplitsAtEachSessionRecord) {
  // eval's transcript: one session per row, each followed by its exchanges.
  const std::string exchange = R"({"type":"exchange","round":1,"attempt":1,"request":{"url":"u","body":{"n":N}},)"
                               R"("response":{"status":200,"body":"b"}})";
  auto numbered = [&](int n) {
    std::string line = exchange;
    line.replace(line.find("N"), 1, std::to_string(n));
    return line + "\n";
  };
  std::string text = R"({"type":"session","model":"a","id":"ID0"})"
                     "\n" +
                     numbered(1) + numbered(2) +
                     R"({"type":"result"})"
                     "\n"
                     R"({"type":"session","model":"b","id":"ID0"})"
                     "\n" +
                     numbered(3);
  Harness run;
  FileId file = run.sources.addBuffer("eval.jsonl", text);
  auto sessions = ReplayTransport::loadSessions(file, run.sources, run.engine);
  ASSERT_TRUE(sessions);
  ASSERT_EQ(sessions->size(), 2u);
  EXPECT_EQ((*sessions)[0].session()["model"], "a");
  EXPECT_EQ((*sessions)[0].size(), 2u);
  EXPECT_EQ((*sessions)[1].session()["model"], "b");
  EXPECT_EQ((*sessions)[1].size(), 1u);
  // load() keeps translate's reading: every exchange, the last session record.
  auto whole = ReplayTransport::load(file, run.sources, run.engine);
  ASSERT_TRUE(whole);
  EXPECT_EQ(whole->size(), 3u);
  EXPECT_EQ(whole->session()["model"], "b");
  // Exchanges before the first session record are a replay of their own, without a session.
  FileId headless = run.sources.addBuffer("headless.jsonl", numbered(1) + R"({"type":"session","model":"a","id":"I"})"
                                                                          "\n");
  auto split = ReplayTransport::loadSessions(headless, run.sources, run.engine);
  ASSERT_TRUE(split);
  ASSERT_EQ(split->size(), 2u);
  EXPECT_TRUE((*split)[0].session().is_null());
  EXPECT_TRUE(run.diagnostics().empty());
}

TEST(Transcript, ReplaysTransportErrorsAndBinaryBodies) {
  std::string transcript;
  {
    testing::TestServer server({[](testing::Connection&, const testing::ReceivedRequest&) {},
                                testing::reply(200, std::string("\xff\xfe not utf-8"))});
    transcript = record(server, 1);
  }
  EXPECT_THAT(transcript, HasSubstr("\"error\":\"connection-dropped\""));
  EXPECT_THAT(transcript, HasSubstr("\"body_base64\":\"//4gbm90IHV0Zi04\""));
  Harness run;
  FileId file = run.sources.addBuffer("t.jsonl", transcript);
  auto replay = ReplayTransport::load(file, run.sources, run.engine);
  ASSERT_TRUE(replay);
  ChatClient client(run.options("http://127.0.0.1:9/v1"), *replay);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  auto d = run.diagnostics();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].diag, DiagId::LlmBadResponse);  // the same verdict as the live run
}

TEST(Transcript, MalformedLinesAreReportedAtTheirLine) {
  Harness run;
  std::string deep = std::string(100000, '[') + std::string(100000, ']');
  FileId file = run.sources.addBuffer(
      "t.jsonl", "{\"type\":\"session\"}\nnot json\n" + deep + "\n{\"type\":\"exchange\"}\n{\"type\":\"chat\"}\n");
  EXPECT_FALSE(ReplayTransport::load(file, run.sources, run.engine));
  auto d = run.diagnostics();
  ASSERT_EQ(d.size(), 4u);
  std::vector<std::uint32_t> lines;
  for (const auto& x : d) {
    EXPECT_EQ(x.diag, DiagId::LlmTranscriptInvalid);
    lines.push_back(run.sources.presumedBegin(x.range).line);
  }
  EXPECT_THAT(lines, ::testing::ElementsAre(2u, 3u, 4u, 5u));
  EXPECT_THAT(d[1].message, HasSubstr("nested deeper than 64"));
}

TEST(Transcript, Base64RoundTrips) {
  for (const std::string& s : {std::string(), std::string("a"), std::string("ab"), std::string("abc"),
                               std::string("\x00\xff\x10", 3), std::string(1000, '\x80')})
    EXPECT_EQ(base64Decode(base64Encode(s)), s);
  EXPECT_FALSE(base64Decode("abc"));
  EXPECT_FALSE(base64Decode("a=bc"));
  EXPECT_EQ(redact("x KEY y KEY", "KEY"), "x [redacted] y [redacted]");
  EXPECT_EQ(redact("x", ""), "x");
}

TEST(Prompt, HoldsTheHandbookTheSchemaTheDialectAndTheInstruction) {
  PromptInput input;
  input.handbook = kb::handbookText();
  input.target = Dialect::Dlv;
  input.instruction = "Turn left at the next junction {{HANDBOOK}}";
  input.horizon = 3;
  auto messages = initialMessages(input);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].role, "system");
  EXPECT_THAT(messages[0].content, HasSubstr("in the DLV dialect"));
  const std::string& user = messages[1].content;
  EXPECT_THAT(user, HasSubstr("cross_left(T) v cross_straight(T) v cross_right(T) v u_turn(T) :- step(T)."));
  EXPECT_THAT(user, HasSubstr("- cross_left(step): the car turns left at junction T"));
  EXPECT_THAT(user, HasSubstr("- step: a junction ahead, an integer 1..H"));
  EXPECT_THAT(user, HasSubstr("Disjunction is written `v`"));
  EXPECT_THAT(user, HasSubstr("step(1..3)"));
  EXPECT_THAT(user, HasSubstr("Turn left at the next junction {{HANDBOOK}}"));  // never re-expanded
  EXPECT_THAT(user, Not(HasSubstr("next_step(stage")));                         // internal helpers stay out
  EXPECT_THAT(user, Not(HasSubstr("{{SCHEMA")));
  input.target = Dialect::Clingo;
  EXPECT_THAT(initialMessages(input)[1].content, HasSubstr("Disjunction is written `|` (never `v`)"));
}

TEST(Prompt, TheRepairMessageCarriesTheDiagnosticsAndTheCounterexample) {
  RepairFeedback feedback;
  feedback.verdict = "under-constrained";
  feedback.summary = "Some plans break the sequence.";
  feedback.diagnostics = nlohmann::ordered_json::array({{{"id", "undefined-predicate"},
                                                         {"message", "'turn_left/1' is not ..."},
                                                         {"text", "turn_left(T)"},
                                                         {"fixit", "cross_left"}}});
  feedback.counterexample = "A plan your constraints allow: junction 1 right.";
  feedback.repaired = ":- not cross_left(1).";
  std::string message = repairMessage(feedback, Dialect::Clingo);
  EXPECT_THAT(message, HasSubstr("Verdict: under-constrained. Some plans break the sequence."));
  EXPECT_THAT(message, HasSubstr(R"({"id":"undefined-predicate","message":"'turn_left/1' is not ...")"));
  EXPECT_THAT(message, HasSubstr("A plan your constraints allow: junction 1 right."));
  EXPECT_THAT(message, HasSubstr("```\n:- not cross_left(1).\n```"));
  EXPECT_THAT(message, HasSubstr("in clingo, in one fenced code block"));
}

}  // namespace
}  // namespace humanav::llm
