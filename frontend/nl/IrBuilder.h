// The instruction compiler's second half (internal to frontend/): places each parsed clause on a
// junction and refuses what cannot be driven. See frontend/nl/Instruction.h for the meaning.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frontend/nl/Instruction.h"
#include "ir/Maneuver.h"

namespace humanav::frontend::instruction {

// The maneuver in words ("turn left", "take the second exit"), for messages and describe.
std::string actionWords(const ir::ManeuverStep& step);

// Which junction an anchor names.
struct Target {
  // Relative: the n-th junction after the previous step ("the junction after next": 2).
  enum Kind { Next, Nth, Same, Count, FirstCount, Landmark, Relative } kind = Next;
  int n = 0;  // Nth: junction n from the car; Count: n junctions from the previous step; FirstCount: junctions 1..n
  ir::JunctionKind junction = ir::JunctionKind::Unknown;
  // Counted junctions with a feature ("the second light"): Nth counts them since the last turn,
  // Next/Relative/Count after the previous step.
  ir::Feature feature = ir::Feature::None;
  std::string landmark;  // an identifier: lower-case words joined by '_'
  SourceRange range;
};

struct Anchor {
  // Until: "keep going until the T-junction", "head to the corner": the next maneuver is there.
  enum Relation { At, After, Until } relation = At;
  bool past = false;     // written "past" or "beyond" (not "after")
  bool at_each = false;  // "straight on at the next two roundabouts": each passed junction has the kind
  Target target;
  SourceRange range;
};

// One clause's maneuver words.
struct Phrase {
  bool matched = false;
  ir::Action action = ir::Action::Straight;
  std::optional<int> exit;
  SourceRange exit_range;
  int counted = 0;  // "take the second left": the n-th junction from the previous step
  SourceRange counted_range;
  bool skip = false;  // "skip ...", "pass ...", "go past ..."
  bool stop = false;
  std::string stop_landmark;  // "stop in front of the pharmacy"
  int repeat = 1;             // "turn left twice"
  int blocks = 0;             // "go two blocks": the next maneuver at the second junction
  bool along = false;         // "go down this road", "head to ...": driving on, the place said by an anchor
  int count = 0;              // "for three junctions"
  SourceRange count_range;
  SourceRange range;         // the maneuver words
  SourceRange clause_range;  // the whole clause
};

class Builder {
 public:
  Builder(FileId file, DiagnosticEngine& diagnostics, const InstructionLimits& limits)
      : diagnostics_(diagnostics), limits_(limits) {
    (void)file;  // ranges come with the tokens
  }

  // Adds one clause; false after refusing it (reported).
  bool add(const Phrase& phrase, const std::vector<Anchor>& anchors);
  // Reports [instruction-refused] with the reason.
  void refuse(SourceRange range, const std::string& reason);
  // "head to the corner", "keep going until the lights": where the next maneuver is.
  bool approach(const Anchor& anchor);
  // A landmark the instruction says the car will see (at the last step's junction, or on the road after it).
  void sight(const std::string& landmark, bool between, SourceRange range);
  // "stop", "you have arrived": the drive ends after the last step.
  bool stopHere(SourceRange range, const std::string& landmark);
  bool hasSteps() const { return !steps_.empty(); }
  bool hasPending() const { return pending_.has_value(); }
  // The last maneuver ("and the one after": the same again).
  std::optional<ir::Action> lastAction() const {
    if (steps_.empty()) return std::nullopt;
    return steps_.back().action;
  }
  std::optional<ir::ManeuverSequence> finish(SourceRange whole);

 private:
  bool addPlaced(const Phrase& phrase, const std::vector<Anchor>& anchors);
  bool place(const Target& said, ir::ManeuverStep step, SourceRange anchor_range, bool explicit_anchor);
  bool pass(const Target& said, SourceRange range, bool require_kind = false);
  // The target as counted from the car: "the second roundabout" counts roundabouts; an ordinal after
  // a turn counts from the turn's junction (`shifted`).
  Target counted(const Target& said, bool* shifted = nullptr) const;
  bool passTo(int junction, SourceRange range);  // absolute
  void pushStraight(SourceRange range);
  bool checkJunction(int n, SourceRange range);
  bool placeFeature(const Target& target, const ir::ManeuverStep& step, SourceRange where);
  bool passFeature(const Target& target, SourceRange range);
  void pushFeature(ir::Feature feature, int n, ir::Action action, SourceRange range);
  std::string describeLast() const;

  DiagnosticEngine& diagnostics_;
  InstructionLimits limits_;
  std::vector<ir::ManeuverStep> steps_;
  std::vector<std::string> words_;  // what each step was called, for messages
  int cur_ = 0;                     // junction of the last step (or offset past the landmark's junction)
  bool landmark_mode_ = false;      // cur_ counts from the landmark's junction
  std::string landmark_;
  bool stopped_ = false;
  bool failed_ = false;
  std::string phrase_words_;
  bool relative_ = false;          // after a feature step: junctions are not counted from the car
  int origin_step_ = 0;            // counted features start after the junction of this step (0: the car)
  bool enumerating_ = false;       // the last feature step was an ordinal ("at the first light")
  int turn_junction_ = 0;          // the junction of the last turn (0: none yet)
  bool turn_by_ordinal_ = false;   // that turn was placed by an ordinal from the car ("at the first junction")
  int explicit_chain_ = 0;         // steps in a row placed at a junction named from the car
  std::optional<Anchor> pending_;  // "until the T-junction", waiting for its maneuver
  std::vector<ir::Sighting> sightings_;
  ir::StopPoint stop_;
};

}  // namespace humanav::frontend::instruction
