// Helpers for the frontend tests: parse inline text through the real parser and inspect the result.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "frontend/Parser.h"
#include "ir/Printer.h"
#include "ir/Verifier.h"

namespace humanav::frontend::testing {

struct Parsed {
  std::unique_ptr<SourceManager> sources = std::make_unique<SourceManager>();
  std::vector<Diagnostic> diagnostics;
  ir::Program program;
  ParseSummary summary;
  FileId file = kInvalidFile;

  std::size_t count(DiagId id) const {
    return static_cast<std::size_t>(
        std::count_if(diagnostics.begin(), diagnostics.end(), [&](const Diagnostic& d) { return d.diag == id; }));
  }
  const Diagnostic* first(DiagId id) const {
    for (const auto& d : diagnostics)
      if (d.diag == id) return &d;
    return nullptr;
  }
  std::size_t errors() const {
    return static_cast<std::size_t>(std::count_if(diagnostics.begin(), diagnostics.end(),
                                                  [](const Diagnostic& d) { return d.severity >= Severity::Error; }));
  }
  // "line:col" of a diagnostic's start.
  std::string where(const Diagnostic& d) const {
    auto loc = sources->presumedBegin(d.range);
    return std::to_string(loc.line) + ":" + std::to_string(loc.column);
  }
  std::string dump() const { return ir::dumpProgram(program); }
  std::string describe() const {
    std::string out;
    for (const auto& d : diagnostics)
      out += where(d) + ": [" + std::string(diagInfo(d.diag).id) + "] " + d.message + "\n";
    return out;
  }
  std::string statement(std::size_t i) const { return ir::dumpStatement(program.statements.at(i)); }
};

inline Parsed parse(const std::string& text, Dialect dialect = Dialect::Auto, ParseOptions options = {}) {
  Parsed parsed;
  parsed.file = parsed.sources->addBuffer("input.lp", text);
  DiagnosticEngine engine(*parsed.sources);
  options.dialect = dialect;
  parsed.program = parseProgram(parsed.file, *parsed.sources, engine, options, &parsed.summary);
  parsed.diagnostics = engine.pending();
  return parsed;
}

// Parses, expects no error, and checks the IR verifier.
inline Parsed parseOk(const std::string& text, Dialect dialect = Dialect::Auto, ParseOptions options = {}) {
  Parsed parsed = parse(text, dialect, std::move(options));
  EXPECT_EQ(parsed.errors(), 0u) << text << "\n" << parsed.describe();
  auto problems = ir::verifyProgram(parsed.program, *parsed.sources);
  EXPECT_TRUE(problems.empty()) << text << "\n" << (problems.empty() ? "" : problems.front());
  return parsed;
}

}  // namespace humanav::frontend::testing
