#include "llm/Eval.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "ir/InputFile.h"
#include "ir/Maneuver.h"
#include "ir/Split.h"
#include "kb/Scenario.h"

namespace humanav::llm {
namespace {

using Json = nlohmann::ordered_json;

std::vector<std::string> splitTabs(std::string_view line) {
  std::vector<std::string> fields;
  for (std::string_view field : ir::split(line, '\t')) fields.emplace_back(field);
  return fields;
}

std::string trimmed(std::string_view s) {
  std::size_t b = s.find_first_not_of(" \r");
  if (b == std::string_view::npos) return {};
  std::size_t e = s.find_last_not_of(" \r");
  return std::string(s.substr(b, e - b + 1));
}

bool isSequence(const std::string& text) { return !text.empty() && ir::parseManeuverList(text).has_value(); }

bool plainId(const std::string& text) {
  return !text.empty() && text.size() <= 64 &&
         std::all_of(
             text.begin(), text.end(),
             [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; }) &&
         text != "." && text != "..";
}

// Why `text` is no id ("" when it is one): it names the reply file <id>.md.
std::string idProblem(const std::string& text) {
  if (text.empty()) return "it is empty";
  if (text.size() > 64) return "it is longer than 64 characters";
  if (text == "." || text == "..") return "'.' and '..' name directories";
  for (char c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return "it holds " +
             (c == ' '   ? std::string("a space")
              : c == '/' ? std::string("a '/'")
              : static_cast<unsigned char>(c) < 0x80 && std::isprint(static_cast<unsigned char>(c))
                  ? "'" + std::string(1, c) + "'"
                  : "the byte \\x" + std::string(1, "0123456789abcdef"[static_cast<unsigned char>(c) >> 4]) +
                        std::string(1, "0123456789abcdef"[static_cast<unsigned char>(c) & 15]));
  return "";
}

// The first error of a suite row's scenario, read as an assessment reads it (kb/Scenario.h, the
// schema's checks; no horizon: steps are checked when the row is assessed); "" when it has none.
std::string scenarioProblem(const std::string& scenario) {
  SourceManager sources;
  FileId file = sources.addBuffer("<scenario>", scenario, Origin::Scenario);
  DiagnosticEngine engine(sources);
  CollectingDiagnosticConsumer collected;
  engine.addConsumer(&collected);
  kb::loadScenario(file, sources, engine, {});
  engine.flush();
  for (const Diagnostic& d : collected.diagnostics) {
    if (d.severity < Severity::Error) continue;
    std::string where;
    if (d.range.valid()) {
      PresumedLocation b = sources.presumedBegin(d.range);
      where = " (its line " + std::to_string(b.line) + ", column " + std::to_string(b.column) + ")";
    }
    return d.message + where + " [" + std::string(diagInfo(d.diag).id) + "]";
  }
  return "";
}

// ' | ' separates the JSON lines of a scenario in one suite cell.
std::string scenarioLines(const std::string& cell) {
  std::string out;
  std::size_t at = 0;
  while (at <= cell.size()) {
    std::size_t bar = cell.find(" | ", at);
    out += trimmed(std::string_view(cell).substr(at, bar == std::string::npos ? std::string::npos : bar - at));
    out += '\n';
    if (bar == std::string::npos) break;
    at = bar + 3;
  }
  return out;
}

Json stageSummary(const Stage& s) {
  Json j;
  j["syntax_valid"] = s.syntax_valid;
  j["semantic_correct"] = s.semantic_correct;
  j["verdict"] = s.verify ? Json(std::string(planner::verdictName(s.verify->verdict))) : Json(nullptr);
  j["lines"] = s.has_code ? Json(s.lines) : Json(nullptr);
  j["errors"] = s.errors;
  j["warnings"] = s.warnings;
  std::set<std::string> ids;
  for (const auto& f : s.diagnostics)
    if (f.severity != "note") ids.insert(f.id);
  j["diagnostics"] = ids;
  return j;
}

}  // namespace

Suite parseSuite(std::string_view text) {
  Suite suite;
  std::set<std::string> ids;
  std::size_t number = 0;
  if (text.find('\0') != std::string_view::npos) {
    suite.errors.push_back({0, "the suite is binary (it holds NUL bytes), not a tab-separated text file"});
    return suite;
  }
  for (std::string_view line : ir::split(text, '\n')) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
    std::vector<std::string> fields = splitTabs(line);
    for (auto& f : fields) f = trimmed(f);
    SuiteEntry entry;
    entry.line = number;
    std::size_t first = 0;
    if ((fields.size() == 3 || fields.size() == 4) && plainId(fields[0]) &&
        (isSequence(fields[2]) || !isSequence(fields[1]))) {
      entry.id = fields[0];
      first = 1;
    } else if ((fields.size() == 4 || (fields.size() == 3 && isSequence(fields[2]) && !isSequence(fields[1]))) &&
               !plainId(fields[0])) {
      // An id first (the sequence is the third field), but not one that can name a reply file.
      suite.errors.push_back({number, "the id '" + printable(fields[0]) + "' is not valid: " + idProblem(fields[0]) +
                                          " (an id is letters, digits, '_', '-' and '.', at most 64; it names "
                                          "the reply file <id>.md)"});
      continue;
    }
    std::size_t rest = fields.size() - first;
    if (rest < 2 || rest > 3) {
      suite.errors.push_back({number,
                              "expected 'instruction<TAB>expected' with an optional id before and a scenario "
                              "after, found " +
                                  std::to_string(fields.size()) + " tab-separated field" +
                                  (fields.size() == 1 ? "" : "s")});
      continue;
    }
    entry.instruction = fields[first];
    entry.expected = fields[first + 1];
    if (rest == 3) entry.scenario = scenarioLines(fields[first + 2]);
    std::string error;
    if (entry.instruction.empty()) {
      suite.errors.push_back({number, "the instruction is empty"});
      continue;
    }
    if (!ir::parseManeuverList(entry.expected, &error)) {
      suite.errors.push_back({number, "the expected sequence '" + entry.expected + "' is not valid: " + error});
      continue;
    }
    if (!entry.scenario.empty())
      if (std::string why = scenarioProblem(entry.scenario); !why.empty()) {
        suite.errors.push_back({number, "the scenario is not valid: " + printable(why)});
        continue;
      }
    if (entry.id.empty()) entry.id = "L" + std::to_string(number);
    if (!ids.insert(entry.id).second) {
      suite.errors.push_back({number, "the id '" + entry.id + "' is used twice"});
      continue;
    }
    suite.entries.push_back(std::move(entry));
  }
  if (suite.entries.empty() && suite.errors.empty())
    suite.errors.push_back({0, "the suite is empty: it holds no instruction (only blank lines and # comments)"});
  return suite;
}

std::string_view replyStatusName(ReplyText::Status status) {
  switch (status) {
    case ReplyText::Status::Ok: return "ok";
    case ReplyText::Status::Missing: return "missing";
    case ReplyText::Status::Unreadable: return "unreadable";
    case ReplyText::Status::TooLarge: return "too-large";
    case ReplyText::Status::Ambiguous: return "ambiguous";
    case ReplyText::Status::LlmError: return "llm-error";
  }
  return "missing";
}

std::optional<RecordedReplies> RecordedReplies::open(const std::string& dir, std::size_t max_bytes,
                                                     std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::file_status status = fs::status(dir, ec);
  if (ec || !fs::exists(status)) {
    *error = "'" + dir + "' does not exist";
    return std::nullopt;
  }
  if (!fs::is_directory(status)) {
    *error = "'" + dir + "' is not a directory (--responses takes DIR/<model>/<id>.md)";
    return std::nullopt;
  }
  RecordedReplies replies;
  replies.dir_ = dir;
  replies.max_bytes_ = max_bytes;
  fs::directory_iterator it(dir, ec), end;
  if (ec) {
    *error = "cannot list '" + dir + "': " + ec.message();
    return std::nullopt;
  }
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    std::string name = it->path().filename().string();
    std::error_code kind_error;
    if (name.empty() || name[0] == '.' || !it->is_directory(kind_error)) continue;
    replies.models_.push_back(name);
  }
  if (ec) {
    *error = "cannot list '" + dir + "': " + ec.message();
    return std::nullopt;
  }
  std::sort(replies.models_.begin(), replies.models_.end());
  return replies;
}

