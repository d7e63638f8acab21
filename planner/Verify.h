// `verify`: do the constraints mean the intended maneuver sequence under the knowledge base, on
// every route and for every sensor report?
//
//   sound    : no route, sensor report and plan of KB + constraints breaks the sequence;
//   complete : no route, sensor report and realisation of the sequence violates a constraint.
//   correct = sound and complete; under-constrained = complete, not sound; over-constrained =
//   sound, not complete; wrong = neither; inconsistent = no plan at all; not-proven = no witness
//   on the routes checked, but no bound shows that longer routes add none (RouteBound.h).
// Each question is one solve of one grounding (planner/Symbolic.h): the route length and the
// reports the scenario leaves open are choices of the solver, so nothing is enumerated. Each
// answer is a witness: the plan, its route length and the report that produce it.
// verifyByEnumeration is the former check of one horizon and one scenario by enumeration of both
// plan sets, kept as the test oracle (tests/unit/planner/verify_oracle_test.cc).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ir/Maneuver.h"
#include "planner/Plan.h"
#include "planner/Problem.h"

namespace humanav::planner {

enum class Verdict : std::uint8_t { Correct, UnderConstrained, OverConstrained, Wrong, Inconsistent, NotProven };
std::string_view verdictName(Verdict verdict);  // "correct", "under-constrained", ..., "not-proven"

struct ConflictEntry {
  std::string file;
  std::uint32_t line = 0;
  std::string text;  // the statement as written
};

// What a verdict covers: the route lengths and the sensor reports.
struct VerifyScope {
  int from = 0;                                 // the shortest route (the instruction's reach, or --horizon N)
  std::optional<int> to;                        // the longest route the verdict covers; nullopt: every longer one
  int checked_to = 0;                           // the longest route the solver tried
  bool exact = false;                           // --horizon N: routes of exactly N junctions
  bool every_report = true;                     // the reports the scenario leaves open were free choices
  bool scenario = false;                        // a scenario fixed some reports
  std::vector<std::string> varied;              // the sensor inputs varied, e.g. "sensed/2", "landmark(_,gas_station)"
  std::string not_proven;                       // why longer routes are not covered (empty when they are, or exact)
  std::vector<ConflictEntry> outside_fragment;  // statements let through by --allow-outside-fragment
};

// A plan that decides a verdict, with the route and the report that produce it.
struct Witness {
  Plan plan;                            // steps 1..route length
  std::vector<std::string> report;      // the sensor facts beyond the scenario's, sorted ("sensed(1,roundabout)")
  std::vector<ConflictEntry> violated;  // missing plans: the constraints they violate
};

struct VerifyOptions {
  std::optional<int> exact_horizon;  // --horizon N
  bool vary_reports = true;          // false: only the scenario's reports (the oracle's scope)
  int max_route = 64;                // never check longer routes
};

struct VerifyResult {
  Verdict verdict = Verdict::Inconsistent;
  VerifyScope scope;
  std::size_t answer_sets = 0;                    // verifyByEnumeration only: |C| (answer sets)
  std::size_t expected_plans = 0;                 // verifyByEnumeration only: |E|
  bool enumerated = false;                        // from verifyByEnumeration (counts, no scope)
  std::optional<Plan> counterexample;             // a plan of the constraints that breaks the sequence (unsound cases)
  std::optional<Plan> missing;                    // an intended plan that the constraints exclude (incomplete cases)
  std::optional<Witness> counterexample_witness;  // the same with its report (symbolic verify)
  std::optional<Witness> missing_witness;
  bool expected_possible = true;        // some route and report in scope realises the sequence
  std::vector<ConflictEntry> conflict;  // inconsistent: a subset-minimal set of conflicting statements
  std::string summary;                  // one sentence in plain words
};

// The clingo text that requires the expected sequence while `hv_expect` holds.
std::string expectedProgram(const ir::ManeuverSequence& expected);

// `problem` is the problem of one horizon as loaded for plan (its horizon and constraints); the
// symbolic check lays it out over the route lengths of the scope itself.
std::optional<VerifyResult> verify(const Problem& problem, const ir::ManeuverSequence& expected, SourceManager& sources,
                                   DiagnosticEngine& diagnostics, const VerifyOptions& options = {});
// The enumerating check of the problem's one horizon and scenario (no free reports).
std::optional<VerifyResult> verifyByEnumeration(const Problem& problem, const ir::ManeuverSequence& expected,
                                                SourceManager& sources, DiagnosticEngine& diagnostics);

// Whether removing the constraint statements `removed` (indices into problem.constraints()) leaves
// the plans unchanged on every route and for every sensor report the scenario leaves open: no plan
// of the others violates a removed integrity constraint (one solve; a removed rule that nothing
// reads changes nothing). nullopt when no route bound covers the constraints (a removal proven on a
// few route lengths only is no proof) or the solver fails.
std::optional<bool> removalKeepsPlans(const Problem& problem, const std::vector<std::size_t>& removed,
                                      SourceManager& sources, DiagnosticEngine& diagnostics);

// "routes of 3 or more junctions and every sensor report", "routes of exactly 3 junctions (--horizon 3)", ...
std::string scopeText(const VerifyScope& scope);
nlohmann::ordered_json scopeToJson(const VerifyScope& scope);
// The verdict with its scope in one line: "correct for routes of 3 or more junctions and every sensor report".
std::string verdictLine(const VerifyResult& result);
// A witness in words for the text output and the LLM's feedback: the plan, its route length and report.
std::string witnessText(const Witness& witness);

nlohmann::ordered_json verifyResultToJson(const VerifyResult& result);
std::string verifyResultToText(const VerifyResult& result);

// The file:line:text of a statement range (following LLM replies back to the reply).
ConflictEntry conflictEntry(const SourceRange& range, const SourceManager& sources);
// The smallest set of statements that leaves no plan with the knowledge base: the constraints,
// else (KB + scenario alone has no answer set) the scenario facts. Empty when a plan exists.
std::vector<ConflictEntry> findConflict(const Problem& problem, const SourceManager& sources,
                                        DiagnosticEngine& diagnostics);
// One spelling of a conflicting statement for every command: {"file", "line", "text"} and
// "file:line: text".
nlohmann::ordered_json conflictEntryToJson(const ConflictEntry& entry);
nlohmann::ordered_json conflictToJson(const std::vector<ConflictEntry>& entries);
std::string conflictEntryToText(const ConflictEntry& entry);

}  // namespace humanav::planner
