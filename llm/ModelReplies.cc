#include "llm/ModelReplies.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "ir/Diagnostic.h"
#include "ir/Maneuver.h"
#include "llm/ChatClient.h"
#include "llm/Http.h"
#include "llm/RepairLoop.h"

namespace humanav::llm {
namespace {

using Json = nlohmann::ordered_json;

std::string sessionString(const nlohmann::json& session, const char* key) {
  return session.is_object() && session.contains(key) && session[key].is_string() ? session[key].get<std::string>()
                                                                                  : std::string();
}

// The first error the row's diagnostics hold, as "message [id]".
std::string firstError(const DiagnosticEngine& diagnostics) {
  for (const Diagnostic& d : diagnostics.pending())
    if (d.severity >= Severity::Error && d.diag != DiagId::LlmNotCorrect)
      return d.message + " [" + std::string(diagInfo(d.diag).id) + "]";
  return "the request failed";
}

}  // namespace

ModelReplies::ModelReplies(std::vector<std::string> models, ModelRepliesOptions options)
    : models_(std::move(models)), options_(std::move(options)) {
  std::sort(models_.begin(), models_.end());
}

std::optional<ModelReplies> ModelReplies::replay(const std::string& name, std::string text,
                                                 std::vector<std::string> models, ModelRepliesOptions options,
                                                 std::string* error) {
  auto replayed = std::make_shared<Replayed>();
  replayed->name = name;
  FileId file = replayed->sources.addBuffer(name, std::move(text));
  DiagnosticEngine diagnostics(replayed->sources);
  std::ostringstream messages;
  TextDiagnosticConsumer printer(messages);
  diagnostics.addConsumer(&printer);
  auto sessions = ReplayTransport::loadSessions(file, replayed->sources, diagnostics);
  std::set<std::string> recorded_models;
  if (sessions) {
    for (ReplayTransport& session : *sessions) {
      std::string model = sessionString(session.session(), "model");
      std::string id = sessionString(session.session(), "id");
      if (model.empty() || id.empty()) {
        diagnostics
            .report(DiagId::LlmTranscriptInvalid, {file, 0, 0},
                    session.session().is_null()
                        ? "the transcript has exchanges before its first session record"
                        : "a session record names no \"model\" or no instruction \"id\" (not a transcript of eval)")
            .note("eval replays what `humanav eval SUITE --llm URL --model NAME --transcript FILE` wrote");
        break;
      }
      if (replayed->rows.count({model, id})) {
        diagnostics.report(DiagId::LlmTranscriptInvalid, {file, 0, 0},
                           "the transcript records model '" + model + "', instruction " + id + " twice");
        break;
      }
      recorded_models.insert(model);
      replayed->rows.emplace(std::make_pair(model, id), std::move(session));
    }
  }
  if (!sessions || diagnostics.hasErrors()) {
    diagnostics.flush();
    *error = messages.str();
    while (!error->empty() && error->back() == '\n') error->pop_back();
    return std::nullopt;
  }
  if (models.empty()) models.assign(recorded_models.begin(), recorded_models.end());
  ModelReplies source(std::move(models), std::move(options));
  source.replayed_ = std::move(replayed);
  return source;
}

std::string ModelReplies::locate(const std::string& model, const SuiteEntry& entry) const {
  return (replayed_ ? replayed_->name : std::string("llm")) + ":" + model + "/" + entry.id;
}

ReplyText ModelReplies::reply(const std::string& model, const SuiteEntry& entry) const {
  EvalRow got = row(entry, model, AssessOptions{});
  ReplyText reply;
  reply.file = got.file;
  if (got.status == "assessed") {
    reply.status = ReplyText::Status::Ok;
    reply.text = std::move(got.reply);
  } else {
    reply.status = ReplyText::Status::LlmError;
    reply.message = got.message;
  }
  return reply;
}

EvalRow ModelReplies::row(const SuiteEntry& entry, const std::string& model, const AssessOptions& options) const {
  EvalRow row = rowHeader(entry, model, locate(model, entry));
  auto expected = expectedSequence(entry, row);
  if (!expected) return row;
  Question question;
  question.instruction = entry.instruction;
  question.expected = *expected;
  question.target = options_.target;
  question.rounds = options_.rounds;
  question.scenario = entry.scenario;
  question.max_reply_bytes = options.max_reply_bytes;

  // The row's own client: a replay of its recorded exchanges, or the network.
  SourceManager live_sources;
  const SourceManager& sources = replayed_ ? replayed_->sources : live_sources;
  DiagnosticEngine diagnostics(sources);
  CurlTransport network;
  std::optional<ReplayTransport> replay;
  if (replayed_) {
    auto found = replayed_->rows.find({model, entry.id});
    if (found == replayed_->rows.end()) {
      row.status = std::string(replyStatusName(ReplyText::Status::LlmError));
      row.message = "the transcript " + replayed_->name + " records no exchange for model '" + model +
                    "', instruction " + entry.id + " [" + std::string(diagInfo(DiagId::LlmReplayExhausted).id) + "]";
      return row;
    }
    replay = found->second;  // a copy: the row can be replayed again
    replay->reportTo(diagnostics);
  }
  AskSettings settings = options_.client;
  settings.model = model;
  ClientOptions client_options =
      askClientOptions(settings, options_.api_key, replay ? &replay->session() : nullptr);  // a replay sends none
  std::ostringstream transcript_text;
  std::optional<TranscriptWriter> transcript;
  if (options_.keep_transcript)
    transcript.emplace(transcript_text,
                       client_options.api_key.empty() ? client_options.redact_key : client_options.api_key);
  ChatClient client(client_options, replay ? static_cast<Transport&>(*replay) : network,
                    transcript ? &*transcript : nullptr);
  if (transcript) transcript->session(sessionFields(options_.version, client_options, question, {{"id", entry.id}}));

  LoopOptions loop = questionLoopOptions(question);
  loop.before_request = [this](int) {
    if (options_.on_network) options_.on_network(true);
  };
  loop.after_reply = [this](int) {
    if (options_.on_network) options_.on_network(false);
  };
  LoopResult result = runRepairLoop(client, questionMessages(question), *expected, loop, diagnostics);
  if (options_.on_network) options_.on_network(false);
  if (transcript) {
    transcript->result({{"id", entry.id},
                        {"verdict", result.verdict},
                        {"succeeded_round", result.correct ? Json(result.succeeded_round) : Json(nullptr)},
                        {"reason", result.reason.empty() ? Json(nullptr) : Json(result.reason)}});
    row.transcript = transcript_text.str();
  }
  row.rounds = static_cast<int>(result.rounds.size());
  RoundRecord* last = result.rounds.empty() ? nullptr : &result.rounds.back();
  if (!last || !last->reply || !last->assessment) {
    row.status = std::string(replyStatusName(ReplyText::Status::LlmError));
    row.message = "round " + std::to_string(row.rounds) + ": " + firstError(diagnostics);
    return row;
  }
  row.reply = std::move(*last->reply);
  row.assessment = std::move(*last->assessment);
  row.message = result.reason;
  return row;
}

}  // namespace humanav::llm