std::string RecordedReplies::locate(const std::string& model, const SuiteEntry& entry) const {
  namespace fs = std::filesystem;
  fs::path base = fs::path(dir_) / model;
  for (std::string_view ext : kReplyExtensions) {
    fs::path candidate = base / (entry.id + std::string(ext));
    std::error_code ec;
    if (fs::exists(fs::symlink_status(candidate, ec))) return candidate.string();
  }
  return (base / (entry.id + ".md")).string();
}

ReplyText RecordedReplies::reply(const std::string& model, const SuiteEntry& entry) const {
  namespace fs = std::filesystem;
  ReplyText reply;
  fs::path base = fs::path(dir_) / model;
  std::vector<std::string> found;
  for (std::string_view ext : kReplyExtensions) {
    fs::path candidate = base / (entry.id + std::string(ext));
    std::error_code ec;
    if (fs::exists(fs::symlink_status(candidate, ec))) found.push_back(candidate.string());
  }
  reply.file = found.empty() ? (base / (entry.id + ".md")).string() : found.front();
  if (found.empty()) {
    reply.status = ReplyText::Status::Missing;
    reply.message = "no reply file " + reply.file;
    return reply;
  }
  if (found.size() > 1) {
    reply.status = ReplyText::Status::Ambiguous;
    reply.message = "more than one reply for " + entry.id + ": " + found[0] + " and " + found[1];
    return reply;
  }
  ReadResult read = readInputFile(reply.file, "the reply", max_bytes_);
  if (!read.ok()) {
    reply.status = read.status == ReadStatus::TooLarge ? ReplyText::Status::TooLarge : ReplyText::Status::Unreadable;
    reply.message = read.message;
    return reply;
  }
  reply.status = ReplyText::Status::Ok;
  reply.text = std::move(read.text);
  return reply;
}

