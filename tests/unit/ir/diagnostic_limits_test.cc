// The per-file limits on what reaches the consumers (DiagnosticOptions::max_errors, max_warnings):
// what is shown, what is counted, and how the text, JSON and SARIF outputs say what was left out.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "ir/Diagnostic.h"
#include "ir/Sarif.h"

using namespace humanav;
using ::testing::HasSubstr;

namespace {

struct Flood {
  SourceManager sources;
  FileId big = sources.addBuffer("big.lp", std::string(200, 'x'));
  FileId small = sources.addBuffer("small.lp", std::string(20, 'y'));
  // `warnings` warnings and `errors` errors in big.lp (at increasing offsets, reported backwards so
  // that the order shown is the engine's sort), two warnings in small.lp.
  void report(DiagnosticEngine& engine, int warnings, int errors) {
    for (int i = warnings - 1; i >= 0; --i)
      engine.report(DiagId::SingletonVariable, {big, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)},
                    "w" + std::to_string(i));
    for (int i = errors - 1; i >= 0; --i)
      engine.report(DiagId::SyntaxError,
                    {big, static_cast<std::uint32_t>(100 + i), static_cast<std::uint32_t>(101 + i)},
                    "e" + std::to_string(i));
    engine.report(DiagId::SingletonVariable, {small, 0, 1}, "s0");
    engine.report(DiagId::SingletonVariable, {small, 1, 2}, "s1");
  }
};

DiagnosticOptions limits(std::size_t errors, std::size_t warnings) {
  DiagnosticOptions options;
  options.max_errors = errors;
  options.max_warnings = warnings;
  return options;
}

TEST(DiagnosticLimits, EachFileShowsItsFirstOnesAndEveryOneIsCounted) {
  Flood flood;
  DiagnosticEngine engine(flood.sources, limits(2, 3));
  CollectingDiagnosticConsumer collected;
  engine.addConsumer(&collected);
  flood.report(engine, 10, 5);
  engine.finish();
  std::vector<std::string> shown;
  for (const Diagnostic& d : collected.diagnostics) shown.push_back(d.message.substr(0, 2));
  // big.lp: w0 w1 w2 and e0 e1; small.lp: both (its own limit); then the note for big.lp.
  EXPECT_EQ(shown, (std::vector<std::string>{"w0", "w1", "w2", "e0", "e1", "s0", "s1", "3 "}));
  const Diagnostic& note = collected.diagnostics.back();
  EXPECT_EQ(note.diag, DiagId::TooManyDiagnostics);
  EXPECT_EQ(note.severity, Severity::Note);
  EXPECT_EQ(note.message,
            "3 more errors and 7 more warnings in big.lp were not shown: the first 2 errors and the first 3 warnings "
            "of each file are shown");
  EXPECT_EQ(engine.errorCount(), 5u);  // the exit status sees every error
  EXPECT_EQ(engine.warningCount(), 12u);
  EXPECT_EQ(engine.notShown().errors, 3u);
  EXPECT_EQ(engine.notShown().warnings, 7u);
}

TEST(DiagnosticLimits, ZeroShowsEverythingAndTheLibraryDefaultIsZero) {
  EXPECT_EQ(DiagnosticOptions{}.max_errors, 0u);
  EXPECT_EQ(DiagnosticOptions{}.max_warnings, 0u);
  Flood flood;
  DiagnosticEngine engine(flood.sources);
  CollectingDiagnosticConsumer collected;
  engine.addConsumer(&collected);
  flood.report(engine, 100, 100);
  engine.finish();
  EXPECT_EQ(collected.diagnostics.size(), 202u);
  EXPECT_EQ(engine.notShown().total(), 0u);
}

TEST(DiagnosticLimits, TheLimitHoldsAcrossFlushes) {
  Flood flood;
  DiagnosticEngine engine(flood.sources, limits(0, 2));
  CollectingDiagnosticConsumer collected;
  engine.addConsumer(&collected);
  engine.report(DiagId::SingletonVariable, {flood.big, 0, 1}, "first");
  engine.flush();
  engine.report(DiagId::SingletonVariable, {flood.big, 1, 2}, "second");
  engine.report(DiagId::SingletonVariable, {flood.big, 2, 3}, "third");
  engine.finish();
  ASSERT_EQ(collected.diagnostics.size(), 3u);
  EXPECT_THAT(
      collected.diagnostics[2].message,
      HasSubstr("1 more warning in big.lp was not shown: all errors and the first 2 warnings of each file are shown"));
}

TEST(DiagnosticLimits, JsonCountsEverythingAndSaysWhatWasLeftOut) {
  Flood flood;
  DiagnosticEngine engine(flood.sources, limits(1, 1));
  std::ostringstream out;
  JsonDiagnosticConsumer json(out);
  engine.addConsumer(&json);
  flood.report(engine, 4, 2);
  engine.finish();
  auto doc = nlohmann::json::parse(out.str());
  EXPECT_EQ(doc["errors"], 2);
  EXPECT_EQ(doc["warnings"], 6);
  EXPECT_EQ(doc["not_shown"]["errors"], 1);
  EXPECT_EQ(doc["not_shown"]["warnings"], 4);  // 3 in big.lp, 1 in small.lp
  EXPECT_EQ(doc["not_shown"]["notes"], 0);
  // big.lp: one warning, one error; small.lp: one warning; two notes.
  ASSERT_EQ(doc["diagnostics"].size(), 5u);
  EXPECT_EQ(doc["diagnostics"][3]["id"], "too-many-diagnostics");
  EXPECT_EQ(
      doc["diagnostics"][4]["message"],
      "1 more warning in small.lp was not shown: the first 1 error and the first 1 warning of each file are shown");
}

TEST(DiagnosticLimits, JsonWithoutALimitHitHasNoNotShownField) {
  Flood flood;
  DiagnosticEngine engine(flood.sources, limits(20, 50));
  std::ostringstream out;
  JsonDiagnosticConsumer json(out);
  engine.addConsumer(&json);
  flood.report(engine, 3, 1);
  engine.finish();
  auto doc = nlohmann::json::parse(out.str());
  EXPECT_FALSE(doc.contains("not_shown"));
  EXPECT_EQ(doc["warnings"], 5);
}

TEST(DiagnosticLimits, SarifSaysWhatWasLeftOutInTheRunsPropertyBag) {
  Flood flood;
  DiagnosticEngine engine(flood.sources, limits(1, 1));
  std::ostringstream out;
  SarifDiagnosticConsumer sarif(out, SarifToolInfo{});
  engine.addConsumer(&sarif);
  flood.report(engine, 4, 2);
  engine.finish();
  auto run = nlohmann::json::parse(out.str())["runs"][0];
  EXPECT_EQ(run["properties"]["notShown"]["errors"], 1);
  EXPECT_EQ(run["properties"]["notShown"]["warnings"], 4);
  EXPECT_EQ(run["results"].size(), 5u);
}

TEST(DiagnosticLimits, DiagnosticsWithoutALocationHaveTheirOwnLimit) {
  SourceManager sources;
  DiagnosticEngine engine(sources, limits(1, 1));
  CollectingDiagnosticConsumer collected;
  engine.addConsumer(&collected);
  engine.report(DiagId::IoError, {}, "a");
  engine.report(DiagId::IoError, {}, "b");
  engine.finish();
  ASSERT_EQ(collected.diagnostics.size(), 2u);
  EXPECT_EQ(collected.diagnostics[1].message,
            "1 more error without a location was not shown: the first 1 error and the first 1 warning of each file are "
            "shown");
}

}  // namespace
