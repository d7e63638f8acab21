// The knowledge base through our own toolchain (parser, clingo emitter, embedded solver) gives the
// same answer sets as the clingo binary on a mechanical translation. Skips when the humanav binary
// has not been built (a build of the kb layer alone).
#include <gtest/gtest.h>

#include "KbTestSupport.h"

namespace humanav::kb::test {
namespace {

struct Program {
  int steps;
  std::string extra;
};

const Program kPrograms[] = {
    {1, ""},
    {3, ""},
    {1, "traffic(left). sensed(1,roundabout). :- not cross_left(1)."},
    {2, "blocked(1,straight). one_way_against(1,right). :- not cross_straight(1)."},
    {3, "landmark(2,gas_station). closed_exit(3,2). no_turn(1,left)."},
    {3,
     ":-#count{T : cross_left(T)}=0.\n:-#count{T : cross_left(T)}>1.\n:-cross_left(T1), cross_straight(T2), T1>=T2.\n"},
};

std::vector<AnswerSet> sorted(std::vector<AnswerSet> answers) {
  std::sort(answers.begin(), answers.end());
  return answers;
}

TEST(Toolchain, OurEmitterAndSolverAgreeWithClingo) {
  if (!clingoAvailable()) GTEST_SKIP() << kClingo << " is not installed";
  if (!humanavAvailable()) GTEST_SKIP() << humanavBinary() << " is not built; build the humanav target";
  for (const Program& program : kPrograms) {
    Solution oracle = solveKb(program.steps, program.extra, Toolchain::SedThenClingo);
    ASSERT_TRUE(oracle.error.empty()) << oracle.error;
    Solution emitted = solveKb(program.steps, program.extra, Toolchain::EmitThenClingo);
    EXPECT_TRUE(emitted.error.empty()) << "humanav emit --to clingo: " << emitted.error;
    EXPECT_EQ(sorted(emitted.answer_sets), sorted(oracle.answer_sets)) << "emitted for clingo: " << program.extra;
    Solution ours = solveKb(program.steps, program.extra, Toolchain::Humanav);
    EXPECT_TRUE(ours.error.empty()) << "humanav solve: " << ours.error;
    EXPECT_EQ(sorted(ours.answer_sets), sorted(oracle.answer_sets)) << "embedded solver: " << program.extra;
  }
}

}  // namespace
}  // namespace humanav::kb::test
