// Emitters: IR -> clean clingo, DLV or ASP-Core-2 text, with a source map back to the IR's ranges.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::backend {

// Maps each emitted line (1-based) to the range of the statement it came from.
class SourceMap {
 public:
  void add(std::uint32_t first_line, std::uint32_t last_line, SourceRange origin);
  // The originating range of an emitted line, or an invalid range for synthesised lines.
  SourceRange lookup(std::uint32_t line) const;
  std::size_t size() const { return entries_.size(); }

  struct Entry {
    std::uint32_t first_line, last_line;
    SourceRange origin;
  };
  // In increasing line order (what the build-time compiled handbook stores).
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

struct EmitOptions {
  Dialect target = Dialect::Clingo;  // Clingo, Dlv or Core2 (Dlv2 prints like Core2 plus DLV2 extras)
  bool keep_comments = true;         // copy `%` comments above statements
  // DLV's `-N=N` (#maxint) when the program has no `#maxint = N.`: bounds DLV arithmetic.
  std::optional<std::int64_t> maxint;
  // The program is one part of a larger one whose other part declares the bound (the planner's
  // constraints beside the handbook): `maxint` above is that bound, #int and DLV's arithmetic use
  // it, and the output does not declare it again.
  bool maxint_declared_elsewhere = false;
};

// What the target needs besides the text (e.g. DLV queries become brave/cautious reasoning).
struct EmitResult {
  std::string text;
  SourceMap map;
  bool ok = true;                        // false: something could not be expressed (diagnosed)
  bool has_query = false;                // a DLV query was translated: solve with brave/cautious
  std::vector<std::string> shown;        // predicates to show for a query, as "p/n"
  std::vector<std::string> dlv_options;  // e.g. "-filter=p" for DLV targets of #show
  bool dlv_options_for_aux = false;      // the filter only hides auxiliary predicates (no #show)
  // DLV predicate names that clingo and ASP-Core-2 cannot spell (`Strategic`, `"kevin alone"`), as
  // (emitted name, original name): answer sets can be shown under the original names.
  std::vector<std::pair<std::string, std::string>> renamed_predicates;
};

EmitResult emit(const ir::Program& program, const EmitOptions& options, DiagnosticEngine& diagnostics);

}  // namespace humanav::backend
