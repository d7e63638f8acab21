// Diagnostics: what every stage reports through. The library never prints; consumers format.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Source.h"

namespace humanav {

enum class Severity : std::uint8_t { Ignored, Note, Warning, Error, Fatal };
std::string_view severityName(Severity severity);

enum class DiagId : std::uint16_t {
#define DIAG(Enum, Id, Sev, Summary) Enum,
#include "ir/DiagnosticIds.def"
#undef DIAG
  Count
};

struct DiagInfo {
  DiagId diag;
  std::string_view id;
  Severity default_severity;
  std::string_view summary;
};
const DiagInfo& diagInfo(DiagId id);
const std::vector<DiagInfo>& allDiagnostics();
const DiagInfo* findDiagnostic(std::string_view id);

struct FixIt {
  SourceRange range;  // what to replace; an empty range inserts
  std::string replacement;
};

struct DiagNote {
  SourceRange range;  // may be invalid for a note without a location
  std::string message;
};

struct Diagnostic {
  DiagId diag = DiagId::SyntaxError;
  Severity severity = Severity::Error;
  SourceRange range;
  std::string message;
  std::vector<DiagNote> notes;
  std::vector<FixIt> fixits;

  Diagnostic& note(std::string message, SourceRange where = {});
  Diagnostic& fix(SourceRange where, std::string replacement);
};

// How many diagnostics the per-file limits kept from the consumers (DiagnosticOptions::max_errors,
// max_warnings), over all files.
struct NotShownCounts {
  std::size_t errors = 0;
  std::size_t warnings = 0;
  std::size_t notes = 0;
  std::size_t total() const { return errors + warnings + notes; }
};

// Receives the final, sorted diagnostics.
class DiagnosticConsumer {
 public:
  virtual ~DiagnosticConsumer() = default;
  virtual void handle(const Diagnostic& diagnostic, const SourceManager& sources) = 0;
  // Once, just before finish(), when the limits left some diagnostics out (never with zeros).
  virtual void notShown(const NotShownCounts& /*counts*/) {}
  virtual void finish(const SourceManager& /*sources*/) {}
};

struct DiagnosticOptions {
  std::vector<std::string> enable;      // --warn=ID
  std::vector<std::string> disable;     // --no-warn=ID
  std::vector<std::string> as_error;    // -Werror=ID
  bool all_warnings_as_errors = false;  // -Werror
  // Per file, how many errors and how many warnings and notes reach the consumers (0: all). The
  // rest are counted (errorCount() and warningCount() include them) and finish() says how many of
  // each file were left out ([too-many-diagnostics]). The library keeps everything by default; the
  // CLI shows 20 errors and 50 warnings per file (--max-diagnostics N).
  std::size_t max_errors = 0;
  std::size_t max_warnings = 0;
};

// The CLI's defaults (clang shows 20 errors, -ferror-limit).
inline constexpr std::size_t kDefaultMaxErrorsShown = 20;
inline constexpr std::size_t kDefaultMaxWarningsShown = 50;

// Collects diagnostics, applies options and inline suppressions (`% humanav-ignore(id)` on the line
// before or the same line), and hands them, sorted by location, to the consumers on flush().
class DiagnosticEngine {
 public:
  explicit DiagnosticEngine(const SourceManager& sources, DiagnosticOptions options = {});
  Diagnostic& report(DiagId id, SourceRange range, std::string message);
  void addConsumer(DiagnosticConsumer* consumer) { consumers_.push_back(consumer); }
  void flush();  // sorts, filters, delivers to the consumers, clears; may be called repeatedly
  // flush(), then one [too-many-diagnostics] note per file whose diagnostics the limits cut, then
  // lets each consumer write its trailer (the JSON document) once.
  void finish();
  // What the limits have left out so far.
  const NotShownCounts& notShown() const { return not_shown_; }

  std::size_t errorCount() const;
  std::size_t warningCount() const;
  bool hasErrors() const { return errorCount() > 0; }
  const std::vector<Diagnostic>& pending() const { return pending_; }
  const SourceManager& sources() const { return sources_; }
  const DiagnosticOptions& options() const { return options_; }

 private:
  Severity effectiveSeverity(DiagId id, Severity reported) const;
  bool suppressedInline(const Diagnostic& diagnostic) const;
  const std::vector<std::uint32_t>& markerLines(FileId file) const;

  const SourceManager& sources_;
  DiagnosticOptions options_;
  std::vector<Diagnostic> pending_;
  std::vector<DiagnosticConsumer*> consumers_;
  std::size_t delivered_errors_ = 0;
  std::size_t delivered_warnings_ = 0;
  // Per file (the spelled file of the range; kInvalidFile for none): shown and left out so far.
  struct FileTally {
    std::size_t errors_shown = 0;
    std::size_t warnings_shown = 0;  // and notes
    NotShownCounts not_shown;
  };
  std::map<FileId, FileTally> tallies_;
  NotShownCounts not_shown_;
  // Per file, the lines that hold a `% humanav-ignore(` comment: found once by one scan, so that
  // a diagnostic does not rescan its (possibly 50 MB) line.
  mutable std::map<FileId, std::vector<std::uint32_t>> marker_lines_;
};

// `text` with what a terminal would act on escaped as \xNN: C0 controls (tab kept; line feeds kept
// when `keep_newlines`), DEL, C1 controls and bytes that are not valid UTF-8.
std::string printable(std::string_view text, bool keep_newlines = false);

// clang/clingo style: "file:line:col-col: severity: message [id]", the source line and a caret.
class TextDiagnosticConsumer : public DiagnosticConsumer {
 public:
  explicit TextDiagnosticConsumer(std::ostream& out, bool color = false) : out_(out), color_(color) {}
  void handle(const Diagnostic& diagnostic, const SourceManager& sources) override;

 private:
  std::ostream& out_;
  bool color_;
};

// The JSON document of `check --format json` (written on finish()).
class JsonDiagnosticConsumer : public DiagnosticConsumer {
 public:
  explicit JsonDiagnosticConsumer(std::ostream& out) : out_(out) {}
  void handle(const Diagnostic& diagnostic, const SourceManager& sources) override;
  void notShown(const NotShownCounts& counts) override { not_shown_ = counts; }
  // {"diagnostics": [...], "errors": E, "warnings": W} where E and W count every error and warning,
  // shown or not; with "not_shown": {"errors": e, "warnings": w, "notes": n} when the limits left
  // some out.
  void finish(const SourceManager& sources) override;

 private:
  std::ostream& out_;
  std::vector<std::string> items_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
  NotShownCounts not_shown_;
};

// Keeps everything, for tests and for callers that inspect diagnostics.
class CollectingDiagnosticConsumer : public DiagnosticConsumer {
 public:
  void handle(const Diagnostic& diagnostic, const SourceManager&) override { diagnostics.push_back(diagnostic); }
  std::vector<Diagnostic> diagnostics;
};

}  // namespace humanav
