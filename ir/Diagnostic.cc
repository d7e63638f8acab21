#include "ir/Diagnostic.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace humanav {

std::string_view severityName(Severity severity) {
  switch (severity) {
    case Severity::Ignored: return "ignored";
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
    case Severity::Fatal: return "fatal error";
  }
  return "unknown";
}

const std::vector<DiagInfo>& allDiagnostics() {
  static const std::vector<DiagInfo> table = {
#define DIAG(Enum, Id, Sev, Summary) {DiagId::Enum, Id, Severity::Sev, Summary},
#include "ir/DiagnosticIds.def"
#undef DIAG
  };
  return table;
}

const DiagInfo& diagInfo(DiagId id) { return allDiagnostics().at(static_cast<std::size_t>(id)); }

const DiagInfo* findDiagnostic(std::string_view id) {
  for (const DiagInfo& info : allDiagnostics())
    if (info.id == id) return &info;
  return nullptr;
}

Diagnostic& Diagnostic::note(std::string text, SourceRange where) {
  notes.push_back({where, std::move(text)});
  return *this;
}

Diagnostic& Diagnostic::fix(SourceRange where, std::string replacement) {
  fixits.push_back({where, std::move(replacement)});
  return *this;
}

DiagnosticEngine::DiagnosticEngine(const SourceManager& sources, DiagnosticOptions options)
    : sources_(sources), options_(std::move(options)) {}

Diagnostic& DiagnosticEngine::report(DiagId id, SourceRange range, std::string message) {
  Diagnostic d;
  d.diag = id;
  d.severity = effectiveSeverity(id, diagInfo(id).default_severity);
  d.range = range;
  d.message = std::move(message);
  pending_.push_back(std::move(d));
  return pending_.back();
}

static bool listed(const std::vector<std::string>& list, std::string_view id) {
  return std::find(list.begin(), list.end(), id) != list.end();
}

Severity DiagnosticEngine::effectiveSeverity(DiagId id, Severity reported) const {
  std::string_view name = diagInfo(id).id;
  Severity s = reported;
  if (s == Severity::Warning || s == Severity::Note) {
    // --warn=ID wins over --no-warn=ID, so a later flag can re-enable what a config turned off.
    if (listed(options_.disable, name) && !listed(options_.enable, name)) return Severity::Ignored;
  }
  if (s == Severity::Warning && (options_.all_warnings_as_errors || listed(options_.as_error, name)))
    s = Severity::Error;
  return s;
}

bool DiagnosticEngine::suppressedInline(const Diagnostic& d) const {
  if (!d.range.valid() || d.severity >= Severity::Error) return false;
  SourceRange spelled = sources_.spelling(d.range);
  std::uint32_t line = sources_.lineOf(spelled.file, spelled.begin);
  const std::vector<std::uint32_t>& marked = markerLines(spelled.file);
  if (marked.empty()) return false;
  std::string marker = fmt::format("humanav-ignore({})", diagInfo(d.diag).id);
  for (std::uint32_t l = line > 1 ? line - 1 : line; l <= line; ++l) {
    if (!std::binary_search(marked.begin(), marked.end(), l)) continue;
    std::string_view text = sources_.lineText(spelled.file, l);
    std::size_t percent = text.find('%');
    if (percent != std::string_view::npos && text.find(marker, percent) != std::string_view::npos) return true;
  }
  return false;
}

const std::vector<std::uint32_t>& DiagnosticEngine::markerLines(FileId file) const {
  auto [it, inserted] = marker_lines_.try_emplace(file);
  if (!inserted) return it->second;
  static constexpr std::string_view kMarker = "humanav-ignore(";
  std::string_view all = sources_.text(file);
  for (std::size_t at = all.find(kMarker); at != std::string_view::npos; at = all.find(kMarker, at + 1)) {
    std::uint32_t line = sources_.lineOf(file, static_cast<std::uint32_t>(at));
    if (it->second.empty() || it->second.back() != line) it->second.push_back(line);
  }
  return it->second;
}

std::size_t DiagnosticEngine::errorCount() const {
  std::size_t n = delivered_errors_;
  for (const Diagnostic& d : pending_)
    if (d.severity >= Severity::Error) ++n;
  return n;
}

std::size_t DiagnosticEngine::warningCount() const {
  std::size_t n = delivered_warnings_;
  for (const Diagnostic& d : pending_)
    if (d.severity == Severity::Warning && !suppressedInline(d)) ++n;
  return n;
}

