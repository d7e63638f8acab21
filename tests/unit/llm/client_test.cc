// The chat-completions client over real sockets, against the scripted server on 127.0.0.1
// (TestServer.h). Every reply here is written for the tests. Waits between retries go to a
// recording sleep, so the tests check the delays asked for without waiting them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <sstream>

#include "llm/ChatClient.h"
#include "llm/Transcript.h"
#include "tests/unit/llm/TestServer.h"

namespace humanav::llm {
namespace {

using testing::Connection;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ReceivedRequest;
using testing::TestServer;

constexpr const char* kKey = "sk-test-KEY-4f9a1c";

struct Harness {
  SourceManager sources;
  DiagnosticEngine engine{sources};
  CollectingDiagnosticConsumer collected;
  std::vector<double> slept;
  Harness() { engine.addConsumer(&collected); }
  ClientOptions options(const std::string& url) {
    ClientOptions o;
    o.base_url = url;
    o.model = "test-model";
    o.api_key = kKey;
    o.request_timeout_seconds = 5;
    o.sleep = [this](double s) { slept.push_back(s); };
    o.random = [] { return 0.5; };
    return o;
  }
  std::vector<Diagnostic> diagnostics() {
    engine.flush();
    return collected.diagnostics;
  }
  std::string only(DiagId expected) {
    auto all = diagnostics();
    EXPECT_EQ(all.size(), 1u);
    if (all.empty()) return "";
    EXPECT_EQ(diagInfo(all[0].diag).id, diagInfo(expected).id) << all[0].message;
    std::string text = all[0].message;
    for (const auto& n : all[0].notes) text += "\n" + n.message;
    EXPECT_THAT(text, Not(HasSubstr(kKey)));
    return all[0].message;
  }
};

const std::vector<ChatMessage> kMessages = {{"system", "You write ASP."}, {"user", "turn left"}};

TEST(ChatClient, SendsTheConversationWithTheBearerKeyAndReadsTheReply) {
  TestServer server({testing::reply(200, testing::completion("```\n:- not cross_left(1).\n```"))});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  auto reply = client.complete(kMessages, 1, run.engine);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->content, "```\n:- not cross_left(1).\n```");
  EXPECT_EQ(reply->finish_reason, "stop");
  std::vector<ReceivedRequest> requests = server.requests();
  ASSERT_EQ(requests.size(), 1u);
  const ReceivedRequest& request = requests[0];
  EXPECT_THAT(request.head, HasSubstr("POST /v1/chat/completions HTTP/1.1"));
  EXPECT_TRUE(request.hasHeader(std::string("Authorization: Bearer ") + kKey));
  auto body = nlohmann::json::parse(request.body);
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_EQ(body["stream"], false);
  EXPECT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][1]["content"], "turn left");
  EXPECT_THAT(request.body, Not(HasSubstr(kKey)));
  EXPECT_TRUE(run.diagnostics().empty());
}

TEST(ChatClient, SendsNoAuthorizationWithoutAKey) {
  TestServer server({testing::reply(200, testing::completion("x."))});
  Harness run;
  CurlTransport transport;
  ClientOptions options = run.options(server.url() + "/");
  options.api_key.clear();
  ChatClient client(options, transport);
  ASSERT_TRUE(client.complete(kMessages, 1, run.engine));
  EXPECT_FALSE(server.requests()[0].hasHeader("Authorization"));
  EXPECT_THAT(server.requests()[0].head, HasSubstr("POST /v1/chat/completions "));
}

