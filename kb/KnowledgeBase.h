// The intrinsic knowledge base: the handbook of driving rules (kb/handbook.dl, DLV syntax) shipped
// inside the binary, replaceable with a user file (--kb FILE), plus the facts that fix the horizon
// and the traffic side. docs/kb-interface.md names the predicates; kb/Schema.h types them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "ir/Diagnostic.h"
#include "ir/Ir.h"

namespace humanav::kb {

enum class TrafficSide : std::uint8_t { Right, Left };
std::string_view trafficSideName(TrafficSide side);                  // "right", "left"
std::optional<TrafficSide> parseTrafficSide(std::string_view text);  // exactly "right" or "left"

// The buffer name diagnostics and notes use for the embedded handbook.
inline constexpr std::string_view kHandbookName = "kb/handbook.dl";

// The embedded handbook, byte for byte as kb/handbook.dl was at build time.
std::string_view handbookText();

// Adds the handbook to `sources` as an Origin::KnowledgeBase buffer: the embedded one, or the file
// `kb_file` when it is not empty. Reports [io-error] and returns nullopt when the file is unreadable.
std::optional<FileId> addHandbookBuffer(SourceManager& sources, DiagnosticEngine& diagnostics,
                                        const std::string& kb_file = {});

// The handbook parsed as DLV (the paper's dialect; a --kb file may be in any dialect when
// `dialect` says so). nullopt when it cannot be read or has syntax errors (diagnosed).
std::optional<ir::Program> loadHandbook(SourceManager& sources, DiagnosticEngine& diagnostics,
                                        const std::string& kb_file = {}, Dialect dialect = Dialect::Dlv);
// The same for a knowledge base the caller read already (the CLI reads --kb like every input).
std::optional<ir::Program> loadHandbookBuffer(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                                              Dialect dialect = Dialect::Dlv);

// The numbers behind the horizon facts for `steps` junctions: every maneuver moves the car at most
// two blocks (a detour), so coordinates start at 2N+1 and stay in 1..4N+1 (DLV has no negative
// integers); #maxint is one above so that coord_succ covers the largest coordinate.
struct HorizonLayout {
  int steps = 0;
  std::int64_t origin = 0;  // start(origin, origin, n)
  std::int64_t maxint = 0;
};
HorizonLayout horizonLayout(int steps);

// `step(1..N).`, `#maxint = 4N+2.` and `start(2N+1,2N+1,n).` in DLV syntax. Without the start
// (with_start false, and N = 0) only the bound is left: the planner's symbolic verifier derives
// step/1 and start/3 from a route length it chooses (planner/Symbolic.h).
std::string horizonFactsText(int steps, bool with_start = true);
// The same parsed as DLV into IR (an Origin::Synthesised buffer named "<horizon>").
std::optional<ir::Program> horizonFacts(int steps, SourceManager& sources, DiagnosticEngine& diagnostics,
                                        bool with_start = true);

// `traffic(left).` for left-hand traffic; empty for right-hand traffic (the handbook's default).
std::string trafficFactsText(TrafficSide side);
std::optional<ir::Program> trafficFacts(TrafficSide side, SourceManager& sources, DiagnosticEngine& diagnostics);

// Appends the statements of `from` to `into` (feature sets merged), e.g. handbook + horizon.
void appendProgram(ir::Program& into, ir::Program from);

}  // namespace humanav::kb
