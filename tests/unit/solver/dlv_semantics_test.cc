// DLV programs with expected answer sets (tests/dlv/*.dl + *.sol): each is parsed as DLV by our
// frontend, emitted for clingo by our backend and solved by the embedded clingo.
//
// Sidecars:
//   NAME.sol      the expected answer sets: one model per line, atoms sorted, lines sorted; an empty
//                 line is the empty answer set, an empty file means no answer set. For a query: the
//                 single line of brave or cautious consequences; for weak constraints: the optimal
//                 models.
//   NAME.hand.lp  the same program translated to clingo by hand; the clingo binary must give the
//                 .sol too (this confirms the expected answer sets independently of our code).
// The first line of NAME.dl may say `% reasoning: brave|cautious|optimal` (default: enumerate, or
// brave for a program with a query). `% expected-refusal: ID CONSTRUCT` marks a construct that our
// emitter refuses for clingo: the test then checks the diagnostic, and the hand translation still
// pins down what the construct means.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "SolverTestSupport.h"
#include "backend/Emitter.h"
#include "frontend/Parser.h"
#include "tests/unit/TestFiles.h"

namespace humanav::solver {
namespace {

namespace fs = std::filesystem;

fs::path dlvDirectory() { return fs::path(HUMANAV_SOURCE_DIR) / "tests" / "dlv"; }

using test_support::readFile;
std::vector<std::string> caseNames() { return test_support::fileStems(dlvDirectory(), ".dl"); }

std::multiset<std::string> readSolution(const fs::path& path) {
  std::multiset<std::string> lines;
  std::istringstream in(readFile(path));
  for (std::string line; std::getline(in, line);) lines.insert(line);
  return lines;
}

std::string show(const std::multiset<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += "  {" + line + "}\n";
  return text.empty() ? "  (no answer set)\n" : text;
}

std::optional<Reasoning> declaredReasoning(const std::string& text) {
  const std::string marker = "% reasoning: ";
  if (!text.starts_with(marker)) return std::nullopt;
  const std::string word = text.substr(marker.size(), text.find('\n') - marker.size());
  if (word == "brave") return Reasoning::Brave;
  if (word == "cautious") return Reasoning::Cautious;
  if (word == "optimal") return Reasoning::Optimal;
  return Reasoning::Enumerate;
}

std::string oracleArguments(Reasoning reasoning) {
  switch (reasoning) {
    case Reasoning::Enumerate: return "-n 0";
    case Reasoning::Optimal: return "-n 0 --opt-mode=optN -q1";
    case Reasoning::Brave: return "--enum-mode=brave --opt-mode=optN -q1";
    case Reasoning::Cautious: return "--enum-mode=cautious --opt-mode=optN -q1";
  }
  return "-n 0";
}

// `% expected-refusal: ID CONSTRUCT` marks a construct that the emitter refuses for clingo.
std::optional<std::pair<std::string, std::string>> expectedRefusal(const std::string& text) {
  const std::string marker = "% expected-refusal: ";
  const auto at = text.find(marker);
  if (at == std::string::npos) return std::nullopt;
  const std::string rest = text.substr(at + marker.size(), text.find('\n', at) - at - marker.size());
  const auto space = rest.find(' ');
  return std::pair{rest.substr(0, space), space == std::string::npos ? std::string{} : rest.substr(space + 1)};
}

// Answer sets under the program's own predicate names: clingo cannot spell `Strategic` or
// `"kevin alone"`, so the emitter renamed them (EmitResult::renamed_predicates).
std::multiset<std::string> originalNames(const std::multiset<std::string>& lines,
                                         const std::vector<std::pair<std::string, std::string>>& renamed) {
  if (renamed.empty()) return lines;
  std::multiset<std::string> out;
  for (const std::string& line : lines) {
    std::istringstream in(line);
    std::vector<std::string> atoms;
    for (std::string atom; in >> atom;) {
      for (const auto& [emitted, original] : renamed) {
        bool negated = atom.starts_with("-");
        std::string_view name = std::string_view(atom).substr(negated ? 1 : 0);
        if (name.starts_with(emitted) && (name.size() == emitted.size() || name[emitted.size()] == '(')) {
          atom = (negated ? "-" : "") + original + std::string(name.substr(emitted.size()));
          break;
        }
      }
      atoms.push_back(atom);
    }
    std::sort(atoms.begin(), atoms.end());
    std::string joined;
    for (const std::string& atom : atoms) joined += (joined.empty() ? "" : " ") + atom;
    out.insert(joined);
  }
  return out;
}

class DlvSemanticsTest : public ::testing::TestWithParam<std::string> {};

TEST_P(DlvSemanticsTest, ParsedEmittedAndSolvedAsExpected) {
  const fs::path dl = dlvDirectory() / (GetParam() + ".dl");
  const fs::path sol = dlvDirectory() / (GetParam() + ".sol");
  ASSERT_TRUE(fs::exists(sol)) << "missing " << sol;
  const std::string text = readFile(dl);
  const std::multiset<std::string> expected = readSolution(sol);

  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  const FileId file = sources.addBuffer(dl.filename().string(), text);
  frontend::ParseOptions parse_options;
  parse_options.dialect = Dialect::Dlv;
  ir::Program program = frontend::parseProgram(file, sources, diagnostics, parse_options);
  auto messages = [&] {
    std::string all;
    for (const Diagnostic& d : diagnostics.pending()) all += std::string(diagInfo(d.diag).id) + ": " + d.message + "\n";
    return all;
  };
  ASSERT_FALSE(diagnostics.hasErrors()) << messages();

  backend::EmitOptions emit_options;
  emit_options.target = Dialect::Clingo;
  backend::EmitResult emitted = backend::emit(program, emit_options, diagnostics);
  const Reasoning reasoning =
      declaredReasoning(text).value_or(emitted.has_query ? Reasoning::Brave : Reasoning::Enumerate);
  if (auto refusal = expectedRefusal(text)) {
    // The emitter does not (yet) express this construct for clingo: it must say so and name it.
    EXPECT_FALSE(emitted.ok);
    bool named = false;
    for (const Diagnostic& d : diagnostics.pending()) {
      named |= diagInfo(d.diag).id == refusal->first && d.message.find(refusal->second) != std::string::npos;
    }
    EXPECT_TRUE(named) << "expected [" << refusal->first << "] naming '" << refusal->second << "'\n" << messages();
  } else {
    ASSERT_TRUE(emitted.ok) << messages();
    SolveOptions options;
    options.reasoning = reasoning;
    options.time_limit_seconds = 30;
    SolveResult result = solveText(emitted.text, &emitted.map, diagnostics, options);
    EXPECT_FALSE(diagnostics.hasErrors()) << messages();
    ASSERT_NE(result.status, SolveStatus::Unknown);
    EXPECT_EQ(originalNames(testing::modelLines(result), emitted.renamed_predicates), expected)
        << "emitted for clingo:\n"
        << emitted.text << "\nsolved:\n"
        << show(testing::modelLines(result)) << "expected:\n"
        << show(expected) << messages();
  }

  // The expected answer sets, confirmed by the clingo binary on the hand translation.
  const fs::path hand = dlvDirectory() / (GetParam() + ".hand.lp");
  ASSERT_TRUE(fs::exists(hand)) << "missing " << hand;
  auto oracle = testing::clingoOracle(readFile(hand), oracleArguments(reasoning));
  if (!oracle.available) GTEST_SKIP() << "/usr/bin/clingo is not installed; the hand translation was not checked";
  // The hand translation spells renamed predicates as the emitter does (upper_predicates.hand.lp).
  EXPECT_EQ(originalNames(oracle.lines, emitted.renamed_predicates), expected) << "clingo on " << hand << ":\n"
                                                                               << show(oracle.lines);
}

INSTANTIATE_TEST_SUITE_P(Dlv, DlvSemanticsTest, ::testing::ValuesIn(caseNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(DlvSemanticsTest);

TEST(DlvSemanticsMessages, ClingoErrorsPointIntoTheOriginalDlvFile) {
  // The emitter's source map carries clingo's complaint back to the DLV line it came from.
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  const FileId file = sources.addBuffer("rules.dl", "% a comment\nsafe(1).\n\nunsafe(X) :- not safe(X).\nok v ko.\n");
  frontend::ParseOptions parse_options;
  parse_options.dialect = Dialect::Dlv;
  ir::Program program = frontend::parseProgram(file, sources, diagnostics, parse_options);
  backend::EmitResult emitted = backend::emit(program, backend::EmitOptions{}, diagnostics);
  ASSERT_TRUE(emitted.ok);
  SolveResult result = solveText(emitted.text, &emitted.map, diagnostics);
  EXPECT_EQ(result.status, SolveStatus::Error);
  const Diagnostic* error = nullptr;
  for (const Diagnostic& d : diagnostics.pending()) {
    if (d.diag == DiagId::SolverError) error = &d;
  }
  ASSERT_NE(error, nullptr);
  EXPECT_TRUE(error->message.starts_with("unsafe variables in:")) << error->message;
  ASSERT_TRUE(error->range.valid()) << "emitted:\n" << emitted.text;
  EXPECT_EQ(error->range.file, file);
  EXPECT_EQ(sources.presumedBegin(error->range).line, 4u);
}

TEST(DlvSemanticsCoverage, EveryDlvConstructHasACase) {
  // Each construct of issue 2's DLV list must occur in at least one case file.
  const std::vector<std::string> constructs = {
      " v ",
      " | ",
      "-",
      "not ",
      ":-",
      ":~",
      "#count{",
      "#sum{",
      "#min{",
      "#max{",
      "#times{",
      "==",
      "<=(",
      "!=(",
      " ; ",
      "Strategic(",
      "\"kevin alone\"",
      "#maxint",
      "#int(",
      "#succ(",
      "#prec(",
      "#mod(",
      "#absdiff(",
      "+(",
      "*(",
      "?",
      "<>",
      "!=",
      " = ",
      "<=",
      ">=",
      "\"",
      "#const",
      "% reasoning: cautious",
      "% reasoning: brave",
      "[",
      "..",
  };
  std::string all;
  for (const std::string& name : caseNames()) all += readFile(dlvDirectory() / (name + ".dl"));
  if (all.empty()) GTEST_SKIP() << "no cases under " << dlvDirectory();
  for (const std::string& construct : constructs) {
    EXPECT_NE(all.find(construct), std::string::npos) << "no DLV case uses '" << construct << "'";
  }
}

}  // namespace
}  // namespace humanav::solver