TEST(ChatClient, ABadKeyIsReportedWithoutTheKeyEvenWhenTheServerEchoesIt) {
  std::string echo = std::string(R"({"error":{"message":"Incorrect API key provided: )") + kKey + R"("}})";
  TestServer server({testing::reply(401, echo)});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  std::string message = run.only(DiagId::LlmAuthFailed);
  EXPECT_THAT(message, HasSubstr("HTTP 401 Unauthorized: the API key is not accepted"));
  EXPECT_THAT(message, HasSubstr("Incorrect API key provided: [redacted]"));
  EXPECT_EQ(server.requests().size(), 1u);  // never retried
}

TEST(ChatClient, ForbiddenWithoutAKeySaysNoneWasSent) {
  TestServer server({testing::reply(403, R"({"error":"forbidden"})")});
  Harness run;
  CurlTransport transport;
  ClientOptions options = run.options(server.url());
  options.api_key.clear();
  ChatClient client(options, transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmAuthFailed), HasSubstr("it wants an API key and none was sent"));
}

TEST(ChatClient, Retries429HonouringRetryAfter) {
  TestServer server({testing::reply(429, R"({"error":{"message":"slow down"}})", "Retry-After: 7\r\n"),
                     testing::reply(200, testing::completion("ok."))});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  auto reply = client.complete(kMessages, 1, run.engine);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->content, "ok.");
  ASSERT_EQ(run.slept.size(), 1u);
  EXPECT_DOUBLE_EQ(run.slept[0], 7);  // the server's wish, longer than the first backoff
  ASSERT_EQ(reply->attempts.size(), 2u);
  EXPECT_EQ(reply->attempts[0].status, 429);
  EXPECT_EQ(reply->attempts[1].status, 200);
  EXPECT_DOUBLE_EQ(reply->attempts[1].waited_seconds, 7);
}

TEST(ChatClient, ARetryAfterLongerThanTheCapIsAnErrorNotAWait) {
  TestServer server({testing::reply(429, "{}", "Retry-After: 3600\r\n")});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_TRUE(run.slept.empty());
  EXPECT_THAT(run.only(DiagId::LlmServerError), HasSubstr("asks to retry after 3600 s, longer than the 60 s"));
}

TEST(ChatClient, Retries5xxWithExponentialBackoffThenSucceeds) {
  TestServer server(
      {testing::reply(500, "oops"), testing::reply(503, "busy"), testing::reply(200, testing::completion("fine."))});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  auto reply = client.complete(kMessages, 1, run.engine);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->content, "fine.");
  // base 1 s doubling, jitter factor 0.5 + 0.5 * 0.5 = 0.75.
  EXPECT_THAT(run.slept, ::testing::ElementsAre(0.75, 1.5));
  EXPECT_EQ(server.requests().size(), 3u);
}

TEST(ChatClient, GivesUpAfterTheLastAttemptWithTheStatus) {
  TestServer server({testing::reply(502, R"({"error":{"message":"upstream down"}})")});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  std::string message = run.only(DiagId::LlmServerError);
  EXPECT_THAT(message, HasSubstr("HTTP 502 Bad Gateway (after 4 attempts)"));
  EXPECT_THAT(message, HasSubstr("upstream down"));
  EXPECT_EQ(server.requests().size(), 4u);
  EXPECT_EQ(run.slept.size(), 3u);
}

TEST(ChatClient, A404IsNotRetriedAndNamesTheURL) {
  TestServer server({testing::reply(404, R"({"error":{"message":"model 'nope' not found"}})")});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  std::string message = run.only(DiagId::LlmServerError);
  EXPECT_THAT(message, HasSubstr("HTTP 404 Not Found"));
  EXPECT_THAT(message, HasSubstr(server.url() + "/chat/completions"));
  EXPECT_EQ(server.requests().size(), 1u);
}

TEST(ChatClient, ADroppedConnectionIsRetriedThenReported) {
  TestServer server({[](Connection&, const ReceivedRequest&) {}});  // reads the request, closes
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmConnectionFailed),
              HasSubstr("closed the connection before its reply was complete (after 4 attempts)"));
  EXPECT_EQ(server.requests().size(), 4u);
}

TEST(ChatClient, ADroppedConnectionThenAGoodReply) {
  TestServer server({[](Connection&, const ReceivedRequest&) {}, testing::reply(200, testing::completion("a."))});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  auto reply = client.complete(kMessages, 1, run.engine);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->attempts[0].error, "connection-dropped");
}

