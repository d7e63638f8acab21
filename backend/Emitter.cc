#include "backend/Emitter.h"

#include <algorithm>

#include "backend/EmitContext.h"

namespace humanav::backend {

void SourceMap::add(std::uint32_t first_line, std::uint32_t last_line, SourceRange origin) {
  entries_.push_back(Entry{first_line, last_line, origin});
}

SourceRange SourceMap::lookup(std::uint32_t line) const {
  // Entries are added in increasing line order by the emitter; binary search on the first line.
  auto it = std::upper_bound(entries_.begin(), entries_.end(), line,
                             [](std::uint32_t l, const Entry& e) { return l < e.first_line; });
  if (it == entries_.begin()) return {};
  --it;
  return line <= it->last_line ? it->origin : SourceRange{};
}

namespace {

using detail::Family;

// A `%` comment line, always `% text`: `%*` would open a block comment in clingo and `%@` is an
// annotation in DLV2, so the space keeps every comment a plain one.
std::string commentLine(const std::string& text) {
  std::string out = text.empty() || text[0] == ' ' ? "%" + text : "% " + text;
  std::replace(out.begin(), out.end(), '\n', ' ');
  return out;
}

}  // namespace

EmitResult emit(const ir::Program& program, const EmitOptions& options, DiagnosticEngine& diagnostics) {
  EmitResult result;
  detail::EmitContext context(program, options, diagnostics);
  std::vector<detail::Lowered> lowered;
  switch (context.family) {
    case Family::Clingo: lowered = detail::lowerForClingo(context, result); break;
    case Family::Dlv: lowered = detail::lowerForDlv(context, result); break;
    case Family::Core2: lowered = detail::lowerForCore2(context, result); break;
  }
  std::uint32_t line = 1;
  auto append = [&](const std::string& text, SourceRange origin) {
    std::uint32_t lines = 1 + static_cast<std::uint32_t>(std::count(text.begin(), text.end(), '\n'));
    result.text += text;
    result.text += '\n';
    result.map.add(line, line + lines - 1, origin);
    line += lines;
  };
  for (const detail::Lowered& l : lowered) {
    context.current = l.origin;
    bool failed_before = context.failed;
    context.failed = false;
    std::string text = detail::printStatement(l.statement, context);
    bool refused = context.failed;
    context.failed = failed_before || refused;
    if (refused) continue;  // never print what the target would read differently
    if (options.keep_comments) {
      for (const std::string& c : l.comments) append(commentLine(c), l.origin);
      // The comments of the statement's own lines stay on its (last) line, so that a
      // `% humanav-ignore(ID)` there still applies to it.
      for (const std::string& c : l.trailing_comments) text += " " + commentLine(c);
    }
    append(text, l.origin);
  }
  if (options.keep_comments)
    for (const std::string& c : program.end_comments) append(commentLine(c), {});
  result.ok = !context.failed;
  for (const auto& [original, emitted] : context.renamed_predicates)
    result.renamed_predicates.emplace_back(emitted, original);
  return result;
}

}  // namespace humanav::backend
