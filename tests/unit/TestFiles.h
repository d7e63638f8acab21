// Reading the repository's test data in the unit tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace humanav::test_support {

// The whole file, bytes as they are; "" when it cannot be read.
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The names without extension of the files in `directory` that end in `extension` (".lp"),
// sorted; empty when the directory is absent.
inline std::vector<std::string> fileStems(const std::filesystem::path& directory, std::string_view extension) {
  std::vector<std::string> names;
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error))
    if (entry.path().extension() == extension) names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The rows of a tab-separated table of tests/data: (line number, fields), without blank lines and
// `#` comments; empty when the file cannot be read.
struct TsvRow {
  std::size_t line = 0;
  std::vector<std::string> fields;
  // Field i, or "" past the end of the row.
  std::string field(std::size_t i) const { return i < fields.size() ? fields[i] : std::string(); }
};
inline std::vector<TsvRow> tsvRows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<TsvRow> rows;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    TsvRow row;
    row.line = number;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, '\t');) row.fields.push_back(field);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace humanav::test_support
