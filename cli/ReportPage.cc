#include "cli/ReportPage.h"

#include "cli/OutputFile.h"

namespace humanav::cli {

std::function<std::optional<std::string>(const std::string&, int)> sourceLines(const SourceManager& sources) {
  return [&sources](const std::string& file, int line) -> std::optional<std::string> {
    if (line < 1) return std::nullopt;
    for (FileId id = 1; id <= sources.size(); ++id) {
      const Buffer& buffer = sources.buffer(id);
      if (buffer.parent != kInvalidFile || buffer.name != file) continue;
      if (sources.lineOf(id, static_cast<std::uint32_t>(buffer.text.size())) < static_cast<std::uint32_t>(line))
        return std::nullopt;
      return std::string(sources.lineText(id, static_cast<std::uint32_t>(line)));
    }
    return std::nullopt;
  };
}

std::string commandLine(const std::string& command, const std::vector<std::string>& argv) {
  std::string line = "humanav " + command;
  for (const auto& arg : argv) {
    bool plain = !arg.empty() && arg.find_first_not_of(
                                     "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                     "-_./=,:@+") == std::string::npos;
    if (plain) {
      line += " " + arg;
      continue;
    }
    line += " '";
    for (char c : arg) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += "'";
  }
  return line;
}

bool writeReportPage(const std::string& command, const std::string& path, const std::string& html, std::ostream& err) {
  if (auto failed = writeFileAtomically(path, html)) {
    err << "humanav " << command << ": cannot write the report '" << path << "': " << *failed << "\n";
    return false;
  }
  return true;
}

}  // namespace humanav::cli
