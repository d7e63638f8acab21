// The built-in handbook compiled at build time (planner/CompiledKb.h) is byte for byte what the
// run-time path (parse kb/handbook.dl, parse the horizon facts, emit for clingo) produces, with the
// same source map, for every horizon, traffic side and constraint #maxint; and the plans agree.
#include <gtest/gtest.h>

#include "PlannerTestSupport.h"
#include "planner/CompiledKb.h"
#include "planner/Planner.h"

namespace humanav::planner::testing {
namespace {

struct Built {
  SourceManager sources;
  DiagnosticEngine diagnostics{sources};
  std::optional<Problem> problem;
};

std::unique_ptr<Built> build(bool compiled, int horizon, Traffic traffic, const std::string& constraints) {
  auto built = std::make_unique<Built>();
  ProblemOptions options;
  options.horizon = horizon;
  options.traffic = traffic;
  options.compiled_kb = compiled;
  if (!constraints.empty()) options.constraint_files.push_back(built->sources.addBuffer("c.dl", constraints));
  built->problem = Problem::load(options, built->sources, built->diagnostics);
  return built;
}

// A map entry as file name, byte range and the text it covers (file ids may differ between runs).
std::string describe(const SourceRange& range, const SourceManager& sources) {
  if (!range.valid()) return "-";
  return sources.buffer(range.file).name + ":" + std::to_string(range.begin) + "-" + std::to_string(range.end) + " " +
         std::string(sources.text(range));
}

TEST(CompiledKb, CompiledFromTheEmbeddedHandbook) {
  const CompiledKb& compiled = builtinCompiledKb();
  EXPECT_EQ(compiled.source_size, kb::handbookText().size());
  EXPECT_EQ(compiled.source_hash, fnv1a(kb::handbookText()));
  EXPECT_GT(compiled.map_size, 50u);
  EXPECT_NE(compiled.clingo.find("landmark_at(L,X,Y)"), std::string_view::npos);
}

TEST(CompiledKb, ByteIdenticalToTheRuntimePath) {
  for (int horizon : {0, 1, 2, 3, 7, 20, 50, 100, 10000})
    for (Traffic traffic : {Traffic::Right, Traffic::Left})
      for (const std::string& constraints : {std::string(), std::string(":- cross_left(1).\n#maxint = 100000.\n"),
                                             std::string("#maxint = 3.\n:- u_turn(T).\n")}) {
        SCOPED_TRACE("horizon " + std::to_string(horizon) + (traffic == Traffic::Left ? " left " : " right ") +
                     constraints);
        auto runtime = build(false, horizon, traffic, constraints);
        auto compiled = build(true, horizon, traffic, constraints);
        ASSERT_TRUE(runtime->problem);
        ASSERT_TRUE(compiled->problem);
        const backend::EmitResult& a = runtime->problem->kbEmitted();
        const backend::EmitResult& b = compiled->problem->kbEmitted();
        ASSERT_EQ(a.text, b.text);
        EXPECT_EQ(runtime->problem->baseText(), compiled->problem->baseText());
        auto lines = static_cast<std::uint32_t>(std::count(a.text.begin(), a.text.end(), '\n')) + 2;
        for (std::uint32_t line = 1; line <= lines; ++line)
          ASSERT_EQ(describe(a.map.lookup(line), runtime->sources), describe(b.map.lookup(line), compiled->sources))
              << "line " << line;
        EXPECT_TRUE(compiled->problem->kbProgram().statements.empty());
      }
}

TEST(CompiledKb, SamePlansAndVerdicts) {
  for (auto [file, horizon] :
       std::vector<std::pair<std::string, int>>{{"ID0.dl", 2}, {"ID1.dl", 3}, {"landmark.dl", 4}}) {
    SCOPED_TRACE(file);
    std::string text = readText(paperDir() / file);
    auto runtime = build(false, horizon, Traffic::Right, text);
    auto compiled = build(true, horizon, Traffic::Right, text);
    ASSERT_TRUE(runtime->problem && compiled->problem);
    auto a = plan(*runtime->problem, runtime->diagnostics);
    auto b = plan(*compiled->problem, compiled->diagnostics);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(planResultToJson(*a), planResultToJson(*b));
    EXPECT_GT(a->answer_sets, 0u);
  }
}

}  // namespace
}  // namespace humanav::planner::testing
