// The reader (frontend/nl/): driving directions in plain English, as people give them ("head to the
// corner and make a right, then left at the second light"), read into the Maneuver IR
// (ir/Maneuver.h). A compiler of its own: Lexer (tokens), Lexicon (the vocabulary), ClauseSplitter
// (clauses and their kind: action, orientation, road following, description, arrival), ClauseParser
// (one clause: a maneuver and its anchors), IrBuilder (places each step on a junction or on a counted
// junction feature), Reader (the driver). docs/instructions.md gives the grammar and the meaning of
// every anchor. The backend lowers the IR to constraints
// (backend/ManeuverLowering.h); nothing of the user's text reaches program text except landmark
// names, which are checked to be identifiers of the landmark sort.
//
// Meaning, in short: every step happens at one junction. "At the Nth junction" counts junctions
// from the car (1 = the next one); junctions that the instruction passes over ("after the first
// junction", "past two junctions", "skip the first junction", "for three junctions") are crossed
// straight on, as the paper's ID2 reads "turn right after the first junction". A kind word at the
// junction of a maneuver ("at the next intersection") requires that kind; on junctions that are only
// passed it counts them without requiring the kind (the paper's gas-station story: the first
// intersection turned out to be a roundabout). "At the gas station" anchors a step at the junction
// where that landmark is reported; the junctions before it are crossed straight on.
//
// Errors: [instruction-syntax] underlines the words not understood and says what was expected;
// [instruction-refused] refuses an instruction that is impossible ("the zeroth junction", two
// maneuvers at one junction) or ambiguous ("keep left"), with the reason. Never a guessed plan.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Diagnostic.h"
#include "ir/Maneuver.h"

namespace humanav::frontend {

struct InstructionLimits {
  std::size_t max_bytes = std::size_t{16} * 1024;  // longer text is refused ([limit-exceeded])
  // No step beyond this junction. Verification is symbolic (no enumeration of the 2^N realisations
  // of N junctions of unknown kind: docs/PERFORMANCE.md), and verify checks routes of up to 64
  // junctions; 60 leaves room for the junctions a bound adds past the last one named.
  int max_junctions = 60;
};

// Compiles the whole buffer `file` (lines starting with '%' are comments). Returns nullopt after
// reporting at least one error.
std::optional<ir::ManeuverSequence> compileInstruction(FileId file, const SourceManager& sources,
                                                       DiagnosticEngine& diagnostics,
                                                       const InstructionLimits& limits = {});

// What the reader left out of an instruction, so that a person can check it in one look: every span
// it did not use (a description, an orientation, road following, a street name) and why.
struct UnusedSpan {
  std::string text;
  SourceRange range;
  std::string why;
};
struct ReadingReport {
  std::vector<UnusedSpan> unused;
};

// As compileInstruction, and fills `report` with the spans it did not use.
std::optional<ir::ManeuverSequence> readInstruction(FileId file, const SourceManager& sources,
                                                    DiagnosticEngine& diagnostics, ReadingReport& report,
                                                    const InstructionLimits& limits = {});

// Where step `index` happens: its junction counted from the car, or nullopt when it is placed
// relative to a landmark whose junction is not known yet.
std::optional<int> stepJunction(const ir::ManeuverSequence& sequence, std::size_t index);
// The landmark the sequence is anchored to (empty when it has none).
std::string anchorLandmark(const ir::ManeuverSequence& sequence);
// Whether some step is placed by a scenario (a landmark, or a counted junction feature).
bool needsPlacement(const ir::ManeuverSequence& sequence);
// The number of junctions the sequence covers when every step has a known junction.
std::optional<int> sequenceJunctions(const ir::ManeuverSequence& sequence);

// The sequence with every step at its junction from the car, given the junction of each landmark
// (from a scenario). Junctions before a landmark anchor are crossed straight on; each sighting's
// `after_step` becomes the junction of its step. nullopt (and
// `error`) when the landmark's junction is not given or comes too early.
// The junctions (ascending) where the scenario reports each feature.
using FeatureJunctions = std::map<ir::Feature, std::vector<int>>;
std::optional<ir::ManeuverSequence> resolveLandmarks(const ir::ManeuverSequence& sequence,
                                                     const std::map<std::string, int>& landmark_junction,
                                                     std::string* error = nullptr,
                                                     const FeatureJunctions& features = {},
                                                     const std::map<int, ir::JunctionKind>& kinds = {});

// The sequence in words that compileInstruction reads back to the same sequence (positional
// sequences, as `describe` produces them): "turn left at the first junction, then go straight"; a
// step at a landmark or a counted feature by it ("then turn left at the second traffic light": the
// ordinal counts from the last turn, or from the car).
std::string sequenceToWords(const ir::ManeuverSequence& sequence);
// "traffic light", "stop sign", "T-junction", "roundabout".
std::string featureWords(ir::Feature feature);

// "first", "second", ... ("21st" past the words).
std::string ordinalWord(int n);

}  // namespace humanav::frontend
