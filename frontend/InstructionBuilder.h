// The instruction compiler's second half (internal to frontend/): places each parsed clause on a
// junction and refuses what cannot be driven. See frontend/Instruction.h for the meaning.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frontend/Instruction.h"

namespace humanav::frontend::instruction {

// Which junction an anchor names.
struct Target {
  enum Kind { Next, Nth, Same, Count, FirstCount, Landmark } kind = Next;
  int n = 0;  // Nth: junction n from the car; Count: n junctions from the previous step; FirstCount: junctions 1..n
  ir::JunctionKind junction = ir::JunctionKind::Unknown;
  std::string landmark;  // an identifier: lower-case words joined by '_'
  SourceRange range;
};

struct Anchor {
  enum Relation { At, After } relation = At;
  bool past = false;  // written "past" or "beyond" (not "after")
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
  int count = 0;  // "for three junctions"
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
  std::optional<ir::ManeuverSequence> finish(SourceRange whole);

 private:
  bool place(const Target& target, ir::ManeuverStep step, SourceRange anchor_range, bool explicit_anchor);
  bool pass(const Target& target, SourceRange range);
  bool passTo(int junction, SourceRange range);  // absolute
  void pushStraight(SourceRange range);
  bool checkJunction(int n, SourceRange range);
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
};

}  // namespace humanav::frontend::instruction
