// Assessing one LLM reply against an expected maneuver sequence, as the paper's Tables II-IV do
// (and as the repair loop does between rounds): is it syntactically valid, does it mean the
// sequence (the solver decides, as `humanav verify`), how many lines of code; and the same after
// humanav's repairs (passes/Repair.h, with the built-in knowledge base).
//
//   auto expected = ir::parseManeuverList("left,straight,right", &error);
//   llm::Assessment a = llm::assessReply(reply_text, "reply.md", *expected);
//   if (!a.repaired.semantic_correct) send(llm::feedbackJson(a.repaired));  // diagnostics + counterexample
//
// Each call owns its sources and diagnostics; nothing is printed. The solver (libclingo 5.4.1)
// runs inside the call: `humanav eval` runs assessments in child processes, not threads.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Dialect.h"
#include "ir/Maneuver.h"
#include "passes/Repair.h"
#include "planner/Verify.h"

namespace humanav::llm {

struct AssessOptions {
  // The dialect the reply is held to as written. Auto: the one its code fences name (```dlv,
  // ```clingo, ```dlv2; see claimedDialect), else the one it reads as.
  Dialect dialect = Dialect::Auto;
  // The dialect humanav's repairs write; default: the claimed one (else as read). The repairs read
  // the reply leniently (auto), so that a construct of another dialect is recognised and rewritten.
  std::optional<Dialect> target;
  int horizon = 0;  // junctions ahead; 0: the length of the expected sequence
  // Extrinsic facts (kb/Scenario.h: JSON lines or ASP facts, e.g. `{"step": 1, "junction":
  // "intersection"}`) that the expected sequence assumes; empty: none. A scenario with errors is
  // reported in both stages and nothing is verified.
  std::string scenario;
  std::size_t max_reply_bytes = std::size_t{1} << 20;  // a longer reply is refused ([limit-exceeded])
};

// One diagnostic, self-contained (no SourceManager needed to read it).
struct Finding {
  struct Fix {
    std::uint32_t line = 0, column = 0, end_line = 0, end_column = 0;  // 1-based; 0: no location
    std::string replacement;
  };
  std::string id;        // "missing-period", "undefined-predicate", ...
  std::string severity;  // "error", "warning", "note", ...
  std::string message;
  std::string file;                                                  // the reply's name
  std::uint32_t line = 0, column = 0, end_line = 0, end_column = 0;  // in the reply (0: none)
  std::string text;                                                  // the offending text as written
  std::vector<std::string> notes;
  std::vector<Fix> fixits;
};

// The reply as written, or after the repairs.
struct Stage {
  bool has_code = false;            // there was ASP code (an LLM reply without a fence has none)
  bool syntax_valid = false;        // the code parses without errors in its dialect
  Dialect dialect = Dialect::Auto;  // the dialect it was read as
  // verify's verdict is "correct": every plan of KB + constraints follows the expected sequence and
  // every realisation of the sequence is a plan. Only ever set from the solver's result.
  bool semantic_correct = false;
  std::optional<planner::VerifyResult> verify;  // when the code parsed and the problem loaded
  std::size_t lines = 0;                        // lines of code: neither blank nor only a comment
  std::string code;                             // the ASP code assessed (cut out of the reply / repaired)
  std::vector<Finding> diagnostics;             // parse, checks (with the built-in KB) and verify, sorted
  std::size_t errors = 0, warnings = 0;
};

struct Assessment {
  std::string name;                 // the reply's name
  Dialect claimed = Dialect::Auto;  // the dialect the reply was held to (options, else its fences)
  std::string expected;             // the sequence, in --expect notation
  int horizon = 0;
  Stage reply;     // as the model wrote it
  Stage repaired;  // after humanav's repairs (equal to `reply` in substance when nothing changed)
  std::vector<passes::RepairChange> changes;  // what the repairs did
};

Assessment assessReply(std::string_view reply, std::string_view name, const ir::ManeuverSequence& expected,
                       const AssessOptions& options = {});

// The dialect the reply's code fences name: every fence with an info string says "dlv", "dlv2" or
// "clingo" ("gringo", "lp" are clingo), and they agree; Auto otherwise (```asp, ```prolog, none).
Dialect claimedDialect(std::string_view reply);

// A plan the constraints allow that is not the expected one (verify's counterexample), if any.
const planner::Plan* counterexample(const Stage& stage);

// {"has_code", "syntax_valid", "dialect", "semantic_correct", "verdict", "summary", "lines",
//  "errors", "warnings", "diagnostics": [...], "counterexample", "missing", "conflict", "code"}
nlohmann::ordered_json stageToJson(const Stage& stage);
// {"name", "claimed", "expected", "horizon", "reply": stage, "repaired": stage, "changes": [...]}
nlohmann::ordered_json assessmentToJson(const Assessment& assessment);
// What the repair loop sends back to the model: {"verdict", "summary", "diagnostics": [{"id",
// "severity", "message", "line", "column", "text", "fixits"}], "counterexample": plan|null,
// "missing": plan|null, "conflict": [...]}.
nlohmann::ordered_json feedbackJson(const Stage& stage);
nlohmann::ordered_json findingToJson(const Finding& finding);

// Lines that are neither blank nor only a comment ('%' first; clingo's block comments count as
// comment lines while open).
std::size_t codeLines(std::string_view code);

}  // namespace humanav::llm
