// `verify`: do the constraints mean the intended maneuver sequence under the knowledge base?
//
//   C = the plans of KB + scenario + constraints,  E = the plans of KB + scenario + the expected
//   sequence (every realisation of it over the possible junction kinds).
//   sound    : every plan in C follows the sequence
//   complete : every plan in E is in C
//   correct = sound and complete; under-constrained = complete, not sound; over-constrained =
//   sound, not complete; wrong = neither; inconsistent = C is empty.
// Both sets come from one grounding: the constraints and the expected sequence sit behind guard
// atoms switched by assumptions.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ir/Maneuver.h"
#include "planner/Plan.h"
#include "planner/Problem.h"

namespace humanav::planner {

enum class Verdict : std::uint8_t { Correct, UnderConstrained, OverConstrained, Wrong, Inconsistent };
std::string_view verdictName(Verdict verdict);  // "correct", "under-constrained", ...

struct ConflictEntry {
  std::string file;
  std::uint32_t line = 0;
  std::string text;  // the statement as written
};

struct VerifyResult {
  Verdict verdict = Verdict::Inconsistent;
  std::size_t answer_sets = 0;          // |C| (answer sets)
  std::size_t expected_plans = 0;       // |E|
  std::optional<Plan> counterexample;   // a plan in C that breaks the sequence (unsound cases)
  std::optional<Plan> missing;          // an intended plan that the constraints exclude (incomplete cases)
  std::vector<ConflictEntry> conflict;  // inconsistent: a subset-minimal set of conflicting statements
  std::string summary;                  // one sentence in plain words
};

// The clingo text that requires the expected sequence while `hv_expect` holds.
std::string expectedProgram(const ir::ManeuverSequence& expected);

std::optional<VerifyResult> verify(const Problem& problem, const ir::ManeuverSequence& expected, SourceManager& sources,
                                   DiagnosticEngine& diagnostics);

nlohmann::ordered_json verifyResultToJson(const VerifyResult& result);
std::string verifyResultToText(const VerifyResult& result);

// The file:line:text of a statement range (following LLM replies back to the reply).
ConflictEntry conflictEntry(const SourceRange& range, const SourceManager& sources);
// One spelling of a conflicting statement for every command: {"file", "line", "text"} and
// "file:line: text".
nlohmann::ordered_json conflictEntryToJson(const ConflictEntry& entry);
nlohmann::ordered_json conflictToJson(const std::vector<ConflictEntry>& entries);
std::string conflictEntryToText(const ConflictEntry& entry);

}  // namespace humanav::planner
