#include "llm/RepairLoop.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "frontend/Parser.h"
#include "planner/Plan.h"

namespace humanav::llm {
namespace {

using Json = nlohmann::ordered_json;

// A reply longer than this is not sent back whole in the next round's conversation.
constexpr std::size_t kMaxEchoedReplyBytes = std::size_t{64} * 1024;
constexpr std::size_t kMaxFeedbackDiagnostics = 20;

// The stage whose verdict counts: the repaired one when it holds code, else the reply as written.
const Stage& finalStage(const Assessment& a) { return a.repaired.has_code ? a.repaired : a.reply; }

std::string plural(std::size_t n, const std::string& word) {
  if (n == 1) return "1 " + word;
  if (word.size() > 1 && word.back() == 'y') return std::to_string(n) + " " + word.substr(0, word.size() - 1) + "ies";
  return std::to_string(n) + " " + word + "s";
}

std::string idsOf(const Stage& stage) {
  std::set<std::string> ids;
  for (const auto& d : stage.diagnostics)
    if (d.severity == "error" || d.severity == "fatal error") ids.insert(d.id);
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : ", ") + std::string("[") + id + "]";
  return out;
}

std::string withoutNewline(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// Whether `code` parses in `dialect` (a private parse; nothing is reported).
bool parsesIn(const std::string& code, Dialect dialect) {
  SourceManager sources;
  DiagnosticEngine quiet(sources);
  FileId file = sources.addBuffer("<reply code>", code, Origin::LlmReply);
  frontend::ParseOptions options;
  options.dialect = dialect;
  options.resolve_includes = false;
  frontend::ParseSummary summary;
  frontend::parseProgram(file, sources, quiet, options, &summary);
  return summary.ok;
}

// The reply as written parses, but in another dialect than the one asked for.
bool otherDialect(const Stage& stage, Dialect target) {
  return stage.has_code && stage.syntax_valid && !parsesIn(stage.code, target);
}

// `target`: the dialect asked for; code valid only in another dialect says so.
std::string describeStage(const Stage& stage, Dialect target) {
  if (!stage.has_code) return stage.errors ? "was refused (" + idsOf(stage) + ")" : "holds no ASP code";
  if (!stage.syntax_valid)
    return "does not parse (" + plural(stage.errors, "error") + (stage.errors ? ": " + idsOf(stage) : "") + ")";
  std::string dialect;
  if (otherDialect(stage, target))
    dialect =
        " in " + std::string(dialectName(stage.dialect)) + ", but it is not valid " + std::string(dialectName(target));
  if (!stage.verify) return "could not be verified (" + plural(stage.errors, "error") + ")" + dialect;
  return "is " + std::string(planner::verdictName(stage.verify->verdict)) + dialect;
}

// The changes that repaired something (cutting the code out of the reply is not a repair).
// The repairs of an assessment: the changes that answer a diagnostic (cutting the code out of the
// reply is not one); when there is none but the repairs changed the outcome or wrote the code in
// the target dialect it was not valid in, the rewrite counts as one.
std::size_t repairsOf(const Assessment& a, Dialect target) {
  auto n = static_cast<std::size_t>(
      std::count_if(a.changes.begin(), a.changes.end(), [](const passes::RepairChange& c) { return !c.id.empty(); }));
  if (n == 0 && a.repaired.has_code &&
      (otherDialect(a.reply, target) || a.reply.syntax_valid != a.repaired.syntax_valid ||
       stageVerdict(a.reply) != stageVerdict(a.repaired)))
    n = 1;
  return n;
}

}  // namespace

std::string stageVerdict(const Stage& stage) {
  if (!stage.has_code) return "no-code";
  if (!stage.syntax_valid) return "syntax-error";
  if (!stage.verify) return "not-verified";
  return std::string(planner::verdictName(stage.verify->verdict));
}

RepairFeedback feedbackFor(const Assessment& assessment, Dialect target) {
  RepairFeedback feedback;
  const Stage& stage = finalStage(assessment);
  feedback.verdict = stageVerdict(stage);
  if (stage.verify) {
    feedback.summary = stage.verify->summary;
    if (!feedback.summary.empty() && feedback.summary.front() >= 'a' && feedback.summary.front() <= 'z')
      feedback.summary.front() = static_cast<char>(feedback.summary.front() - 'a' + 'A');
    if (!feedback.summary.empty() && feedback.summary.back() != '.') feedback.summary += '.';
  } else if (!stage.has_code)
    feedback.summary = "The reply holds no ASP code in a fenced block.";
  else if (!stage.syntax_valid)
    feedback.summary = "The code does not parse, even after humanav's repairs.";
  else
    feedback.summary = "The constraints could not be verified.";
  // The diagnostics of the reply as the model wrote it: their lines are the reply's lines.
  feedback.diagnostics = Json::array();
  for (const Finding& f : assessment.reply.diagnostics) {
    if (f.severity == "note") continue;
    if (feedback.diagnostics.size() >= kMaxFeedbackDiagnostics) break;
    Json d;
    d["id"] = f.id;
    d["severity"] = f.severity;
    d["message"] = f.message;
    d["line"] = f.line ? Json(f.line) : Json(nullptr);
    d["text"] = f.text.empty() ? Json(nullptr) : Json(f.text);
    d["fixit"] = f.fixits.empty() ? Json(nullptr) : Json(f.fixits.front().replacement);
    feedback.diagnostics.push_back(std::move(d));
  }
  if (stage.verify) {
    const planner::VerifyResult& v = *stage.verify;
    // The witness with its route length and sensor report: constraints right on the instruction's own
    // junctions may still be wrong on a longer road or after a report, and the model must see where.
    auto witness = [](const std::optional<planner::Witness>& w, const std::optional<planner::Plan>& plan) {
      return w ? withoutNewline("O" + planner::witnessText(*w).substr(1)) : withoutNewline(planner::planToText(*plan));
    };
    if (v.counterexample)
      feedback.counterexample = "A plan that your constraints allow but that does not follow the instruction:\n" +
                                witness(v.counterexample_witness, v.counterexample);
    if (v.missing)
      feedback.counterexample += std::string(feedback.counterexample.empty() ? "" : "\n\n") +
                                 "A plan that follows the instruction but that your constraints exclude:\n" +
                                 witness(v.missing_witness, v.missing);
    if (v.verdict == planner::Verdict::NotProven && feedback.counterexample.empty())
      feedback.counterexample =
          "No counterexample on the routes checked, but the verifier cannot prove the "
          "constraints for longer routes: " +
          v.scope.not_proven +
          ". Write the requirement on the junctions by their numbers, without arithmetic on "
          "them.";
    if (!v.conflict.empty() && feedback.counterexample.empty()) {
      feedback.counterexample = "No plan is left. These statements together leave none:";
      for (const auto& entry : v.conflict) feedback.counterexample += "\n" + planner::conflictEntryToText(entry);
    }
    while (!feedback.counterexample.empty() && feedback.counterexample.back() == '\n')
      feedback.counterexample.pop_back();
  }
  if (repairsOf(assessment, target) > 0 && assessment.repaired.syntax_valid)
    feedback.repaired = assessment.repaired.code;
  return feedback;
}

RoundOutcome assessRound(const std::string& reply, int round, const ir::ManeuverSequence& expected,
                         const AssessOptions& assess) {
  const Dialect target = assess.target.value_or(Dialect::Dlv);
  Assessment assessment = assessReply(reply, "reply-" + std::to_string(round) + ".md", expected, assess);
  RoundOutcome outcome;
  const Stage& stage = finalStage(assessment);
  outcome.correct = assessment.repaired.semantic_correct;
  outcome.correct_as_written = assessment.reply.semantic_correct;
  outcome.verdict = outcome.correct ? "correct" : stageVerdict(stage);
  std::size_t repairs = repairsOf(assessment, target);
  outcome.summary = "as written it " + describeStage(assessment.reply, target) + "; " +
                    (repairs == 0 ? std::string("humanav repaired nothing")
                                  : "after humanav's " + plural(repairs, "repair") + " it " +
                                        describeStage(assessment.repaired, target));
  outcome.described = describeStage(stage, target) + (stage.verify ? ": " + stage.verify->summary : "");
  if (!outcome.correct) outcome.feedback = repairMessage(feedbackFor(assessment, target), target);
  outcome.constraints = assessment.repaired.code;
  outcome.as_written = stageToJson(assessment.reply);
  outcome.repaired = stageToJson(assessment.repaired);
  for (const auto& c : assessment.changes) outcome.changes.push_back(passes::repairChangeJson(c));
  outcome.assessment = std::move(assessment);
  return outcome;
}

RoundOutcome unassessedRound(const std::string& why, Dialect target) {
  RoundOutcome outcome;
  outcome.verdict = "not-verified";
  outcome.summary = "humanav could not check it: " + why;
  outcome.described = "could not be checked (" + why + ")";
  RepairFeedback feedback;
  feedback.verdict = "not-verified";
  std::string said = why;
  if (!said.empty() && said.front() >= 'a' && said.front() <= 'z')
    said.front() = static_cast<char>(said.front() - 'a' + 'A');
  feedback.summary = said +
                     ". Your constraints could not be checked: write them without arithmetic that can overflow "
                     "or divide by -1, and without rules whose grounding grows without bound.";
  feedback.diagnostics = Json::array();
  outcome.feedback = repairMessage(feedback, target);
  return outcome;
}

Json roundOutcomeToJson(const RoundOutcome& o) {
  return {{"correct", o.correct},         {"correct_as_written", o.correct_as_written},
          {"verdict", o.verdict},         {"summary", o.summary},
          {"described", o.described},     {"feedback", o.feedback},
          {"constraints", o.constraints}, {"as_written", o.as_written},
          {"repaired", o.repaired},       {"changes", o.changes}};
}

std::optional<RoundOutcome> roundOutcomeFromJson(const Json& j) {
  if (!j.is_object()) return std::nullopt;
  for (const char* key : {"correct", "correct_as_written"})
    if (!j.contains(key) || !j[key].is_boolean()) return std::nullopt;
  for (const char* key : {"verdict", "summary", "described", "feedback", "constraints"})
    if (!j.contains(key) || !j[key].is_string()) return std::nullopt;
  if (!j.contains("as_written") || !j.contains("repaired") || !j.contains("changes") || !j["changes"].is_array())
    return std::nullopt;
  RoundOutcome o;
  o.correct = j["correct"].get<bool>();
  o.correct_as_written = j["correct_as_written"].get<bool>();
  o.verdict = j["verdict"].get<std::string>();
  o.summary = j["summary"].get<std::string>();
  o.described = j["described"].get<std::string>();
  o.feedback = j["feedback"].get<std::string>();
  o.constraints = j["constraints"].get<std::string>();
  o.as_written = j["as_written"];
  o.repaired = j["repaired"];
  o.changes = j["changes"];
  return o;
}

LoopResult runRepairLoop(ChatClient& client, std::vector<ChatMessage> messages, const ir::ManeuverSequence& expected,
                         const LoopOptions& options, DiagnosticEngine& diagnostics) {
  LoopResult result;
  AssessOptions assess = options.assess;
  assess.target = options.target;
  int rounds = std::clamp(options.rounds, 1, kMaxRounds);
  std::string expected_text = ir::formatManeuverSequence(expected);
  for (int round = 1; round <= rounds; ++round) {
    if (options.before_request) options.before_request(round);
    auto reply = client.complete(messages, round, diagnostics);
    RoundRecord record;
    record.round = round;
    record.attempts = client.lastAttempts();
    if (!reply) {
      record.verdict = "no-reply";
      record.summary = "the request failed";
      result.rounds.push_back(std::move(record));
      result.verdict = "no-reply";
      result.reason = "round " + std::to_string(round) + " got no reply from the model (the error says why)";
      return result;
    }
    if (options.after_reply) options.after_reply(round);
    record.reply = reply->content;
    RoundOutcome outcome = options.assess_round ? options.assess_round(reply->content, round, assess)
                                                : assessRound(reply->content, round, expected, assess);
    record.correct = outcome.correct;
    record.correct_as_written = outcome.correct_as_written;
    record.verdict = outcome.verdict;
    record.summary = outcome.summary;
    record.described = outcome.described;
    record.as_written = std::move(outcome.as_written);
    record.repaired = std::move(outcome.repaired);
    record.changes = std::move(outcome.changes);
    record.assessment = std::move(outcome.assessment);
    if (record.correct) {
      result.correct = true;
      result.succeeded_round = round;
      result.verdict = "correct";
      result.constraints = std::move(outcome.constraints);
      result.rounds.push_back(std::move(record));
      return result;
    }
    if (round < rounds) {
      record.feedback = outcome.feedback;
      std::string echoed = reply->content;
      if (echoed.size() > kMaxEchoedReplyBytes)
        echoed = echoed.substr(0, kMaxEchoedReplyBytes) + "\n[... the rest of this reply (" +
                 std::to_string(reply->content.size() - kMaxEchoedReplyBytes) + " bytes) was cut by humanav]";
      messages.push_back({"assistant", std::move(echoed)});
      messages.push_back({"user", record.feedback});
    }
    result.rounds.push_back(std::move(record));
  }
  const RoundRecord& last = result.rounds.back();
  result.verdict = last.verdict;
  result.reason = "after " + plural(result.rounds.size(), "round") + " the last reply " + last.described;
  diagnostics
      .report(DiagId::LlmNotCorrect, {},
              "no round of " + std::to_string(rounds) + " gave constraints that mean '" + expected_text +
                  "': " + result.reason)
      .note("--rounds N allows more rounds; --transcript FILE keeps every request and reply to read");
  return result;
}

Json roundsToJson(const LoopResult& result) {
  Json rounds = Json::array();
  for (const RoundRecord& r : result.rounds) {
    Json j;
    j["round"] = r.round;
    Json attempts = Json::array();
    for (const AttemptRecord& a : r.attempts)
      attempts.push_back({{"attempt", a.attempt},
                          {"status", a.status},
                          {"error", a.error.empty() ? Json(nullptr) : Json(a.error)},
                          {"waited_seconds", std::round(a.waited_seconds * 1000) / 1000}});
    j["attempts"] = std::move(attempts);
    j["verdict"] = r.verdict;
    j["correct"] = r.correct;
    j["correct_as_written"] = r.correct_as_written;
    j["summary"] = r.summary;
    j["reply"] = r.reply ? Json(*r.reply) : Json(nullptr);
    j["as_written"] = r.as_written;
    j["repaired"] = r.repaired;
    j["changes"] = r.changes.is_array() ? r.changes : Json::array();
    j["feedback"] = r.feedback.empty() ? Json(nullptr) : Json(r.feedback);
    rounds.push_back(std::move(j));
  }
  return rounds;
}

std::string roundToText(const RoundRecord& r) {
  std::string retries;
  if (r.attempts.size() > 1) {
    retries = " (after " + plural(r.attempts.size() - 1, "retry") + ":";
    for (std::size_t i = 0; i + 1 < r.attempts.size(); ++i)
      retries +=
          " " + (r.attempts[i].error.empty() ? "HTTP " + std::to_string(r.attempts[i].status) : r.attempts[i].error);
    retries += ")";
  }
  std::string text = "round " + std::to_string(r.round) + retries + ": ";
  if (!r.reply) return text + "no reply (the request failed)";
  text += r.summary;
  if (r.correct) text += r.correct_as_written ? " (correct as the model wrote it)" : "";
  return text;
}

}  // namespace humanav::llm
