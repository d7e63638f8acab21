// The repair loop of `translate --llm`: ask the model, assess its reply (llm/Assess.h: extract,
// check, repair with humanav's fix engine, verify against the expected sequence with the solver),
// and while the result is not correct, send the diagnostics and the counterexample plan back, up to
// a number of rounds. The result says which round succeeded, or why none did.
//
//   round 1: system + user prompt (llm/Prompt.h)              -> reply 1 -> assess
//   round k: ... + assistant reply k-1 + user repair message  -> reply k -> assess
//
// Every verdict comes from the solver; a reply is never trusted: its code is parsed as untrusted
// input (#script and #include refused, never run) and only its repaired text is ever returned.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Maneuver.h"
#include "llm/Assess.h"
#include "llm/ChatClient.h"
#include "llm/Prompt.h"

namespace humanav::llm {

inline constexpr int kDefaultRounds = 3;
inline constexpr int kMaxRounds = 20;

// What assessing one reply gives the loop: everything the round's record and the next round need,
// in a form that crosses a process boundary (roundOutcomeToJson / roundOutcomeFromJson), so that
// the CLI can assess in a child process that a crashing or endless grounding may end.
struct RoundOutcome {
  bool correct = false;             // after humanav's repairs (the solver said "correct")
  bool correct_as_written = false;  // already before them
  std::string verdict;              // as RoundRecord::verdict
  std::string summary;              // as RoundRecord::summary
  std::string described;            // what the reply (its final stage) is, for the loop's reason
  std::string feedback;             // the repair message the next round would send
  std::string constraints;          // the repaired code (the program printed when correct)
  // stageToJson of the reply as written and repaired, and the repairs; null, null, [] when the
  // reply could not be assessed.
  nlohmann::ordered_json as_written, repaired, changes = nlohmann::ordered_json::array();
  std::optional<Assessment> assessment;  // when assessed in this process
};

// Assesses reply `reply` of round `round` in this process (`assess.target` is the dialect asked for).
RoundOutcome assessRound(const std::string& reply, int round, const ir::ManeuverSequence& expected,
                         const AssessOptions& assess);
// The outcome of a reply that humanav could not assess: `why` says what stopped the solver ("the
// solver stopped with SIGFPE ..."); the verdict is "not-verified" and the feedback tells the model.
RoundOutcome unassessedRound(const std::string& why, Dialect target);
nlohmann::ordered_json roundOutcomeToJson(const RoundOutcome& outcome);
std::optional<RoundOutcome> roundOutcomeFromJson(const nlohmann::ordered_json& j);

struct LoopOptions {
  int rounds = kDefaultRounds;
  Dialect target = Dialect::Dlv;
  AssessOptions assess;  // its target is set to `target`
  // Called before each request (the CLI lifts its time limit while the network is waited for)
  // and after each reply (the time limit for checking and solving that round starts).
  std::function<void(int round)> before_request;
  std::function<void(int round)> after_reply;
  // Assesses a reply; empty: assessRound in this process. The CLI runs it in a child process and
  // gives unassessedRound when the solver crashed or ran out of time or memory; the loop goes on.
  std::function<RoundOutcome(const std::string& reply, int round, const AssessOptions& assess)> assess_round;
};

struct RoundRecord {
  int round = 0;
  std::vector<AttemptRecord> attempts;
  std::optional<std::string> reply;      // the model's text; nullopt when the request failed
  std::optional<Assessment> assessment;  // when there was a reply assessed in this process
  // stageToJson of the reply as written and repaired, and the repairs (null, null, [] when none).
  nlohmann::ordered_json as_written, repaired, changes = nlohmann::ordered_json::array();
  std::string described;            // what the last stage of the reply is ("is wrong", "could not be verified ...")
  bool correct = false;             // after humanav's repairs (the solver said "correct")
  bool correct_as_written = false;  // already before them
  std::string verdict;              // correct, under-constrained, ..., no-code, syntax-error, not-verified, no-reply
  std::string summary;              // one sentence about this round
  std::string feedback;             // the repair message sent after this round (if any)
};

struct LoopResult {
  bool correct = false;
  int succeeded_round = 0;  // 0: none
  std::string constraints;  // the correct program (after repairs), in the target dialect
  std::string verdict;      // "correct", or the last round's verdict
  std::string reason;       // why no round succeeded (empty when one did)
  std::vector<RoundRecord> rounds;
};

// Runs the loop. Client failures (no connection, a bad key, a replay that ran out) end it and are
// reported by the client; when rounds ran out without a correct program, [llm-not-correct] says so.
LoopResult runRepairLoop(ChatClient& client, std::vector<ChatMessage> messages, const ir::ManeuverSequence& expected,
                         const LoopOptions& options, DiagnosticEngine& diagnostics);

// The feedback a round gets, built from its assessment.
RepairFeedback feedbackFor(const Assessment& assessment, Dialect target);

// The round's verdict word: "correct", verify's verdict, "no-code", "syntax-error", "not-verified".
std::string stageVerdict(const Stage& stage);

// The "rounds" array of the JSON result, and one line per round for a person.
nlohmann::ordered_json roundsToJson(const LoopResult& result);
std::string roundToText(const RoundRecord& round);

}  // namespace humanav::llm
