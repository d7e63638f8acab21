#include "ir/Sarif.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace humanav {

using Json = nlohmann::ordered_json;

std::string sarifUri(std::string_view path) {
  std::string out;
  for (unsigned char c : path) {
    bool unreserved = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '.' || c == '_' || c == '~' || c == '/';
    if (unreserved)
      out += static_cast<char>(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

namespace {

std::string_view levelOf(Severity severity) {
  switch (severity) {
    case Severity::Error:
    case Severity::Fatal: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
    case Severity::Ignored: return "none";
  }
  return "none";
}

// Line and code-point column (both 1-based) of an offset, in the outermost buffer.
struct Position {
  FileId file = kInvalidFile;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

Position positionOf(const SourceManager& sources, FileId file, std::uint32_t offset) {
  SourceRange outer = sources.spelling(SourceRange{file, offset, offset});
  if (!outer.valid()) return {};
  std::string_view text = sources.text(outer.file);
  std::uint32_t at = std::min<std::uint32_t>(outer.begin, static_cast<std::uint32_t>(text.size()));
  std::uint32_t line = sources.lineOf(outer.file, at);
  std::uint32_t start = sources.lineStart(outer.file, line);
  std::uint32_t column = 1;
  for (std::uint32_t i = start; i < at && i < text.size(); ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;  // not a UTF-8 continuation byte
  return {outer.file, line, column};
}

Json artifactLocation(const SourceManager& sources, FileId outer_file) {
  std::string_view name = sources.buffer(outer_file).name;
  Json location;
  if (!name.empty() && name.front() == '/') {
    location["uri"] = "file://" + sarifUri(name);
  } else {
    location["uri"] = sarifUri(name);
    location["uriBaseId"] = "%SRCROOT%";
  }
  return location;
}

Json region(const Position& begin, const Position& end) {
  Json r;
  r["startLine"] = begin.line;
  r["startColumn"] = begin.column;
  if (end.line != 0 && (end.line > begin.line || (end.line == begin.line && end.column >= begin.column))) {
    r["endLine"] = end.line;
    r["endColumn"] = end.column;  // exclusive: the column after the last character
  } else {
    r["endLine"] = begin.line;
    r["endColumn"] = begin.column;
  }
  return r;
}

// A physical location, or nothing for a diagnostic without a (resolvable) place.
std::optional<Json> physicalLocation(const SourceManager& sources, const SourceRange& range) {
  if (!range.valid()) return std::nullopt;
  Position begin = positionOf(sources, range.file, range.begin);
  Position end = positionOf(sources, range.file, range.end);
  if (begin.line == 0) return std::nullopt;
  Json physical;
  physical["artifactLocation"] = artifactLocation(sources, begin.file);
  physical["region"] = region(begin, end);
  return physical;
}

std::size_t ruleIndex(DiagId id) { return static_cast<std::size_t>(id); }

}  // namespace

void SarifDiagnosticConsumer::handle(const Diagnostic& d, const SourceManager& sources) {
  if (d.severity == Severity::Ignored) return;
  Json result;
  result["ruleId"] = std::string(diagInfo(d.diag).id);
  result["ruleIndex"] = ruleIndex(d.diag);
  result["level"] = std::string(levelOf(d.severity));
  result["message"] = Json{{"text", d.message}};
  if (auto physical = physicalLocation(sources, d.range)) {
    Json location;
    location["physicalLocation"] = std::move(*physical);
    result["locations"] = Json::array({std::move(location)});
  }
  Json related = Json::array();
  for (std::size_t i = 0; i < d.notes.size(); ++i) {
    Json note;
    note["id"] = i;
    if (auto physical = physicalLocation(sources, d.notes[i].range)) note["physicalLocation"] = std::move(*physical);
    note["message"] = Json{{"text", d.notes[i].message}};
    related.push_back(std::move(note));
  }
  if (!related.empty()) result["relatedLocations"] = std::move(related);
  // All fix-its of a diagnostic form one fix (they are meant to be applied together).
  Json changes = Json::array();
  for (const FixIt& f : d.fixits) {
    if (!f.range.valid()) continue;
    Position begin = positionOf(sources, f.range.file, f.range.begin);
    Position end = positionOf(sources, f.range.file, f.range.end);
    if (begin.line == 0) continue;
    Json replacement;
    replacement["deletedRegion"] = region(begin, end);
    replacement["insertedContent"] = Json{{"text", f.replacement}};
    // One artifactChange per file: fix-its of one diagnostic may touch several.
    Json location = artifactLocation(sources, begin.file);
    auto same =
        std::find_if(changes.begin(), changes.end(), [&](const Json& c) { return c["artifactLocation"] == location; });
    if (same == changes.end()) {
      Json change;
      change["artifactLocation"] = location;
      change["replacements"] = Json::array({std::move(replacement)});
      changes.push_back(std::move(change));
    } else {
      (*same)["replacements"].push_back(std::move(replacement));
    }
  }
  if (!changes.empty()) {
    Json fix;
    fix["description"] = Json{{"text", d.fixits.size() == 1 ? "apply the fix-it" : "apply the fix-its"}};
    fix["artifactChanges"] = std::move(changes);
    result["fixes"] = Json::array({std::move(fix)});
  }
  results_.push_back(std::move(result));
}

Json SarifDiagnosticConsumer::log() const {
  Json rules = Json::array();
  for (const DiagInfo& info : allDiagnostics()) {
    Json rule;
    rule["id"] = std::string(info.id);
    rule["shortDescription"] = Json{{"text", std::string(info.summary)}};
    std::string page = tool_.doc_root + std::string(info.id) + ".md";
    rule["help"] = Json{{"text", fmt::format("{}. Documentation: {}", info.summary, page)},
                        {"markdown", fmt::format("{}. See [{}]({}).", info.summary, page, page)}};
    rule["defaultConfiguration"] = Json{{"level", std::string(levelOf(info.default_severity))}};
    rules.push_back(std::move(rule));
  }
  Json driver;
  driver["name"] = tool_.name;
  if (!tool_.version.empty()) driver["version"] = tool_.version;
  driver["rules"] = std::move(rules);

  Json run;
  run["tool"] = Json{{"driver", std::move(driver)}};
  if (!tool_.working_directory.empty()) {
    std::string root = tool_.working_directory;
    if (root.back() != '/') root += '/';
    run["originalUriBaseIds"] = Json{{"%SRCROOT%", Json{{"uri", "file://" + sarifUri(root)}}}};
  }
  run["columnKind"] = "unicodeCodePoints";
  run["results"] = results_;
  if (not_shown_.total() > 0)
    run["properties"] =
        Json{{"notShown",
              Json{{"errors", not_shown_.errors}, {"warnings", not_shown_.warnings}, {"notes", not_shown_.notes}}}};

  Json log;
  log["version"] = "2.1.0";
  log["runs"] = Json::array({std::move(run)});
  return log;
}

void SarifDiagnosticConsumer::finish(const SourceManager&) {
  out_ << log().dump(2) << "\n";
  results_.clear();
  not_shown_ = {};
}

}  // namespace humanav