TEST(ChatClient, ABodyCutShortOfItsContentLengthIsADroppedConnection) {
  TestServer server({[](Connection& c, const ReceivedRequest&) {
    std::string body = testing::completion("x.");
    c.send("HTTP/1.1 200 OK\r\nContent-Length: " + std::to_string(body.size() + 100) + "\r\n\r\n" + body);
  }});
  Harness run;
  CurlTransport transport;
  ClientOptions options = run.options(server.url());
  options.max_attempts = 1;
  ChatClient client(options, transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  run.only(DiagId::LlmConnectionFailed);
}

TEST(ChatClient, AReplyThatIsNotHttpIsABadResponseNotABadUrl) {
  TestServer server({[](Connection& c, const ReceivedRequest&) { c.send("SSH-2.0-OpenSSH_9.6\r\n"); }});
  Harness run;
  CurlTransport transport;
  ClientOptions options = run.options(server.url());
  options.max_attempts = 1;
  ChatClient client(options, transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmBadResponse), HasSubstr("did not answer in HTTP"));
}

TEST(ChatClient, ThePathGoesBeforeTheQuery) {
  std::string seen;
  TestServer server({[&seen](Connection& c, const ReceivedRequest& r) {
    seen = r.head.substr(0, r.head.find("\r\n"));
    testing::reply(200, testing::completion("x."))(c, r);
  }});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url() + "?api-version=2024-06-01"), transport);
  EXPECT_EQ(client.endpoint(), server.url() + "/chat/completions?api-version=2024-06-01");
  EXPECT_TRUE(client.complete(kMessages, 1, run.engine));
  EXPECT_EQ(seen, "POST /v1/chat/completions?api-version=2024-06-01 HTTP/1.1");
  ChatClient full(run.options("http://h/v1/chat/completions/?a=1"), transport);
  EXPECT_EQ(full.endpoint(), "http://h/v1/chat/completions?a=1");
}

TEST(ChatClient, ARefusedConnectionIsReportedAtOnce) {
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options("http://127.0.0.1:" + std::to_string(testing::closedPort()) + "/v1"), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmConnectionFailed), HasSubstr("refused the connection"));
  EXPECT_TRUE(run.slept.empty());
}

TEST(ChatClient, ASlowServerHitsTheTotalTimeout) {
  TestServer server({[](Connection& c, const ReceivedRequest&) {
    c.wait(3);
    c.respond(200, testing::completion("late."));
  }});
  Harness run;
  CurlTransport transport;
  ClientOptions options = run.options(server.url());
  options.request_timeout_seconds = 0.3;
  ChatClient client(options, transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmTimeout), HasSubstr("did not finish its reply within 300 ms"));
  EXPECT_EQ(server.requests().size(), 1u);  // a timeout is not retried
}

TEST(ChatClient, ATruncatedJsonBodyIsSaidToBeTruncated) {
  std::string full = testing::completion("turn left.");
  TestServer server({testing::reply(200, full.substr(0, full.size() / 2))});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmBadResponse), HasSubstr("before the document does (a truncated body)"));
}

TEST(ChatClient, AnHtmlPageIsNotAChatCompletion) {
  TestServer server({[](Connection& c, const ReceivedRequest&) {
    c.respond(200, "<html><body>Welcome to nginx</body></html>", "", "text/html");
  }});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  std::string message = run.only(DiagId::LlmBadResponse);
  EXPECT_THAT(message, HasSubstr("(Content-Type: text/html)"));
  EXPECT_THAT(message, HasSubstr("not JSON at byte"));
}

TEST(ChatClient, JsonWithoutChoicesIsNotAChatCompletion) {
  TestServer server({testing::reply(200, R"({"object":"list","data":[]})")});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmBadResponse), HasSubstr("no \"choices\" array"));
}

TEST(ChatClient, AnEmptyReplyIsReportedWithItsFinishReason) {
  TestServer server({testing::reply(200, testing::completion("  \n", "length"))});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmEmptyReply), HasSubstr("sent an empty reply (finish_reason: 'length')"));
}

