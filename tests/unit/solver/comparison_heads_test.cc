// Comparison heads and choice rules (tests/conformance/heads/*.lp, clingo programs): the clingo
// binary on the original is the oracle. Each case is read as clingo and
//   - emitted for clingo (kept as written) and solved by the embedded clingo,
//   - emitted for ASP-Core-2 (comparison heads lowered) and solved (clingo reads ASP-Core-2),
//   - emitted for DLV (comparison heads and choice rules lowered), read back as DLV, emitted for
//     clingo and solved;
// each must give the oracle's answer sets, projected onto the original's predicates (the
// lowerings add auxiliary `hv_` predicates, which DLV's -filter would hide).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "SolverTestSupport.h"
#include "backend/Emitter.h"
#include "frontend/Parser.h"
#include "tests/unit/TestFiles.h"

namespace humanav::solver {
namespace {

namespace fs = std::filesystem;

fs::path casesDirectory() { return fs::path(HUMANAV_SOURCE_DIR) / "tests" / "conformance" / "heads"; }

using test_support::readFile;
std::vector<std::string> caseNames() { return test_support::fileStems(casesDirectory(), ".lp"); }

// Models without the auxiliary atoms, as a set of sorted lines.
std::set<std::string> projected(const std::multiset<std::string>& lines) {
  std::set<std::string> out;
  for (const std::string& line : lines) {
    std::istringstream atoms(line);
    std::string kept;
    for (std::string atom; atoms >> atom;) {
      if (atom.starts_with("hv_")) continue;
      kept += (kept.empty() ? "" : " ") + atom;
    }
    out.insert(kept);
  }
  return out;
}

std::string show(const std::set<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += "  {" + line + "}\n";
  return text.empty() ? "  (no answer set)\n" : text;
}

class ComparisonHeadsTest : public ::testing::TestWithParam<std::string> {
 protected:
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};

  std::string messages() const {
    std::string all;
    for (const Diagnostic& d : diagnostics.pending()) all += std::string(diagInfo(d.diag).id) + ": " + d.message + "\n";
    return all;
  }

  ir::Program parse(const std::string& name, const std::string& text, Dialect dialect) {
    const FileId file = sources.addBuffer(name, text);
    frontend::ParseOptions options;
    options.dialect = dialect;
    return frontend::parseProgram(file, sources, diagnostics, options);
  }

  backend::EmitResult emit(const ir::Program& program, Dialect target) {
    backend::EmitOptions options;
    options.target = target;
    return backend::emit(program, options, diagnostics);
  }

  std::set<std::string> solve(const std::string& text) {
    SolveOptions options;
    options.time_limit_seconds = 30;
    SolveResult result = solveText(text, nullptr, diagnostics, options);
    EXPECT_EQ(result.status == SolveStatus::Unknown || result.status == SolveStatus::Error, false) << messages();
    return projected(testing::modelLines(result));
  }
};

TEST_P(ComparisonHeadsTest, EveryTargetGivesTheOraclesAnswerSets) {
  const fs::path path = casesDirectory() / (GetParam() + ".lp");
  const std::string text = readFile(path);
  auto oracle = testing::clingoOracle(text, "-n 0");
  if (!oracle.available) GTEST_SKIP() << "/usr/bin/clingo is not installed";
  const std::set<std::string> expected = projected(oracle.lines);

  ir::Program program = parse(path.filename().string(), text, Dialect::Clingo);
  ASSERT_FALSE(diagnostics.hasErrors()) << messages();

  backend::EmitResult clingo = emit(program, Dialect::Clingo);
  ASSERT_TRUE(clingo.ok) << messages();
  EXPECT_EQ(solve(clingo.text), expected) << "clingo:\n" << clingo.text << "expected:\n" << show(expected);

  backend::EmitResult core2 = emit(program, Dialect::Core2);
  ASSERT_TRUE(core2.ok) << messages();
  EXPECT_EQ(solve(core2.text), expected) << "ASP-Core-2:\n" << core2.text << "expected:\n" << show(expected);

  backend::EmitResult dlv = emit(program, Dialect::Dlv);
  ASSERT_TRUE(dlv.ok) << messages();
  ir::Program back = parse(GetParam() + ".dl", dlv.text, Dialect::Dlv);
  ASSERT_FALSE(diagnostics.hasErrors()) << "DLV:\n" << dlv.text << messages();
  backend::EmitResult again = emit(back, Dialect::Clingo);
  ASSERT_TRUE(again.ok) << messages();
  EXPECT_EQ(solve(again.text), expected) << "DLV:\n"
                                         << dlv.text << "back to clingo:\n"
                                         << again.text << "expected:\n"
                                         << show(expected);
  // The DLV text hides the auxiliary predicates with -filter whenever it added some.
  bool auxiliary = dlv.text.find("hv_") != std::string::npos;
  EXPECT_EQ(!dlv.dlv_options.empty(), auxiliary) << dlv.text;
}

INSTANTIATE_TEST_SUITE_P(Heads, ComparisonHeadsTest, ::testing::ValuesIn(caseNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ComparisonHeadsTest);

TEST(ComparisonHeadsCorpus, HasEnoughCases) { EXPECT_GE(caseNames().size(), 30u); }

}  // namespace
}  // namespace humanav::solver
