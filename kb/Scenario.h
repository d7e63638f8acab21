// Scenarios: the extrinsic facts that perception reports (junction kinds, blocked roads, signs,
// landmarks), read from ASP facts (DLV or clingo syntax, through the frontend) or from JSON lines
//   {"step": 2, "junction": "roundabout"}   {"step": 1, "blocked": "straight"}
//   {"step": 3, "landmark": "gas_station"}  {"step": 2, "no_turn": "left"}
//   {"step": 1, "one_way_against": "right"} {"step": 2, "closed_exit": 3}   {"traffic": "left"}
// Every fact keeps the range of the report it came from, for --explain and diagnostics. Bad input
// is diagnosed with its line:column ([scenario-*] ids) and left out. Events can be fed one at a
// time (the `drive` command) through ScenarioReader.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"
#include "kb/Schema.h"

namespace humanav::kb {

enum class ScenarioFormat : std::uint8_t { Auto, Asp, JsonLines };

// Auto: by file name (.jsonl/.json/.ndjson = JSON lines, .lp/.dl/.asp = ASP), otherwise JSON lines
// when the first non-blank character is '{'.
ScenarioFormat detectScenarioFormat(std::string_view name, std::string_view text);

struct ScenarioOptions {
  ScenarioFormat format = ScenarioFormat::Auto;
  Dialect dialect = Dialect::Auto;  // for ASP facts (--from)
  int horizon = 0;                  // junctions ahead; 0 = unknown (steps are only checked to be >= 1)
  const Schema* schema = nullptr;   // nullptr = Schema::builtin()
};

// One extrinsic fact and where it came from.
struct ScenarioFact {
  ir::Statement statement;  // a ground fact; its range is the whole report
  SourceRange value_range;  // the reported value ("roundabout"), for carets in --explain
  std::size_t event = 0;    // 1-based index of the event (JSON line or ASP fact) it came from
  std::string atom_text;    // the fact as program text, written by ir::programtext when accepted

  const ir::Atom& atom() const;
  std::string text() const;         // e.g. "sensed(2,roundabout)", valid DLV and clingo (atom_text)
  std::optional<int> step() const;  // the junction it is about, when its first argument is a step
};

struct Scenario {
  std::vector<ScenarioFact> facts;
  bool ok = true;               // no errors were reported while reading it
  ir::Program program() const;  // the facts as IR statements
  std::string text() const;     // one "fact." per line
};

// Reads events one at a time, remembering what was reported so far so that a later report that
// contradicts an earlier one about the same junction is caught (and left out).
class ScenarioReader {
 public:
  ScenarioReader(SourceManager& sources, DiagnosticEngine& diagnostics, ScenarioOptions options = {});

  // One JSON line: bytes [begin, end) of `file`. Blank lines add nothing and are not events.
  std::vector<ScenarioFact> feedJsonLine(FileId file, std::uint32_t begin, std::uint32_t end);
  // Every line of a JSON-lines buffer.
  std::vector<ScenarioFact> feedJsonLines(FileId file);
  // Every statement of an ASP buffer, each fact one event (parsed by the frontend).
  std::vector<ScenarioFact> feedAsp(FileId file);
  // One event that arrives as text from a stream (`drive --events -`): `name` and the 1-based
  // `line` it had there are kept so that diagnostics point at name:line:column.
  std::vector<ScenarioFact> feedText(std::string name, std::uint32_t line, const std::string& text,
                                     ScenarioFormat format = ScenarioFormat::Auto);

  const std::vector<ScenarioFact>& facts() const { return facts_; }  // all accepted so far
  std::size_t events() const { return events_; }
  bool ok() const { return errors_ == 0; }

 private:
  struct KindReport {
    std::string kind;  // intersection | roundabout
    SourceRange range;
  };
  // Checks a candidate fact against the schema and what was reported before; keeps it if sound.
  bool accept(ir::Atom atom, SourceRange report, SourceRange value_range, std::vector<ScenarioFact>& out);
  bool checkArguments(const ir::Atom& atom, const ir::PredicateSignature& signature, SourceRange report);
  bool checkContradictions(const ir::Atom& atom, SourceRange report);
  void error(DiagId id, SourceRange range, std::string message);

  SourceManager& sources_;
  DiagnosticEngine& diagnostics_;
  ScenarioOptions options_;
  const Schema& schema_;
  std::vector<ScenarioFact> facts_;
  std::set<std::string> seen_;                  // texts of accepted facts (duplicates add nothing)
  std::map<std::int64_t, KindReport> kinds_;    // step -> the kind reported (or implied) first
  std::map<std::string, SourceRange> traffic_;  // traffic side -> where it was reported
  std::size_t events_ = 0;
  std::size_t errors_ = 0;
  bool in_json_ = false;  // reading a JSON line (a fix-it keeps the value's quotes)
};

// Reads a whole scenario buffer (format from options or detected).
Scenario loadScenario(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                      const ScenarioOptions& options = {});
// Reads a scenario file into an Origin::Scenario buffer; [io-error] and nullopt when unreadable.
std::optional<Scenario> loadScenarioFile(const std::string& path, SourceManager& sources, DiagnosticEngine& diagnostics,
                                         const ScenarioOptions& options = {});

}  // namespace humanav::kb
