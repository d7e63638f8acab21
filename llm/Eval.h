// The paper's experiment as data: a suite of instructions with their expected sequences, a source
// of replies per (instruction, model), and one evaluation row per pair (llm/Assess.h before and
// after humanav's repairs). `humanav eval` runs the rows (in child processes) and prints the table.
// The replies are recorded ones (RecordedReplies) or asked of models (llm/ModelReplies.h).
//
// Suite format (tests/data/instructions.tsv's, with an optional id in front), one row a line:
//   [id <TAB>] instruction <TAB> expected (--expect notation) [<TAB> scenario: JSON lines joined by ' | ']
// '#' starts a comment line; blank lines are skipped. A row without an id gets "L<line number>".
// The first field is an id when the row has three or four fields, the first is a word (letters,
// digits, '_', '-', '.') and either the third parses as a maneuver sequence or the second does not.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "llm/Assess.h"

namespace humanav::llm {

struct SuiteEntry {
  std::size_t line = 0;  // 1-based, in the suite file
  std::string id;        // "ID0", or "L12"
  std::string instruction;
  std::string expected;  // --expect notation, as written
  std::string scenario;  // JSON lines (the ' | ' separators turned into line breaks); may be empty
};

struct SuiteError {
  std::size_t line = 0;
  std::string message;
};

struct Suite {
  std::vector<SuiteEntry> entries;
  std::vector<SuiteError> errors;  // every broken line (an empty suite is one error, at line 0)
};

Suite parseSuite(std::string_view text);

// One reply as the source found it.
struct ReplyText {
  enum class Status : std::uint8_t { Ok, Missing, Unreadable, TooLarge, Ambiguous, LlmError };
  Status status = Status::Missing;
  std::string file;  // where it was (or was looked for)
  std::string text;
  std::string message;  // why it is not Ok
};
std::string_view replyStatusName(ReplyText::Status status);  // "ok", "missing", ..., "llm-error"

struct EvalRow;

// Where replies come from: recorded replies in a directory (RecordedReplies, below), or models asked
// through llm/'s client with the repair loop's rounds (llm/ModelReplies.h).
class ReplySource {
 public:
  virtual ~ReplySource() = default;
  virtual std::vector<std::string> models() const = 0;  // sorted
  virtual ReplyText reply(const std::string& model, const SuiteEntry& entry) const = 0;
  // Where the reply of (model, entry) is, without reading it (for messages and progress).
  virtual std::string locate(const std::string& model, const SuiteEntry& entry) const = 0;
  // The row of (model, entry). By default reply() assessed (assessRow); a source that assesses as
  // it goes (the repair loop) gives its own.
  virtual EvalRow row(const SuiteEntry& entry, const std::string& model, const AssessOptions& options) const;
};

// DIR/<model>/<id>.md (or .txt, .lp, .dl): every subdirectory of DIR is a model (hidden ones and
// files directly in DIR are ignored). A reply file that is absent is Missing; two with the same id
// are Ambiguous; a directory or an unreadable file is Unreadable; one over `max_bytes` is TooLarge.
class RecordedReplies : public ReplySource {
 public:
  // nullopt, with `error` set, when DIR does not exist, is not a directory or cannot be listed.
  static std::optional<RecordedReplies> open(const std::string& dir, std::size_t max_bytes, std::string* error);
  std::vector<std::string> models() const override { return models_; }
  ReplyText reply(const std::string& model, const SuiteEntry& entry) const override;
  std::string locate(const std::string& model, const SuiteEntry& entry) const override;

 private:
  std::string dir_;
  std::size_t max_bytes_ = 0;
  std::vector<std::string> models_;
};

// The extensions a recorded reply may have, in the order they are looked for.
inline constexpr std::string_view kReplyExtensions[] = {".md", ".txt", ".lp", ".dl"};

// A model's name as a directory name under --save-responses DIR (and so a model of --responses
// DIR): letters, digits, '.', '_', '-' and '+' are kept, every other byte becomes '_', and a name
// starting with '.' gets a '_' in front ("../../etc" -> "_.._.._etc", "meta-llama/llama-4" ->
// "meta-llama_llama-4"): never a path, never "." or "..", never hidden. Empty for an empty name
// or one longer than 200 bytes (refused).
std::string modelDirectoryName(std::string_view model);

// One row of the table: the reply of `model` for `entry`, assessed. Rows of replies that could not
// be read carry their status and no assessment. `rounds` is 0 for recorded replies; for a model
// asked through the repair loop, the rounds it ran (1: the first reply was the last).
struct EvalRow {
  std::string id, model, instruction, expected, file;
  std::string status = "assessed";  // or a ReplyText status, "crashed", "timed-out", "bad-suite-row"
  std::string message;
  int rounds = 0;
  std::optional<Assessment> assessment;
  // Not part of the row's JSON: the text that was assessed (a model's last reply, for
  // --save-responses) and the transcript lines of the row's exchanges (JSON lines; may be empty).
  std::string reply;
  std::string transcript;
};

// source.row(entry, model, options).
EvalRow evaluate(const SuiteEntry& entry, const std::string& model, const ReplySource& source,
                 const AssessOptions& options);
// A row that names (model, entry) and `file`, before anything is assessed.
EvalRow rowHeader(const SuiteEntry& entry, const std::string& model, std::string file);
// The suite row's expected sequence; nullopt when it does not parse, and `row` then says
// "bad-suite-row" with the reason.
std::optional<ir::ManeuverSequence> expectedSequence(const SuiteEntry& entry, EvalRow& row);
// The row of a reply that `source` found (or did not find): assessed when it is Ok.
EvalRow assessRow(const SuiteEntry& entry, const std::string& model, const ReplyText& reply,
                  const AssessOptions& options);

// One row as JSON (what `eval --format json` prints per row, and what eval's workers send):
// {"id", "model", "instruction", "expected", "file", "status", "message", "rounds",
//  "before": stage summary, "after": stage summary, "changes": [...], "assessment": full | null}.
// A stage summary: {"syntax_valid", "semantic_correct", "verdict", "lines", "errors", "warnings",
// "diagnostics": [ids, sorted, unique]}.
nlohmann::ordered_json evalRowToJson(const EvalRow& row);

}  // namespace humanav::llm