TEST(ChatClient, NullContentIsAnEmptyReply) {
  TestServer server(
      {testing::reply(200, R"({"choices":[{"message":{"role":"assistant","content":null},"finish_reason":"stop"}]})")});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  run.only(DiagId::LlmEmptyReply);
}

TEST(ChatClient, ContentPartsAreJoined) {
  TestServer server({testing::reply(
      200, R"({"choices":[{"message":{"content":[{"type":"text","text":"a"},{"type":"text","text":"b."}]}}]})")});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  auto reply = client.complete(kMessages, 1, run.engine);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->content, "ab.");
}

TEST(ChatClient, ALoneSurrogateEscapeIsNamedWhereItIs) {
  // The parser stops after the escape that follows `\ud800`; the message points at `\ud800` itself.
  const std::string body = R"({"choices":[{"message":{"content":"turn \ud800 left \ud83d\ude97 \u0041"}}]})";
  const std::size_t at = body.find("\\ud800");
  for (const std::string& text :
       {body, std::string(R"({"choices":[{"message":{"content":"\ud83d\ude97 \udc00"}}]})")}) {
    TestServer server({testing::reply(200, text)});
    Harness run;
    CurlTransport transport;
    ChatClient client(run.options(server.url()), transport);
    EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
    std::string message = run.only(DiagId::LlmBadResponse);
    EXPECT_THAT(message, HasSubstr("unpaired UTF-16 surrogate"));
    if (text == body) {
      EXPECT_THAT(message, HasSubstr("'\\ud800' at byte " + std::to_string(at + 1)));
    } else {
      EXPECT_THAT(message, HasSubstr("'\\udc00' at byte " + std::to_string(text.find("\\udc00") + 1)));
    }
    EXPECT_THAT(message, Not(HasSubstr("not JSON at byte")));
  }
}

TEST(ChatClient, InvalidUtf8InTheBodyIsRefused) {
  TestServer server(
      {testing::reply(200, R"({"choices":[{"message":{"content":"turn )" + std::string("\xff\xfe") + R"( left"}}]})")});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmBadResponse), HasSubstr("not valid UTF-8"));
}

TEST(ChatClient, JsonNested100000DeepIsRefusedBeforeParsing) {
  std::string deep = std::string(100000, '[') + std::string(100000, ']');
  TestServer server({testing::reply(200, deep)});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmBadResponse), HasSubstr("nested deeper than 64 levels"));
}

TEST(ChatClient, A50MegabyteBodyStopsAtTheCap) {
  TestServer server({[](Connection& c, const ReceivedRequest&) {
    std::string chunk(1 << 20, 'a');
    if (!c.send("HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: 52428800\r\n\r\n")) return;
    for (int i = 0; i < 50 && c.send(chunk); ++i) {
    }
  }});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  EXPECT_THAT(run.only(DiagId::LlmReplyTooLarge), HasSubstr("sent more than 4 MiB"));
}

TEST(ChatClient, AnEndlessChunkedBodyStopsAtTheCap) {
  TestServer server({[](Connection& c, const ReceivedRequest&) {
    if (!c.send("HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n")) return;
    std::string chunk = "10000\r\n" + std::string(0x10000, ' ') + "\r\n";
    // Endless from the client's side: it only ends when the client hangs up (or after 1 GiB).
    for (int i = 0; i < 16384 && c.send(chunk); ++i) {
    }
  }});
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options(server.url()), transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  run.only(DiagId::LlmReplyTooLarge);
}

TEST(ChatClient, AUrlThatIsNotHttpIsRefusedBeforeAnyRequest) {
  for (std::string url : {"ftp://127.0.0.1/v1", "file:///etc/passwd", "127.0.0.1:8080/v1", "http:///v1", "gopher://x",
                          "http://exa mple/v1", ""}) {
    Harness run;
    CurlTransport transport;
    ChatClient client(run.options(url), transport);
    EXPECT_FALSE(client.complete(kMessages, 1, run.engine)) << url;
    run.only(DiagId::LlmBadUrl);
  }
}

