// Conformance: DLV2's parser tests (../shared/corpora/dlv2-parser) must parse in DLV2 mode or be
// refused with a diagnostic that names the construct; gringo's examples must parse as clingo.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ParseTestSupport.h"
#include "tests/unit/TestFiles.h"

namespace humanav::frontend::testing {
namespace {

using test_support::readFile;

namespace fs = std::filesystem;

// A refusal names the construct: these ids do, a bare syntax error does not.
bool namesTheConstruct(DiagId id) {
  return id == DiagId::DialectFeature || id == DiagId::UnsupportedConstruct || id == DiagId::TheoryUnsupported ||
         id == DiagId::Gringo3Syntax || id == DiagId::ScriptRefused || id == DiagId::IncludeRefused ||
         // DLV2's overflow tests multiply past 32 bits, which clingo (the oracle) cannot hold: refused
         // at the arithmetic, by name.
         id == DiagId::IntegerOverflow || id == DiagId::IntegerOutOfRange;
}

struct CorpusCounts {
  std::size_t parsed = 0, refused = 0, failed = 0;
  std::string failures;
};

CorpusCounts runCorpus(const fs::path& dir, const std::string& extension, Dialect dialect, bool trusted = false) {
  CorpusCounts counts;
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    Parsed p;
    p.file = p.sources->addBuffer(file.string(), readFile(file));
    DiagnosticEngine engine(*p.sources);
    ParseOptions options;
    options.dialect = dialect;
    if (trusted) {
      options.allow_scripts = true;
      options.include_paths.push_back(dir.string());
    }
    p.program = parseProgram(p.file, *p.sources, engine, options, &p.summary);
    p.diagnostics = engine.pending();
    auto problems = ir::verifyProgram(p.program, *p.sources);
    EXPECT_TRUE(problems.empty()) << file << ": " << (problems.empty() ? "" : problems.front());
    bool failed = false, refused = false;
    for (const auto& d : p.diagnostics) {
      if (d.severity < Severity::Error) continue;
      if (namesTheConstruct(d.diag))
        refused = true;
      else {
        failed = true;
        counts.failures += file.filename().string() + ":" + p.where(d) + ": [" + std::string(diagInfo(d.diag).id) +
                           "] " + d.message + "\n";
      }
    }
    if (failed)
      ++counts.failed;
    else if (refused)
      ++counts.refused;
    else
      ++counts.parsed;
  }
  return counts;
}

TEST(Corpus, Dlv2ParserTestsParseOrAreRefusedByName) {
  fs::path dir = fs::path(HUMANAV_SOURCE_DIR) / ".." / "shared" / "corpora" / "dlv2-parser";
  if (!fs::exists(dir))
    GTEST_SKIP() << "corpus not found at " << dir << " (the shared corpora are not on this machine)";
  CorpusCounts counts = runCorpus(dir, ".asp", Dialect::Dlv2);
  std::cout << "dlv2-parser: " << counts.parsed << " parsed, " << counts.refused << " refused by name, "
            << counts.failed << " failed\n";
  EXPECT_EQ(counts.failed, 0u) << counts.failures;
}

TEST(Corpus, GringoExamplesParseAsClingo) {
  fs::path dir = "/usr/share/doc/gringo/examples";
  if (!fs::exists(dir)) GTEST_SKIP() << "gringo examples not installed at " << dir;
  CorpusCounts counts = runCorpus(dir, ".lp", Dialect::Clingo);
  std::cout << "gringo examples (untrusted): " << counts.parsed << " parsed, " << counts.refused << " refused by name, "
            << counts.failed << " failed\n";
  EXPECT_EQ(counts.failed, 0u) << counts.failures;
  // With scripts and includes allowed only theory atoms may be refused.
  counts = runCorpus(dir, ".lp", Dialect::Clingo, true);
  std::cout << "gringo examples (--allow-scripts, --include-path): " << counts.parsed << " parsed, " << counts.refused
            << " refused by name, " << counts.failed << " failed\n";
  EXPECT_EQ(counts.failed, 0u) << counts.failures;
}

}  // namespace
}  // namespace humanav::frontend::testing
