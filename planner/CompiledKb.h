// The built-in handbook compiled at build time: its clingo text and source map, produced by
// planner/tools/kbc.cc (our own parser and emitter, run by the build) and embedded in the binary,
// so that a run with the built-in handbook parses only the user's constraints and scenario.
// The horizon and traffic facts are printed here directly, as the emitter prints them after parsing;
// a test proves the result byte-identical to the parse-and-emit path for every horizon.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "backend/Emitter.h"
#include "ir/Source.h"
#include "kb/KnowledgeBase.h"

namespace humanav::planner {

// One source-map entry: emitted lines [first_line, last_line] come from bytes [begin, end) of kb/handbook.dl.
struct CompiledKbLine {
  std::uint32_t first_line, last_line, begin, end;
};

struct CompiledKb {
  std::string_view clingo;  // the handbook emitted for clingo, without the horizon facts
  const CompiledKbLine* map = nullptr;
  std::size_t map_size = 0;
  std::uint64_t source_hash = 0;  // FNV-1a of the handbook bytes it was compiled from
  std::size_t source_size = 0;
};

// The built-in handbook as compiled by the build (planner/CompiledHandbook.cc in the build tree).
const CompiledKb& builtinCompiledKb();

// FNV-1a, 64 bit (what source_hash holds).
inline std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

// The horizon and traffic facts for clingo, as the emitter prints `kb::horizonFactsText(steps)` (with
// `#maxint` raised to `maxint` when that is larger) and `kb::trafficFactsText(traffic)`.
std::string horizonClingoText(int steps, std::int64_t maxint, kb::TrafficSide traffic, bool with_start = true);

// The handbook + horizon + traffic program for clingo with its source map: what Problem::load
// emits after parsing the built-in handbook, from the compiled handbook. `handbook` is the buffer
// of the built-in handbook (kb::addHandbookBuffer); the synthesised <horizon>/<traffic> buffers the
// map refers to are added to `sources`.
backend::EmitResult assembleKb(const CompiledKb& compiled, FileId handbook, int steps, std::int64_t maxint,
                               kb::TrafficSide traffic, SourceManager& sources, bool with_start = true);

}  // namespace humanav::planner