std::string modelDirectoryName(std::string_view model) {
  if (model.empty() || model.size() > 200) return {};
  std::string out;
  if (model.front() == '.') out += '_';
  for (char c : model)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '+' ? c : '_';
  return out;
}

EvalRow ReplySource::row(const SuiteEntry& entry, const std::string& model, const AssessOptions& options) const {
  return assessRow(entry, model, reply(model, entry), options);
}

EvalRow evaluate(const SuiteEntry& entry, const std::string& model, const ReplySource& source,
                 const AssessOptions& options) {
  return source.row(entry, model, options);
}

EvalRow rowHeader(const SuiteEntry& entry, const std::string& model, std::string file) {
  EvalRow row;
  row.id = entry.id;
  row.model = model;
  row.instruction = entry.instruction;
  row.expected = entry.expected;
  row.file = std::move(file);
  return row;
}

std::optional<ir::ManeuverSequence> expectedSequence(const SuiteEntry& entry, EvalRow& row) {
  std::string error;
  auto expected = ir::parseManeuverList(entry.expected, &error);
  if (!expected) {
    row.status = "bad-suite-row";
    row.message = error;
  }
  return expected;
}

EvalRow assessRow(const SuiteEntry& entry, const std::string& model, const ReplyText& reply,
                  const AssessOptions& options) {
  EvalRow row = rowHeader(entry, model, reply.file);
  if (reply.status != ReplyText::Status::Ok) {
    row.status = std::string(replyStatusName(reply.status));
    row.message = reply.message;
    return row;
  }
  auto expected = expectedSequence(entry, row);
  if (!expected) return row;
  AssessOptions assess = options;
  assess.scenario = entry.scenario;
  row.assessment = assessReply(reply.text, reply.file, *expected, assess);
  return row;
}

nlohmann::ordered_json evalRowToJson(const EvalRow& row) {
  Json j;
  j["id"] = row.id;
  j["model"] = row.model;
  j["instruction"] = row.instruction;
  j["expected"] = row.expected;
  j["file"] = row.file;
  j["status"] = row.status;
  j["message"] = row.message.empty() ? Json(nullptr) : Json(row.message);
  j["rounds"] = row.rounds;
  j["before"] = row.assessment ? stageSummary(row.assessment->reply) : Json(nullptr);
  j["after"] = row.assessment ? stageSummary(row.assessment->repaired) : Json(nullptr);
  j["changes"] = Json::array();
  if (row.assessment)
    for (const auto& c : row.assessment->changes) j["changes"].push_back(passes::repairChangeJson(c));
  j["assessment"] = row.assessment ? assessmentToJson(*row.assessment) : Json(nullptr);
  return j;
}

}  // namespace humanav::llm
