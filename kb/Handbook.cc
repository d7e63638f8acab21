// The parts of the knowledge base that need no parser: the embedded text and the generated facts.
#include <sstream>

#include "kb/KnowledgeBase.h"

namespace humanav::kb {
namespace detail {
extern const unsigned char kHandbookBytes[];
extern const std::size_t kHandbookSize;
}  // namespace detail

std::string_view trafficSideName(TrafficSide side) { return side == TrafficSide::Left ? "left" : "right"; }

std::optional<TrafficSide> parseTrafficSide(std::string_view text) {
  if (text == "right") return TrafficSide::Right;
  if (text == "left") return TrafficSide::Left;
  return std::nullopt;
}

std::string_view handbookText() {
  return {reinterpret_cast<const char*>(detail::kHandbookBytes), detail::kHandbookSize};
}

HorizonLayout horizonLayout(int steps) {
  HorizonLayout layout;
  layout.steps = steps < 0 ? 0 : steps;
  layout.origin = 2 * static_cast<std::int64_t>(layout.steps) + 1;
  layout.maxint = 4 * static_cast<std::int64_t>(layout.steps) + 2;
  return layout;
}

std::string horizonFactsText(int steps, bool with_start) {
  HorizonLayout layout = horizonLayout(steps);
  std::ostringstream out;
  out << "% The horizon: " << layout.steps << " junctions ahead, coordinates within 0..#maxint.\n";
  if (layout.steps > 0) out << "step(1.." << layout.steps << ").\n";
  out << "#maxint = " << layout.maxint << ".\n";
  if (with_start) out << "start(" << layout.origin << "," << layout.origin << ",n).\n";
  return out.str();
}

std::string trafficFactsText(TrafficSide side) {
  return side == TrafficSide::Left ? "% Left-hand traffic.\ntraffic(left).\n" : std::string();
}

}  // namespace humanav::kb