TEST(ChatClient, AKeyThatWouldAddAHeaderIsNeverSent) {
  TestServer server({testing::reply(200, testing::completion("x."))});
  Harness run;
  CurlTransport transport;
  ClientOptions options = run.options(server.url());
  options.api_key = "sk-a\r\nX-Injected: 1";
  ChatClient client(options, transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  auto d = run.diagnostics();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_THAT(d[0].message, HasSubstr("the API key holds a space or a control character, so it was not sent"));
  EXPECT_THAT(d[0].message, Not(HasSubstr("X-Injected")));
  EXPECT_EQ(server.connections(), 0u);
}

// Points libcurl's proxy at the local test server for one test, so that a request meant for a host
// elsewhere would arrive there instead of leaving the machine: a test of "nothing was sent" that
// can fail, with no traffic to any address but 127.0.0.1.
class ProxyToLocalServer {
 public:
  explicit ProxyToLocalServer(const TestServer& server) {
    for (const char* name : kNames) {
      const char* old = std::getenv(name);
      saved_.emplace_back(name, old ? std::optional<std::string>(old) : std::nullopt);
    }
    const std::string proxy = "http://127.0.0.1:" + std::to_string(server.port());
    ::setenv("http_proxy", proxy.c_str(), 1);
    ::setenv("HTTP_PROXY", proxy.c_str(), 1);
    ::unsetenv("no_proxy");
    ::unsetenv("NO_PROXY");
  }
  ~ProxyToLocalServer() {
    for (const auto& [name, value] : saved_)
      if (value)
        ::setenv(name, value->c_str(), 1);
      else
        ::unsetenv(name);
  }
  ProxyToLocalServer(const ProxyToLocalServer&) = delete;
  ProxyToLocalServer& operator=(const ProxyToLocalServer&) = delete;

 private:
  static constexpr const char* kNames[] = {"http_proxy", "HTTP_PROXY", "no_proxy", "NO_PROXY"};
  std::vector<std::pair<const char*, std::optional<std::string>>> saved_;
};

// Hosts that are not loopback; .invalid never resolves (RFC 6761), 192.0.2.0/24 is TEST-NET-1.
const char* const kRemoteHttpUrls[] = {"http://models.example.invalid/v1", "http://192.0.2.1:8080/v1",
                                       "HTTP://[2001:db8::1]/v1", "http://127.0.0.1.example.invalid/v1",
                                       "http://127.1/v1"};

TEST(ChatClient, AKeyOverPlainHttpToAnotherHostIsRefusedBeforeAnyConnection) {
  TestServer server({testing::reply(200, testing::completion("x."))});
  ProxyToLocalServer proxy(server);
  for (const char* url : kRemoteHttpUrls) {
    Harness run;
    CurlTransport transport;
    ChatClient client(run.options(url), transport);
    EXPECT_FALSE(client.complete(kMessages, 1, run.engine)) << url;
    std::string message = run.only(DiagId::LlmPlaintextKey);
    EXPECT_THAT(message, HasSubstr("not a loopback address")) << url;
    EXPECT_THAT(message, HasSubstr("nothing was sent")) << url;
    EXPECT_TRUE(client.lastAttempts().empty()) << url;
  }
  EXPECT_EQ(server.connections(), 0u);
}

TEST(Http, TheTransportItselfRefusesAKeyInClear) {
  // Also when a caller skips the client's check: the header is never built.
  TestServer server({testing::reply(200, testing::completion("x."))});
  ProxyToLocalServer proxy(server);
  HttpRequest request;
  request.url = "http://models.example.invalid/v1/chat/completions";
  request.body = "{}";
  request.bearer = kKey;
  HttpResponse response = CurlTransport().post(request);
  EXPECT_EQ(response.error, TransportError::KeyInClear);
  EXPECT_THAT(response.detail, HasSubstr("'models.example.invalid' is not a loopback address"));
  EXPECT_THAT(response.detail, Not(HasSubstr(kKey)));
  EXPECT_EQ(server.connections(), 0u);
  EXPECT_EQ(transportErrorName(TransportError::KeyInClear), "key-in-clear");
}

TEST(ChatClient, WithTheFlagOrWithoutAKeyAPlainHttpRequestIsSent) {
  // The request reaches the test server as the proxy; it never leaves the machine.
  for (bool with_key : {true, false}) {
    TestServer server({testing::reply(200, testing::completion("```\n:- not cross_left(1).\n```"))});
    ProxyToLocalServer proxy(server);
    Harness run;
    CurlTransport transport;
    ClientOptions options = run.options("http://models.example.invalid/v1");
    if (with_key)
      options.allow_plaintext_key = true;
    else
      options.api_key.clear();
    ChatClient client(options, transport);
    EXPECT_TRUE(client.complete(kMessages, 1, run.engine)) << with_key;
    std::vector<ReceivedRequest> requests = server.requests();
    ASSERT_EQ(requests.size(), 1u);
    EXPECT_THAT(requests[0].head, HasSubstr("POST http://models.example.invalid/v1/chat/completions"));
    EXPECT_EQ(requests[0].hasHeader(std::string("Authorization: Bearer ") + kKey), with_key);
    EXPECT_TRUE(run.diagnostics().empty());
  }
}

TEST(ChatClient, AKeyGoesOverPlainHttpToEveryLoopbackSpelling) {
  TestServer server({testing::reply(200, testing::completion("x.")), testing::reply(200, testing::completion("x.")),
                     testing::reply(200, testing::completion("x."))});
  const std::string port = std::to_string(server.port());
  for (std::string host : {"127.0.0.1", "localhost", "LocalHost"}) {
    Harness run;
    CurlTransport transport;
    ChatClient client(run.options("http://" + host + ":" + port + "/v1"), transport);
    EXPECT_TRUE(client.complete(kMessages, 1, run.engine)) << host;
    EXPECT_TRUE(run.diagnostics().empty()) << host;
  }
  EXPECT_EQ(server.connections(), 3u);
}

TEST(Http, WhereAKeyMayGoInClear) {
  for (const char* url :
       {"http://127.0.0.1:8080/v1", "http://127.255.3.4/v1", "http://[::1]:8080/v1", "http://[0:0:0:0:0:0:0:1]/v1",
        "http://[::ffff:127.0.0.1]/v1", "http://localhost:11434/v1", "http://LOCALHOST/v1",
        "http://user:pw@localhost/v1", "https://models.example.invalid/v1", "HTTPS://192.0.2.1/v1"})
    EXPECT_EQ(plaintextKeyProblem(url), "") << url;
  for (const char* url : {"http://models.example.invalid/v1", "http://128.0.0.1/v1", "http://126.0.0.1/v1",
                          "http://127.1/v1", "http://0177.0.0.1/v1", "http://0x7f.0.0.1/v1", "http://2130706433/v1",
                          "http://127.0.0.1./v1", "http://localhost./v1", "http://localhost.example.invalid/v1",
                          "http://[::1%25lo]/v1", "http://[::2]/v1", "http://[::ffff:10.0.0.1]/v1", "http://0.0.0.0/v1",
                          "http://localhost@192.0.2.1/v1", "http://127.0.0.1@192.0.2.1/v1", "http://%6cocalhost/v1"})
    EXPECT_THAT(plaintextKeyProblem(url), HasSubstr("is not a loopback address")) << url;
}

TEST(ChatClient, CredentialsInTheUrlAreNeverShown) {
  Harness run;
  CurlTransport transport;
  ChatClient client(run.options("http://user:hunter2@127.0.0.1:" + std::to_string(testing::closedPort()) + "/v1"),
                    transport);
  EXPECT_FALSE(client.complete(kMessages, 1, run.engine));
  std::string message = run.only(DiagId::LlmConnectionFailed);
  EXPECT_THAT(message, Not(HasSubstr("hunter2")));
  EXPECT_THAT(message, HasSubstr("[credentials]@127.0.0.1"));
}

TEST(ChatClient, BackoffIsExponentialCappedAndJittered) {
  Harness run;
  CurlTransport transport;
  ClientOptions options = run.options("http://127.0.0.1:1/v1");
  double r = 0;
  options.random = [&r] { return r; };
  ChatClient client(options, transport);
  r = 0;
  EXPECT_DOUBLE_EQ(client.backoffSeconds(1, std::nullopt), 0.5);
  EXPECT_DOUBLE_EQ(client.backoffSeconds(3, std::nullopt), 2);
  r = 0.999;
  EXPECT_LT(client.backoffSeconds(3, std::nullopt), 4);
  EXPECT_LE(client.backoffSeconds(20, std::nullopt), 30);  // the cap
  EXPECT_DOUBLE_EQ(client.backoffSeconds(1, 12.0), 12);    // Retry-After wins when longer
}

TEST(Http, RetryAfterAsSecondsOrDate) {
  EXPECT_EQ(parseRetryAfter("120", 0), 120);
  EXPECT_EQ(parseRetryAfter(" 3 ", 0), 3);
  EXPECT_FALSE(parseRetryAfter("soon", 0));
  EXPECT_FALSE(parseRetryAfter("", 0));
  // Wed, 21 Oct 2015 07:28:00 GMT = 1445412480.
  EXPECT_EQ(parseRetryAfter("Wed, 21 Oct 2015 07:28:00 GMT", 1445412480 - 30), 30);
  EXPECT_EQ(parseRetryAfter("Wed, 21 Oct 2015 07:28:00 GMT", 1445412480 + 30), 0);
}

TEST(Http, UrlChecks) {
  EXPECT_EQ(checkBaseUrl("https://api.example.invalid/v1"), "");
  EXPECT_EQ(checkBaseUrl("HTTP://127.0.0.1:11434/v1"), "");
  EXPECT_THAT(checkBaseUrl("ftp://x/"), HasSubstr("'ftp' is not http or https"));
  EXPECT_EQ(checkBaseUrl("http://[::1]:8080/v1"), "");
  EXPECT_EQ(checkBaseUrl("http://[::1]/v1"), "");
  EXPECT_EQ(checkBaseUrl("http://h:/v1"), "");  // an empty port is the scheme's (RFC 3986)
  EXPECT_EQ(checkBaseUrl("http://u:p@h:65535/v1?x=1"), "");
  EXPECT_THAT(checkBaseUrl("http://[::1"), HasSubstr("no closing ']'"));
  EXPECT_THAT(checkBaseUrl("http://[::1]x/v1"), HasSubstr("':PORT' or the path"));
  EXPECT_THAT(checkBaseUrl("http://127.0.0.1:99999/v1"), HasSubstr("the port 99999 is not a number from 1 to 65535"));
  EXPECT_THAT(checkBaseUrl("http://h:0/v1"), HasSubstr("the port 0 is not"));
  EXPECT_THAT(checkBaseUrl("http://h:8x/v1"), HasSubstr("the port '8x' is not"));
  EXPECT_THAT(checkBaseUrl("http://h:99999999999999999999/v1"), HasSubstr("is not a number from 1 to 65535"));
  EXPECT_TRUE(isLoopbackUrl("http://127.0.0.1:8080/v1"));
  EXPECT_TRUE(isLoopbackUrl("http://[::1]:8080/v1"));
  EXPECT_TRUE(isLoopbackUrl("http://localhost/v1"));
  EXPECT_FALSE(isLoopbackUrl("http://127.0.0.1.example.invalid/v1"));
  EXPECT_EQ(redactUrl("https://a:b@h/v1"), "https://[credentials]@h/v1");
  EXPECT_EQ(redactUrl("https://h/v1?x=@"), "https://h/v1?x=@");
}

}  // namespace
}  // namespace humanav::llm
