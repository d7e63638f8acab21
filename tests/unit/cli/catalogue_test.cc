// Every diagnostic id in ir/DiagnosticIds.def has its doc page docs/diagnostics/<id>.md and at least
// one golden case under tests/golden/ that expects it (`... {{text}} [id]`), and a row in the index
// docs/diagnostics/README.md. Adding an id without them fails here, with the list of what is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "ir/Diagnostic.h"
#include "tests/unit/TestFiles.h"

namespace fs = std::filesystem;

namespace humanav {
namespace {

using test_support::readFile;

const fs::path kSource = HUMANAV_SOURCE_DIR;

// The ids that some golden case expects, from its expected-* comments.
std::set<std::string> idsExpectedByGoldenCases() {
  std::set<std::string> ids;
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "tests" / "golden")) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    if (ext != ".lp" && ext != ".dl" && ext != ".md") continue;
    if (entry.path().filename() == "README.md") continue;  // documents the syntax, is not a case
    std::istringstream in(readFile(entry.path()));
    for (std::string line; std::getline(in, line);) {
      if (line.find("expected-") == std::string::npos) continue;
      for (std::size_t close = line.find("}}"); close != std::string::npos; close = line.find("}}", close + 2)) {
        std::size_t open = line.find_first_not_of(' ', close + 2);
        if (open == std::string::npos || line[open] != '[') continue;
        std::size_t end = line.find(']', open);
        if (end != std::string::npos) ids.insert(line.substr(open + 1, end - open - 1));
      }
    }
  }
  return ids;
}

TEST(Catalogue, EveryDiagnosticHasADocPage) {
  std::string missing;
  for (const DiagInfo& info : allDiagnostics()) {
    fs::path page = kSource / "docs" / "diagnostics" / (std::string(info.id) + ".md");
    if (!fs::exists(page) || fs::file_size(page) == 0) missing += " " + page.lexically_relative(kSource).string();
  }
  EXPECT_TRUE(missing.empty()) << "diagnostic ids without a doc page:" << missing;
}

TEST(Catalogue, EveryDiagnosticIsInTheIndex) {
  std::string index = readFile(kSource / "docs" / "diagnostics" / "README.md");
  std::string missing;
  for (const DiagInfo& info : allDiagnostics())
    if (index.find("| [`" + std::string(info.id) + "`](" + std::string(info.id) + ".md) |") == std::string::npos)
      missing += " " + std::string(info.id);
  EXPECT_TRUE(missing.empty()) << "ids missing from the table in docs/diagnostics/README.md:" << missing;
}

TEST(Catalogue, EveryDiagnosticHasAGoldenCase) {
  std::set<std::string> covered = idsExpectedByGoldenCases();
  std::string missing;
  for (const DiagInfo& info : allDiagnostics())
    if (!covered.count(std::string(info.id))) missing += " " + std::string(info.id);
  EXPECT_TRUE(missing.empty()) << "diagnostic ids that no golden case under tests/golden expects "
                                  "(write e.g. `% expected-error@+1 {{...}} [id]`):"
                               << missing;
}

TEST(Catalogue, GoldenCasesNameOnlyKnownIds) {
  std::string unknown;
  for (const std::string& id : idsExpectedByGoldenCases())
    if (!findDiagnostic(id)) unknown += " " + id;
  EXPECT_TRUE(unknown.empty()) << "golden cases expect ids that ir/DiagnosticIds.def does not declare:" << unknown;
}

TEST(Catalogue, IdsAreUniqueAndWellFormed) {
  std::set<std::string> seen;
  for (const DiagInfo& info : allDiagnostics()) {
    std::string id(info.id);
    EXPECT_TRUE(seen.insert(id).second) << "duplicate id " << id;
    EXPECT_EQ(id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-"), std::string::npos) << id;
    EXPECT_FALSE(info.summary.empty()) << id;
  }
}

}  // namespace
}  // namespace humanav
