// A unified diff (`diff -u` layout) of two texts, for `fix --dry-run`.
#pragma once

#include <string>
#include <string_view>

namespace humanav::cli {

// A unified diff (`diff -u` layout, 3 lines of context) of two texts; empty when they are equal.
std::string unifiedDiff(std::string_view before, std::string_view after, const std::string& before_name,
                        const std::string& after_name);

}  // namespace humanav::cli
