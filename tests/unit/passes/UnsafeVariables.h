// The unsafe-variable check run on a program text, for the tests of variable safety.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frontend/Parser.h"
#include "passes/PassManager.h"

namespace humanav::test_support {

// Parses `text` as `dialect`, runs the unsafe-variable pass alone, and returns the unsafe
// variables' names in report order, as "X@line:col".
inline std::vector<std::string> unsafeVariables(const std::string& text, Dialect dialect = Dialect::Clingo) {
  SourceManager sources;
  FileId file = sources.addBuffer("t.lp", text);
  DiagnosticEngine diagnostics(sources);
  CollectingDiagnosticConsumer collect;
  diagnostics.addConsumer(&collect);
  frontend::ParseOptions options;
  options.dialect = dialect;
  ir::Program program = frontend::parseProgram(file, sources, diagnostics, options);
  EXPECT_FALSE(diagnostics.hasErrors()) << "parse failed: " << text;
  passes::PassManagerOptions pass_options;
  pass_options.only = {"unsafe-variable"};
  pass_options.verify_after_each = true;
  auto manager = passes::PassManager::create(pass_options);
  EXPECT_TRUE(manager.has_value());
  passes::AnalysisManager analyses;
  passes::PassContext context(sources, diagnostics, analyses);
  context.dialect = context.requested = program.dialect;
  EXPECT_TRUE(manager->run(program, context).empty());
  diagnostics.finish();
  std::vector<std::string> out;
  for (const Diagnostic& d : collect.diagnostics) {
    if (d.diag != DiagId::UnsafeVariable) continue;
    PresumedLocation at = sources.presumedBegin(d.range);
    std::string name = d.message.substr(d.message.find('\'') + 1);
    name = name.substr(0, name.find('\''));
    out.push_back(name + "@" + std::to_string(at.line) + ":" + std::to_string(at.column));
  }
  return out;
}

// The same names without their locations.
inline std::vector<std::string> unsafeVariableNames(const std::string& text, Dialect dialect = Dialect::Clingo) {
  std::vector<std::string> names = unsafeVariables(text, dialect);
  for (std::string& name : names) name = name.substr(0, name.find('@'));
  return names;
}

}  // namespace humanav::test_support
