// The instruction compiler's errors: the words it does not understand are underlined at their
// columns with what it expected; impossible and ambiguous instructions are refused with the reason.
#include "frontend/nl/Instruction.h"

#include <gtest/gtest.h>

namespace humanav::frontend {
namespace {

struct Result {
  std::optional<ir::ManeuverSequence> sequence;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> columns;  // 1-based first column, one past the last
  std::vector<std::string> underlined;
};

Result compile(const std::string& text, const InstructionLimits& limits = {}) {
  SourceManager sources;
  DiagnosticEngine engine(sources);
  CollectingDiagnosticConsumer collected;
  engine.addConsumer(&collected);
  FileId file = sources.addBuffer("<instruction>", text);
  Result r;
  r.sequence = compileInstruction(file, sources, engine, limits);
  engine.flush();
  r.diagnostics = collected.diagnostics;
  for (const auto& d : r.diagnostics) {
    r.columns.emplace_back(d.range.begin + 1, d.range.end + 1);
    r.underlined.emplace_back(sources.text(d.range));
  }
  return r;
}

std::string maneuvers(const std::string& text) {
  auto r = compile(text);
  return r.sequence ? ir::formatManeuverSequence(*r.sequence)
                    : "error: " + (r.diagnostics.empty() ? "" : r.diagnostics[0].message);
}

struct Refusal {
  const char* text;
  DiagId id;
  const char* message;
  const char* underlined;  // the words the diagnostic points at
};

class Refusals : public ::testing::TestWithParam<Refusal> {};

TEST_P(Refusals, AreRefusedWithTheReason) {
  const Refusal& c = GetParam();
  Result r = compile(c.text);
  EXPECT_FALSE(r.sequence) << "compiled to " << ir::formatManeuverSequence(*r.sequence);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].diag, c.id) << r.diagnostics[0].message;
  EXPECT_NE(r.diagnostics[0].message.find(c.message), std::string::npos) << r.diagnostics[0].message;
  EXPECT_EQ(r.underlined[0], c.underlined);
}

constexpr DiagId kRefused = DiagId::InstructionRefused;
constexpr DiagId kSyntax = DiagId::InstructionSyntax;

INSTANTIATE_TEST_SUITE_P(
    Instruction, Refusals,
    ::testing::Values(
        // impossible
        Refusal{"go straight and turn left at the same junction", kRefused, "two maneuvers at the same junction",
                "turn left at the same junction"},
        Refusal{"turn left at the zeroth junction", kRefused, "there is no zeroth junction", "at the zeroth junction"},
        Refusal{"turn left at the 0th junction", kRefused, "there is no zeroth junction", "at the 0th junction"},
        Refusal{"turn left at junction 0", kRefused, "there is no zeroth junction", "at junction 0"},
        Refusal{"turn right after the zeroth junction", kRefused, "there is no zeroth junction",
                "after the zeroth junction"},
        Refusal{"take the zeroth exit", kRefused, "there is no zeroth exit", "zeroth exit"},
        Refusal{"take the fifth exit", kRefused, "four exits; there is no exit 5", "fifth exit"},
        Refusal{"take exit 9 at the roundabout", kRefused, "there is no exit 9", "exit 9"},
        Refusal{"take exit 99999999999999999999", kRefused, "four exits", "exit 99999999999999999999"},
        Refusal{"go straight and turn left at the first junction", kRefused, "two maneuvers at junction 1",
                "at the first junction"},
        Refusal{"turn left at the second junction, then turn right at the first junction", kRefused,
                "junction 1 is already behind the car", "at the first junction"},
        Refusal{"take the second exit at the next intersection", kRefused, "an intersection has no numbered exits",
                "take the second exit at the next intersection"},
        Refusal{"make a U-turn at the next intersection", kRefused, "U-turns only at roundabouts",
                "make a U-turn at the next intersection"},
        Refusal{"turn left for three junctions", kRefused, "'for N junctions' goes with going straight",
                "turn left for three junctions"},
        Refusal{"stop, then turn left", kRefused, "nothing can follow 'stop'", "turn left"},
        Refusal{"stop", kRefused, "no maneuver at any junction", "stop"},
        Refusal{"turn left at the 100th junction", kRefused, "too far ahead", "at the 100th junction"},
        Refusal{"turn left at the 99999999999th junction", kRefused, "too far ahead", "at the 99999999999th junction"},
        Refusal{"go past the gas station, then turn right at the third junction", kRefused, "not counted from the car",
                "at the third junction"},
        Refusal{"turn left at two junctions", kRefused, "at one junction, not at several", "at two junctions"},
        Refusal{"skip zero junctions and turn left", kRefused, "passing zero junctions", "skip zero junctions"},
        Refusal{"go past the gas station, then turn right at the second junction", kRefused, "not counted from the car",
                "at the second junction"},
        Refusal{"turn left at the same junction", kRefused, "names no junction", "at the same junction"},
        // ambiguous
        Refusal{"keep left", kRefused, "ambiguous", "keep left"},
        Refusal{"keep right at the next junction", kRefused, "ambiguous", "keep right"},
        Refusal{"go back", kRefused, "ambiguous", "go back"},
        Refusal{"turn left at the last junction", kRefused, "not known ahead of time", "at the last"},
        Refusal{"turn left before the gas station", kRefused, "does not say at which junction", "before"},
        Refusal{"turn left at the next junction at the bus stop", kRefused, "placed at two junctions",
                "at the next junction at the bus stop"},
        // not understood: the words are underlined, with what was expected
        Refusal{"turn lfet at the next junction", kSyntax, "expected 'left', 'right' or 'around' after 'turn'", "lfet"},
        Refusal{"turn left at the nxet junction", kSyntax, "did you mean 'next'?", "nxet"},
        Refusal{"turn left at the next jnuction", kSyntax, "did you mean 'junction'?", "jnuction"},
        Refusal{"drive to the moon", kRefused, "says where to go but not what to do there", "to the moon"},
        Refusal{"turn left at the next junction and fly", kSyntax, "expected a maneuver", "fly"},
        Refusal{"turn left at the next junction turn right", kSyntax, "expected ',', 'then', 'and' or the end", "turn"},
        Refusal{"", kSyntax, "the instruction is empty", ""},
        Refusal{"   ,, then ;", kSyntax, "the instruction is empty", ""},
        Refusal{"turn left @ the junction", kSyntax, "unexpected character '@'", "@"},
        Refusal{"turn left at the \"gas station\"", kSyntax, "unexpected character '\"'", "\""},
        Refusal{":- not cross_left(1).", kSyntax, "unexpected character '-'", "-"},
        Refusal{"tourner à gauche", kSyntax, "expected a maneuver", "tourner"},
        Refusal{"turn left at the", kSyntax, "ends too early", ""},
        Refusal{"take the second", kSyntax, "expected 'exit', 'left' or 'right'", ""},
        Refusal{"turn left at the bus stop of doom", kSyntax, "expected ',', 'then', 'and' or the end", "of doom"},
        Refusal{"fly to the moon", kSyntax, "expected a maneuver", "fly"}));

