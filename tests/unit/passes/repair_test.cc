// The repair engine as a library (passes/Repair.h): the same repairs as `humanav fix`, without a
// terminal. (The CLI's behaviour is held by tests/golden/repair/*.)
#include "passes/Repair.h"

#include <gtest/gtest.h>

namespace humanav::passes {
namespace {

struct Repaired {
  SourceManager sources;
  DiagnosticEngine engine{sources};
  CollectingDiagnosticConsumer collect;
  RepairResult result;
  std::size_t errors_left = 0;

  Repaired(const std::string& name, const std::string& text, const RepairOptions& options = {}) {
    engine.addConsumer(&collect);
    FileId file = sources.addBuffer(name, text);
    result = repair(file, sources, engine, options);
    if (result.failure == RepairResult::Failure::None) {
      FileId out = sources.addBuffer("<repaired>", result.text);
      errors_left = checkRepaired(result, out, sources, engine, options);
    }
    engine.flush();
  }
};

TEST(Repair, MissingPeriodInAReplyIsInsertedAndTheCodeCutOut) {
  Repaired run("reply.md", "Here you are:\n\n```asp\n:- not cross_straight(1)\n:- not cross_right(2).\n```\nDone.\n");
  ASSERT_EQ(run.result.failure, RepairResult::Failure::None);
  EXPECT_TRUE(run.result.was_reply);
  EXPECT_TRUE(run.result.parse_ok);
  EXPECT_EQ(run.errors_left, 0u);
  EXPECT_EQ(run.result.text.find("Here you are"), std::string::npos);
  EXPECT_NE(run.result.text.find(":- not cross_straight(1)."), std::string::npos);
  ASSERT_EQ(run.result.changes.size(), 2u);
  EXPECT_EQ(run.result.changes[0].line, 0u);  // the cut: the whole reply
  EXPECT_EQ(run.result.changes[1].id, "missing-period");
  EXPECT_EQ(run.result.changes[1].file, "reply.md");
  EXPECT_EQ(run.result.changes[1].line, 4u);  // the reply's own line
  EXPECT_EQ(repairChangeText(run.result.changes[1]).substr(0, 14), "reply.md:4:25:");
  EXPECT_EQ(repairChangeJson(run.result.changes[1])["id"], "missing-period");
}

TEST(Repair, PrologIsBecomesAnEquality) {
  Repaired run("p.lp", "a(1). b(Y) :- a(X), Y is X + 1.\n");
  EXPECT_EQ(run.errors_left, 0u);
  EXPECT_NE(run.result.text.find("Y = X+1"), std::string::npos) << run.result.text;
  ASSERT_FALSE(run.result.changes.empty());
  EXPECT_EQ(run.result.changes[0].id, "prolog-syntax");
}

TEST(Repair, RenameToTheKbPredicateOnlyWithKnowledge) {
  const std::string text = ":- not turn_left(1).\n";
  Repaired without("r.lp", text);
  EXPECT_NE(without.result.text.find("turn_left"), std::string::npos);
  Knowledge knowledge = Knowledge::builtin();
  RepairOptions options;
  options.knowledge = &knowledge;
  Repaired with("r.lp", text, options);
  EXPECT_NE(with.result.text.find("cross_left(1)"), std::string::npos) << with.result.text;
  EXPECT_EQ(with.result.changes.front().id, "undefined-predicate");
}

TEST(Repair, TargetDialectRewrite) {
  RepairOptions options;
  options.target = Dialect::Dlv;
  Repaired run("c.lp", "a :- not b.\nb :- not a.\n:- a, b.\n", options);
  EXPECT_EQ(run.result.target, Dialect::Dlv);
  EXPECT_EQ(run.errors_left, 0u);
}

TEST(Repair, AReplyWithoutCodeIsAFailureNotACrash) {
  Repaired run("empty.md", "I cannot help with that.\n");
  EXPECT_EQ(run.result.failure, RepairResult::Failure::NoCode);
  EXPECT_TRUE(run.engine.hasErrors());
}

TEST(Repair, UnrepairableSyntaxStaysAsWritten) {
  Repaired run("bad.lp", ":- cross_left(.\n");
  EXPECT_FALSE(run.result.parse_ok);
  EXPECT_EQ(run.result.text, ":- cross_left(.\n");
  EXPECT_GT(run.errors_left, 0u);
}

TEST(Repair, AFailingKbRequestStopsWithWhatWasDone) {
  Knowledge knowledge = Knowledge::builtin();
  RepairOptions options;
  options.knowledge = &knowledge;
  options.kb_request = [](int) { return std::optional<KbRequest>(); };
  Repaired run("r.lp", ":- not cross_left(1)\n", options);
  EXPECT_EQ(run.result.failure, RepairResult::Failure::KbRequest);
  ASSERT_EQ(run.result.changes.size(), 1u);
  EXPECT_EQ(run.result.changes[0].id, "missing-period");
}

TEST(KbSetup, HorizonOfTheLargestJunctionNamed) {
  SourceManager sources;
  DiagnosticEngine engine(sources);
  FileId file = sources.addBuffer("h.lp", ":- not cross_left(4).\n");
  ir::Program program = frontend::parseProgram(file, sources, engine, {});
  EXPECT_EQ(horizonOf(0, program), 4);
  EXPECT_EQ(horizonOf(7, program), 7);
  EXPECT_EQ(horizonOf(0, program, 6), 6);
}

}  // namespace
}  // namespace humanav::passes