void DiagnosticEngine::flush() {
  // Deterministic order: by outermost file, then offset, then id; equal diagnostics once.
  std::vector<Diagnostic> ready;
  ready.reserve(pending_.size());
  for (Diagnostic& d : pending_) {
    if (d.severity == Severity::Ignored || suppressedInline(d)) continue;
    ready.push_back(std::move(d));
  }
  pending_.clear();
  auto key = [this](const Diagnostic& d) {
    SourceRange r = sources_.spelling(d.range);
    return std::make_tuple(r.file, r.begin, r.end, static_cast<int>(d.diag), d.message);
  };
  std::stable_sort(ready.begin(), ready.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
  ready.erase(std::unique(ready.begin(), ready.end(),
                          [&](const Diagnostic& a, const Diagnostic& b) { return key(a) == key(b); }),
              ready.end());
  for (const Diagnostic& d : ready) {
    const bool error = d.severity >= Severity::Error;
    if (error)
      ++delivered_errors_;
    else if (d.severity == Severity::Warning)
      ++delivered_warnings_;
    // The limits count per file, so that one flooded file does not hide the others.
    if (options_.max_errors > 0 || options_.max_warnings > 0) {
      FileTally& tally = tallies_[d.range.valid() ? sources_.spelling(d.range).file : kInvalidFile];
      std::size_t& shown = error ? tally.errors_shown : tally.warnings_shown;
      const std::size_t limit = error ? options_.max_errors : options_.max_warnings;
      if (limit > 0 && shown >= limit) {
        std::size_t NotShownCounts::*bucket = error                             ? &NotShownCounts::errors
                                              : d.severity == Severity::Warning ? &NotShownCounts::warnings
                                                                                : &NotShownCounts::notes;
        ++(tally.not_shown.*bucket);
        ++(not_shown_.*bucket);
        continue;
      }
      ++shown;
    }
    for (DiagnosticConsumer* c : consumers_) c->handle(d, sources_);
  }
}

static std::string counted(std::size_t n, std::string_view what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

void DiagnosticEngine::finish() {
  flush();
  for (const auto& [file, tally] : tallies_) {
    const NotShownCounts& left = tally.not_shown;
    if (left.total() == 0) continue;
    std::vector<std::string> parts;
    if (left.errors) parts.push_back(counted(left.errors, "more error"));
    if (left.warnings) parts.push_back(counted(left.warnings, "more warning"));
    if (left.notes) parts.push_back(counted(left.notes, "more note"));
    std::string listed;
    for (std::size_t i = 0; i < parts.size(); ++i)
      listed += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
    std::string where = file == kInvalidFile ? "without a location" : "in " + std::string(sources_.buffer(file).name);
    auto limit = [](std::size_t n, std::string_view what) {
      return n == 0 ? "all " + std::string(what) + "s" : "the first " + counted(n, what);
    };
    // Not capped itself, and not at a location: it is about the file as a whole.
    Diagnostic d;
    d.diag = DiagId::TooManyDiagnostics;
    d.severity = Severity::Note;
    d.message = fmt::format("{} {} {} not shown: {} and {} of each file are shown", listed, where,
                            left.total() == 1 ? "was" : "were", limit(options_.max_errors, "error"),
                            limit(options_.max_warnings, "warning"));
    d.note("--max-diagnostics N shows N of each, --max-diagnostics 0 all of them");
    for (DiagnosticConsumer* c : consumers_) c->handle(d, sources_);
  }
  if (not_shown_.total() > 0)
    for (DiagnosticConsumer* c : consumers_) c->notShown(not_shown_);
  for (DiagnosticConsumer* c : consumers_) c->finish(sources_);
}

// ---------------------------------------------------------------- text

static std::string locationText(const SourceManager& sources, const SourceRange& range) {
  if (!range.valid()) return "";
  PresumedLocation b = sources.presumedBegin(range);
  // Like clingo: the end column is exclusive (`1:1-11` spans columns 1 to 10).
  PresumedLocation e = sources.presumed(range.file, range.end);
  if (!b.valid()) return "";
  if (!e.valid() || (e.line == b.line && e.column <= b.column))
    return fmt::format("{}:{}:{}", b.file, b.line, b.column);
  if (e.line == b.line) return fmt::format("{}:{}:{}-{}", b.file, b.line, b.column, e.column);
  return fmt::format("{}:{}:{}-{}:{}", b.file, b.line, b.column, e.line, e.column);
}

namespace {

// One unit of displayed text: a UTF-8 character, or a byte shown escaped.
struct Unit {
  std::uint32_t bytes = 1;
  bool escaped = false;  // a control byte, a C1 control or a byte that is not valid UTF-8
};

Unit unitAt(std::string_view text, std::size_t at, bool keep_tab) {
  auto lead = static_cast<unsigned char>(text[at]);
  std::uint32_t length = utf8SequenceLength(text, at);
  if (length == 1) {
    bool control = lead < 0x20 || lead == 0x7f || lead >= 0x80;
    if (keep_tab && lead == '\t') control = false;
    return {1, control};
  }
  // U+0080..U+009F, the C1 controls (CSI, OSC, ...), encoded as C2 80..C2 9F.
  bool c1 = length == 2 && lead == 0xc2 && static_cast<unsigned char>(text[at + 1]) <= 0x9f;
  return {length, c1};
}

void appendEscaped(std::string& out, std::string_view bytes) {
  for (char c : bytes) out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
}

// The display width of `text` as printable() writes it (escapes are 4 columns per byte).
std::size_t displayWidth(std::string_view text) {
  std::size_t width = 0;
  for (std::size_t i = 0; i < text.size();) {
    Unit unit = unitAt(text, i, true);
    width += unit.escaped ? 4 * unit.bytes : 1;
    i += unit.bytes;
  }
  return width;
}

// Back to the start of a UTF-8 sequence (a window must not begin inside one).
std::size_t sequenceStart(std::string_view text, std::size_t at) {
  for (int back = 0; back < 3 && at > 0 && at < text.size() && (static_cast<unsigned char>(text[at]) & 0xc0) == 0x80;
       ++back)
    --at;
  return at;
}

}  // namespace

std::string printable(std::string_view text, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    Unit unit = unitAt(text, i, true);
    if (keep_newlines && text[i] == '\n') unit.escaped = false;
    if (unit.escaped)
      appendEscaped(out, text.substr(i, unit.bytes));
    else
      out.append(text.substr(i, unit.bytes));
    i += unit.bytes;
  }
  return out;
}

static void printSnippet(std::ostream& out, const SourceManager& sources, const SourceRange& range) {
  if (!range.valid()) return;
  SourceRange spelled = sources.spelling(range);
  std::uint32_t line = sources.lineOf(spelled.file, spelled.begin);
  std::string_view text = sources.lineText(spelled.file, line);
  std::string_view all = sources.text(spelled.file);
  // Where the shown line starts in the buffer (after a byte-order mark on line 1).
  std::uint32_t line_begin =
      text.empty() ? sources.lineStart(spelled.file, line) : static_cast<std::uint32_t>(text.data() - all.data());
  constexpr std::size_t kMaxShown = 200;  // a 50 MB line is not printed whole
  std::size_t column = spelled.begin > line_begin ? spelled.begin - line_begin : 0;
  column = std::min(column, text.size());
  std::size_t window_start = column > kMaxShown / 2 ? sequenceStart(text, column - kMaxShown / 2) : 0;
  std::size_t window_end = std::min(text.size(), window_start + kMaxShown);
  if (window_end < text.size()) window_end = sequenceStart(text, window_end);
  std::string_view shown = text.substr(window_start, window_end - window_start);
  std::string gutter = fmt::format("{:>5}", line);
  out << gutter << " | " << (window_start > 0 ? "..." : "") << printable(shown)
      << (window_end < text.size() ? "..." : "") << "\n";
  std::string caret(gutter.size(), ' ');
  caret += " | ";
  if (window_start > 0) caret += "   ";
  // The caret goes under the first character of the range: tabs stay tabs, every other character
  // (escaped ones included) is as wide as it is printed.
  for (std::size_t i = window_start; i < column;) {
    Unit unit = unitAt(text, i, true);
    if (text[i] == '\t')
      caret += '\t';
    else
      caret.append(unit.escaped ? 4 * unit.bytes : 1, ' ');
    i += unit.bytes;
  }
  caret += '^';
  std::size_t underline_end =
      std::min<std::size_t>(spelled.end > line_begin ? spelled.end - line_begin : 0, window_end);
  if (underline_end > column) {
    std::size_t first = column + unitAt(text, column, true).bytes;
    if (underline_end > first) caret.append(displayWidth(text.substr(first, underline_end - first)), '~');
  }
  out << caret << "\n";
}

void TextDiagnosticConsumer::handle(const Diagnostic& d, const SourceManager& sources) {
  std::string location = locationText(sources, d.range);
  const char* start = "";
  const char* end = "";
  if (color_) {
    start = d.severity >= Severity::Error     ? "\033[1;31m"
            : d.severity == Severity::Warning ? "\033[1;35m"
                                              : "\033[1;36m";
    end = "\033[0m";
  }
  // Everything that can hold input bytes (file names, messages quoting the input, the source line,
  // fix-its) is printed with control bytes escaped: the input never drives the terminal.
  if (!location.empty()) out_ << printable(location) << ": ";
  out_ << start << severityName(d.severity) << ":" << end << " " << printable(d.message, true) << " ["
       << diagInfo(d.diag).id << "]\n";
  printSnippet(out_, sources, d.range);
  for (const DiagNote& n : d.notes) {
    std::string where = locationText(sources, n.range);
    out_ << (where.empty() ? "" : printable(where) + ": ") << "note: " << printable(n.message, true) << "\n";
  }
  for (const FixIt& f : d.fixits) {
    if (f.range.begin == f.range.end)
      out_ << "fix-it: insert '" << printable(f.replacement) << "' at " << printable(locationText(sources, f.range))
           << "\n";
    else if (f.replacement.empty())
      out_ << "fix-it: remove '" << printable(sources.text(f.range)) << "'\n";
    else
      out_ << "fix-it: replace '" << printable(sources.text(f.range)) << "' with '" << printable(f.replacement)
           << "'\n";
  }
}

// ---------------------------------------------------------------- json

static void addRange(nlohmann::ordered_json& j, const SourceManager& sources, const SourceRange& range) {
  PresumedLocation b = sources.presumedBegin(range);
  PresumedLocation e = range.valid() ? sources.presumed(range.file, range.end) : PresumedLocation{};
  j["line"] = b.valid() ? nlohmann::ordered_json(b.line) : nlohmann::ordered_json(nullptr);
  j["column"] = b.valid() ? nlohmann::ordered_json(b.column) : nlohmann::ordered_json(nullptr);
  j["end_line"] = e.valid() ? nlohmann::ordered_json(e.line) : nlohmann::ordered_json(nullptr);
  j["end_column"] = e.valid() ? nlohmann::ordered_json(e.column) : nlohmann::ordered_json(nullptr);
}

void JsonDiagnosticConsumer::handle(const Diagnostic& d, const SourceManager& sources) {
  nlohmann::ordered_json j;
  j["id"] = diagInfo(d.diag).id;
  j["severity"] = severityName(d.severity);
  PresumedLocation b = sources.presumedBegin(d.range);
  j["file"] = b.valid() ? nlohmann::ordered_json(std::string(b.file)) : nlohmann::ordered_json(nullptr);
  addRange(j, sources, d.range);
  j["message"] = d.message;
  nlohmann::ordered_json notes = nlohmann::ordered_json::array();
  for (const DiagNote& n : d.notes) {
    nlohmann::ordered_json note;
    note["message"] = n.message;
    PresumedLocation nb = sources.presumedBegin(n.range);
    note["file"] = nb.valid() ? nlohmann::ordered_json(std::string(nb.file)) : nlohmann::ordered_json(nullptr);
    addRange(note, sources, n.range);
    notes.push_back(std::move(note));
  }
  j["notes"] = std::move(notes);
  nlohmann::ordered_json fixits = nlohmann::ordered_json::array();
  for (const FixIt& f : d.fixits) {
    nlohmann::ordered_json fix;
    addRange(fix, sources, f.range);
    fix["replacement"] = f.replacement;
    fixits.push_back(std::move(fix));
  }
  j["fixits"] = std::move(fixits);
  if (d.severity >= Severity::Error) ++errors_;
  if (d.severity == Severity::Warning) ++warnings_;
  // Input bytes that are not UTF-8 must not make the JSON writer throw: they become U+FFFD.
  items_.push_back(j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

void JsonDiagnosticConsumer::finish(const SourceManager&) {
  out_ << "{\"diagnostics\": [";
  for (std::size_t i = 0; i < items_.size(); ++i) out_ << (i ? ",\n  " : "\n  ") << items_[i];
  out_ << (items_.empty() ? "" : "\n") << "], \"errors\": " << errors_ + not_shown_.errors
       << ", \"warnings\": " << warnings_ + not_shown_.warnings;
  if (not_shown_.total() > 0)
    out_ << ", \"not_shown\": {\"errors\": " << not_shown_.errors << ", \"warnings\": " << not_shown_.warnings
         << ", \"notes\": " << not_shown_.notes << "}";
  out_ << "}\n";
  items_.clear();
  errors_ = warnings_ = 0;
  not_shown_ = {};
}

}  // namespace humanav