TEST(InstructionErrors, UnderlineAtTheColumnsOfTheWords) {
  Result r = compile("Turn left at the next junction, then tunr right");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.underlined[0], "tunr");
  EXPECT_EQ(r.columns[0].first, 38u);
  EXPECT_EQ(r.columns[0].second, 42u);
}

TEST(Instruction, IsCaseInsensitiveAndReadsSeveralLines) {
  EXPECT_EQ(maneuvers("TuRn LeFt At ThE nExT jUnCtIoN"), "left");
  EXPECT_EQ(maneuvers("turn left\nthen go straight\nfinally turn right"), "left,straight,right");
  EXPECT_EQ(compile("% a comment line\nturn left\n% another\nturn right").diagnostics.at(0).diag,
            DiagId::InstructionSyntax);
  EXPECT_EQ(maneuvers("% a comment line\nturn left,\n% another\nturn right"), "left,right");
}

TEST(Instruction, LandmarksAreAnchoredAndPlacedByTheirJunction) {
  auto r = compile("turn left at the first junction, then turn right at the gas station, then go straight");
  ASSERT_TRUE(r.sequence);
  EXPECT_EQ(anchorLandmark(*r.sequence), "gas_station");
  EXPECT_EQ(stepJunction(*r.sequence, 0), 1);
  EXPECT_FALSE(stepJunction(*r.sequence, 1));
  std::string error;
  auto placed = resolveLandmarks(*r.sequence, {{"gas_station", 3}}, &error);
  ASSERT_TRUE(placed) << error;
  EXPECT_EQ(ir::formatManeuverSequence(*placed), "left,straight,right@gas_station,straight");
  EXPECT_FALSE(resolveLandmarks(*r.sequence, {}, &error));
  EXPECT_NE(error.find("does not say at which junction"), std::string::npos);
  EXPECT_FALSE(resolveLandmarks(*r.sequence, {{"gas_station", 1}}, &error));
  EXPECT_NE(error.find("only after junction 1"), std::string::npos);
}

