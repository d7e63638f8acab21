// SARIF 2.1.0 (the OASIS Static Analysis Results Interchange Format) as a diagnostic consumer, for
// code-scanning tools and CI: `check --format sarif`, `gate --format sarif`.
//
// One run; tool.driver carries the name, the version and one rule per catalogue id (its summary and
// its doc page, relative to the checkout, in the rule's help text: no host names). Each result has
// ruleId/ruleIndex, level, message, a physical location (artifact uri relative to %SRCROOT%, the
// working directory), notes as relatedLocations and fix-its as `fixes`. Columns are counted in
// Unicode code points (run.columnKind = "unicodeCodePoints"), end columns exclusive, as the
// specification says (3.30.5-3.30.8); the text and JSON consumers count bytes.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"

namespace humanav {

struct SarifToolInfo {
  std::string name = "humanav";
  std::string version;                         // e.g. "0.1.0"
  std::string doc_root = "docs/diagnostics/";  // the page of id X is doc_root + X + ".md"
  std::string working_directory;               // %SRCROOT% (absolute; a file: URI is derived); empty: none
};

class SarifDiagnosticConsumer : public DiagnosticConsumer {
 public:
  SarifDiagnosticConsumer(std::ostream& out, SarifToolInfo tool) : out_(out), tool_(std::move(tool)) {}
  void handle(const Diagnostic& diagnostic, const SourceManager& sources) override;
  // Left out by the limits: the run's property bag holds "notShown": {"errors", "warnings", "notes"}.
  void notShown(const NotShownCounts& counts) override { not_shown_ = counts; }
  void finish(const SourceManager& sources) override;

  // The whole log as JSON (what finish() writes), for callers that embed it.
  nlohmann::ordered_json log() const;

 private:
  std::ostream& out_;
  SarifToolInfo tool_;
  std::vector<nlohmann::ordered_json> results_;
  NotShownCounts not_shown_;
};

// Percent-encodes a file name into a relative URI reference (RFC 3986: unreserved characters and
// '/' stay; everything else, including ' ', '<', '>', '%' and non-ASCII bytes, is %XX).
std::string sarifUri(std::string_view path);

}  // namespace humanav
