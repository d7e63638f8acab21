#include "llm/Ask.h"

#include <algorithm>
#include <cstdlib>

#include "kb/KnowledgeBase.h"
#include "kb/Schema.h"
#include "llm/Http.h"
#include "llm/Prompt.h"

namespace humanav::llm {

std::optional<std::string> apiKeyFromEnvironment() {
  std::string key;
  if (const char* value = std::getenv(kApiKeyVariable)) key = value;
  if (std::any_of(key.begin(), key.end(), [](unsigned char c) { return c <= 0x20 || c == 0x7F; })) return std::nullopt;
  return key;
}

namespace {

// For the test suite only (tests/llm/run_llm_tests.py sets it): a factor in (0, 1) that shortens the
// exponential backoff between retries, so that the cases of servers that always fail do not sleep
// seconds each. Anything else leaves the backoff as it is; a Retry-After is honoured either way.
double testBackoffScale() {
  const char* value = std::getenv("HUMANAV_TEST_BACKOFF_SCALE");
  if (!value || !*value) return 1;
  char* end = nullptr;
  double scale = std::strtod(value, &end);
  return *end == '\0' && scale > 0 && scale < 1 ? scale : 1;
}

}  // namespace

ClientOptions askClientOptions(const AskSettings& settings, std::string api_key, const nlohmann::json* replay_session) {
  ClientOptions options;
  options.backoff_base_seconds *= testBackoffScale();
  options.base_url = !settings.base_url.empty() ? settings.base_url
                     : replay_session && replay_session->contains("url") && (*replay_session)["url"].is_string()
                         ? (*replay_session)["url"].get<std::string>()
                         : "http://replay.invalid/v1";
  options.model = settings.model;
  if (!replay_session)
    options.api_key = std::move(api_key);
  else
    options.redact_key = std::move(api_key);  // never sent, but never shown if a recorded body echoes it
  options.connect_timeout_seconds = settings.connect_timeout_seconds;
  options.request_timeout_seconds = settings.request_timeout_seconds;
  options.allow_plaintext_key = settings.allow_plaintext_key;
  if (replay_session) {
    options.sleep = [](double) {};  // nothing to wait for
    if (replay_session->contains("key_sent") && (*replay_session)["key_sent"].is_boolean())
      options.key_sent = (*replay_session)["key_sent"].get<bool>();
  }
  return options;
}

int questionHorizon(const Question& question) {
  return std::max<int>(1, static_cast<int>(question.expected.steps.size()));
}

std::vector<ChatMessage> questionMessages(const Question& question) {
  PromptInput prompt;
  prompt.handbook = kb::handbookText();
  prompt.schema = &kb::Schema::builtin();
  prompt.target = question.target;
  prompt.instruction = question.instruction;
  prompt.horizon = questionHorizon(question);
  return initialMessages(prompt);
}

LoopOptions questionLoopOptions(const Question& question) {
  LoopOptions loop;
  loop.rounds = question.rounds;
  loop.target = question.target;
  loop.assess.horizon = questionHorizon(question);
  loop.assess.scenario = question.scenario;
  loop.assess.max_reply_bytes = question.max_reply_bytes;
  return loop;
}

std::string targetName(Dialect target) { return target == Dialect::Clingo ? "clingo" : "dlv"; }

nlohmann::ordered_json sessionFields(const std::string& version, const ClientOptions& client, const Question& question,
                                     const nlohmann::ordered_json& extra) {
  nlohmann::ordered_json fields = {{"humanav", version},
                                   {"prompt", std::string(kPromptVersion)},
                                   {"model", client.model},
                                   {"url", redactUrl(client.base_url)},
                                   {"key_sent", client.key_sent.value_or(!client.api_key.empty())},
                                   {"instruction", question.instruction},
                                   {"expected", ir::formatManeuverSequence(question.expected)},
                                   {"dialect", targetName(question.target)},
                                   {"rounds", question.rounds}};
  for (const auto& [key, value] : extra.items()) fields[key] = value;
  return fields;
}

}  // namespace humanav::llm
