// Writing results: atomically (a temporary file in the same directory, then rename, so that an
// interrupted run never leaves a half file and readers see the old or the new content), and a
// unified diff for --dry-run. (The harden-input work adds an atomic-write helper to cli/ too; the
// two are to be folded into one when both are merged.)
#pragma once

#include <string>
#include <string_view>

namespace humanav::cli {

// Writes `text` to `path` through `path.XXXXXX` + fsync + rename; keeps the permissions of an
// existing file. On failure returns false and sets `error` (the temporary file is removed).
bool writeFileAtomically(const std::string& path, std::string_view text, std::string& error);

// A unified diff (`diff -u` layout, 3 lines of context) of two texts; empty when they are equal.
std::string unifiedDiff(std::string_view before, std::string_view after, const std::string& before_name,
                        const std::string& after_name);

}  // namespace humanav::cli
