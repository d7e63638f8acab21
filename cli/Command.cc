#include "cli/Command.h"

#include <algorithm>

namespace humanav::cli {

namespace {
// A function-local static, so registration from other translation units' static initialisers is
// safe whatever the initialisation order.
std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}
}  // namespace

bool registerCommand(Command command) {
  auto& all = registry();
  auto at = std::lower_bound(all.begin(), all.end(), command.name,
                             [](const Command& c, const std::string& name) { return c.name < name; });
  all.insert(at, std::move(command));
  return true;
}

const std::vector<Command>& commands() { return registry(); }

const Command* findCommand(std::string_view name) {
  for (const auto& command : registry())
    if (command.name == name) return &command;
  return nullptr;
}

}  // namespace humanav::cli
