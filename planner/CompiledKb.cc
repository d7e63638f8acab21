#include "planner/CompiledKb.h"

#include <algorithm>

#include "ir/Split.h"

namespace humanav::planner {

std::string horizonClingoText(int steps, std::int64_t maxint, kb::TrafficSide traffic, bool with_start) {
  kb::HorizonLayout layout = kb::horizonLayout(steps);
  std::string text;
  if (layout.steps > 0) text += "step(1.." + std::to_string(layout.steps) + ").\n";
  text += "#const maxint = " + std::to_string(std::max(layout.maxint, maxint)) + ".\n";
  std::string origin = std::to_string(layout.origin);
  if (with_start) text += "start(" + origin + "," + origin + ",n).\n";
  if (traffic == kb::TrafficSide::Left) text += "traffic(left).\n";
  return text;
}

namespace {

// Maps the emitted lines of the synthesised facts `dlv` (one statement per line, comments skipped)
// to their statements, as the parser's ranges do: from the first character to the final '.'.
void mapFacts(FileId file, std::string_view dlv, std::uint32_t& line, backend::SourceMap& map) {
  for (std::string_view statement : ir::split(dlv, '\n')) {
    if (statement.empty() || statement.front() == '%') continue;
    auto begin = static_cast<std::uint32_t>(statement.data() - dlv.data());
    map.add(line, line, SourceRange{file, begin, begin + static_cast<std::uint32_t>(statement.size())});
    ++line;
  }
}

}  // namespace

backend::EmitResult assembleKb(const CompiledKb& compiled, FileId handbook, int steps, std::int64_t maxint,
                               kb::TrafficSide traffic, SourceManager& sources, bool with_start) {
  backend::EmitResult result;
  result.text.reserve(compiled.clingo.size() + 96);
  result.text = compiled.clingo;
  for (std::size_t i = 0; i < compiled.map_size; ++i) {
    const CompiledKbLine& entry = compiled.map[i];
    result.map.add(entry.first_line, entry.last_line, SourceRange{handbook, entry.begin, entry.end});
  }
  auto line = static_cast<std::uint32_t>(std::count(compiled.clingo.begin(), compiled.clingo.end(), '\n')) + 1;
  FileId horizon = sources.addBuffer("<horizon>", kb::horizonFactsText(steps, with_start), Origin::Synthesised);
  mapFacts(horizon, sources.text(horizon), line, result.map);
  if (traffic == kb::TrafficSide::Left) {
    FileId side = sources.addBuffer("<traffic>", kb::trafficFactsText(traffic), Origin::Synthesised);
    mapFacts(side, sources.text(side), line, result.map);
  }
  result.text += horizonClingoText(steps, maxint, traffic, with_start);
  return result;
}

}  // namespace humanav::planner
