// libFuzzer target: any bytes as the `verify --expect` notation. Whatever parses has only landmark
// names the landmark sort admits, prints back to a notation that parses to the same steps, and
// becomes an expected-sequence program of `:- hv_expect, not p(...).` lines only.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "FactCheck.h"
#include "ir/Maneuver.h"
#include "ir/ProgramText.h"
#include "planner/Verify.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string error;
  auto sequence = humanav::ir::parseManeuverList(text, &error);
  if (!sequence) {
    humanav::fuzz::require(!error.empty());
    return 0;
  }
  for (const auto& step : sequence->steps)
    if (!step.landmark.empty()) humanav::fuzz::require(!humanav::ir::programtext::landmarkProblem(step.landmark));
  std::string printed = humanav::ir::formatManeuverSequence(*sequence);
  auto again = humanav::ir::parseManeuverList(printed);
  humanav::fuzz::require(again && humanav::ir::formatManeuverSequence(*again) == printed);
  std::string program = humanav::planner::expectedProgram(*sequence);
  std::string_view all = program;
  for (std::size_t begin = 0; begin < all.size();) {
    std::size_t end = all.find('\n', begin);
    std::string_view statement = all.substr(begin, end - begin);
    if (statement != "#external hv_expect. [free]") {
      humanav::fuzz::require(statement.starts_with(":- hv_expect, not ") && statement.ends_with(")."));
      humanav::fuzz::require(humanav::fuzz::isGroundAtom(statement.substr(18, statement.size() - 19)));
    }
    begin = end + 1;
  }
  return 0;
}
