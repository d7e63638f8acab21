// What `verify --report` and `gate --report` share: the HTML page's inputs from the session (the
// source lines of the diagnostics, the command line) and writing the page (planner/HtmlReport.h).
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ir/Source.h"

namespace humanav::cli {

// The text of line LINE of the outermost buffer named FILE (a reply, not the code cut out of it).
std::function<std::optional<std::string>(const std::string& file, int line)> sourceLines(const SourceManager& sources);
// "humanav COMMAND ARG..." with each argument quoted as a shell would need it.
std::string commandLine(const std::string& command, const std::vector<std::string>& argv);
// Writes the page atomically; false after writing "humanav COMMAND: cannot write the report ..." to `err`.
bool writeReportPage(const std::string& command, const std::string& path, const std::string& html, std::ostream& err);

}  // namespace humanav::cli
