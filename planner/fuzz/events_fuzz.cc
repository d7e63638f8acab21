// libFuzzer target: any bytes as the `drive --events -` stream, one event per line through
// ScenarioReader::feedText as the CLI feeds it, then the sensor externals the drive would declare
// for the landmarks seen. Every accepted fact is one ground atom; the externals text holds only
// `#external hv_in(...)` lines and bridge rules.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "FactCheck.h"
#include "kb/Scenario.h"
#include "planner/Drive.h"
#include "planner/Plan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  humanav::SourceManager sources;
  humanav::DiagnosticEngine diagnostics(sources);
  humanav::kb::ScenarioOptions options;
  options.horizon = 3;
  humanav::kb::ScenarioReader reader(sources, diagnostics, options);
  std::set<std::string> landmarks;
  std::uint32_t line = 0;
  for (std::size_t begin = 0; begin <= text.size() && line < 64;) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++line;
    for (const auto& fact : reader.feedText("<stdin>", line, std::string(text.substr(begin, end - begin)))) {
      std::string atom = fact.text();
      humanav::fuzz::require(humanav::fuzz::isGroundAtom(atom));
      auto split = humanav::planner::splitAtom(atom);
      if (split && split->predicate == "landmark" && split->args.size() == 2) landmarks.insert(split->args[1]);
    }
    begin = end + 1;
  }
  for (const auto& landmark : landmarks) humanav::fuzz::require(humanav::fuzz::isName(landmark));
  humanav::planner::SensorExternals externals = humanav::planner::sensorExternals(3, landmarks);
  std::string_view all = externals.text;
  for (std::size_t begin = 0; begin < all.size();) {
    std::size_t end = all.find('\n', begin);
    std::string_view statement = all.substr(begin, end - begin);
    humanav::fuzz::require(statement.starts_with("#external hv_in(") ||
                           statement.find(":- hv_in(") != std::string_view::npos);
    begin = end + 1;
  }
  diagnostics.finish();
  return 0;
}