// After a turn the junctions are counted on the new road, as a passenger counts them, unless the turn
// itself was counted from the car ("at the first junction") or the junctions are listed one after
// another ("at the corner, at the next corner, at the third corner").
TEST(Instruction, OrdinalsAfterATurnCountFromIt) {
  auto read = [](const std::string& text) {
    auto r = compile(text);
    return r.sequence ? ir::formatManeuverSequence(*r.sequence) : "refused";
  };
  EXPECT_EQ(read("turn right, then take the second left"), "right,straight,left");
  EXPECT_EQ(read("turn left, then turn right at the third junction"), "left,straight,straight,right");
  EXPECT_EQ(read("turn left, then left again at the second junction"), "left,straight,left");
  EXPECT_EQ(read("turn left, pass the first junction, and turn right at the second one"), "left,straight,right");
  EXPECT_EQ(read("take the first exit at the roundabout, then turn right at the second junction"),
            "exit 1,straight,right");
  EXPECT_EQ(read("turn left at the first junction, then turn right at the third junction"), "left,straight,right");
  EXPECT_EQ(read("go straight at the first junction, then turn right at the second junction"), "straight,right");
  EXPECT_EQ(read("go right at the corner, left at the next corner, and right at the third corner"), "right,left,right");
  EXPECT_EQ(read("turn left at the gas station, then turn right at the third junction"),
            "left@gas_station,straight,straight,right");
  EXPECT_EQ(read("turn left at the second traffic light, then turn right at the second junction"),
            "left#2traffic_light^0,straight,right");
}

// "The second roundabout" is the second junction that is a roundabout, placed by the scenario.
TEST(Instruction, TheSecondRoundaboutCountsRoundabouts) {
  auto r = compile("turn left at the second roundabout, then take the second right");
  ASSERT_TRUE(r.sequence);
  EXPECT_EQ(ir::formatManeuverSequence(*r.sequence), "left#2roundabout^0,straight,right");
  std::string error;
  FeatureJunctions roundabouts{{ir::Feature::Roundabout, {1, 3}}};
  auto placed = resolveLandmarks(*r.sequence, {}, &error, roundabouts);
  ASSERT_TRUE(placed) << error;
  EXPECT_EQ(ir::formatManeuverSequence(*placed), "straight,straight,left,straight,right");
  EXPECT_FALSE(resolveLandmarks(*r.sequence, {}, &error, {{ir::Feature::Roundabout, {2}}}));
  EXPECT_NE(error.find("reports only 1"), std::string::npos) << error;
  // "The first roundabout" stays the next junction, which must be a roundabout (the paper's ID3).
  r = compile("make a U-turn at the first roundabout");
  ASSERT_TRUE(r.sequence);
  EXPECT_EQ(ir::formatManeuverSequence(*r.sequence), "u_turn");
}

TEST(Instruction, LandmarkNamesAreIdentifiersOnly) {
  auto r = compile("turn left at the Gas-Station");
  ASSERT_TRUE(r.sequence);
  EXPECT_EQ(r.sequence->steps[0].landmark, "gas_station");
  r = compile("turn left at the mcdonald's");
  ASSERT_TRUE(r.sequence);
  EXPECT_EQ(r.sequence->steps[0].landmark, "mcdonalds");
}

TEST(Instruction, LimitsAreEnforced) {
  EXPECT_EQ(compile(std::string(20000, 'a')).diagnostics.at(0).diag, DiagId::LimitExceeded);
  std::string many;
  for (int i = 0; i < 70; ++i) many += "turn left, ";
  Result r = compile(many);
  ASSERT_FALSE(r.sequence);
  EXPECT_NE(r.diagnostics.at(0).message.find("too far ahead"), std::string::npos);
}

// The lexer caps numbers at a million; a message never shows the cap as the number written, and
// the limit is one that verification can meet (2^N plans for N junctions).
TEST(Instruction, HugeNumbersAreNotEchoedAsTheCap) {
  Result r = compile("turn left at junction 2147483648");
  ASSERT_FALSE(r.sequence);
  EXPECT_NE(r.diagnostics.at(0).message.find("a million or more"), std::string::npos) << r.diagnostics.at(0).message;
  EXPECT_EQ(r.diagnostics.at(0).message.find("1000000"), std::string::npos) << r.diagnostics.at(0).message;
  r = compile("take exit 4294967297 at the roundabout");
  ASSERT_FALSE(r.sequence);
  EXPECT_EQ(r.diagnostics.at(0).message.find("1000000"), std::string::npos) << r.diagnostics.at(0).message;
  // The 12-junction limit of enumeration is gone (issue 15): the symbolic check verifies 30.
  EXPECT_TRUE(compile("turn left at junction 30").sequence);
  EXPECT_TRUE(compile("turn left at junction 60").sequence);
  r = compile("turn left at junction 61");
  ASSERT_FALSE(r.sequence);
  EXPECT_NE(r.diagnostics.at(0).message.find("junction 61 is too far ahead"), std::string::npos);
}

TEST(Instruction, WordsRoundTrip) {
  for (const char* list : {"left,straight,right", "straight,exit 2,intersection:left", "u_turn,roundabout:any",
                           "roundabout:right,intersection:straight"}) {
    auto sequence = ir::parseManeuverList(list);
    ASSERT_TRUE(sequence);
    std::string words = sequenceToWords(*sequence);
    EXPECT_EQ(maneuvers(words), list) << words;
  }
}

}  // namespace
}  // namespace humanav::frontend
