// The reader's clause parser (frontend/nl/): one action clause, a maneuver with its anchors before
// or after it ("at the second light turn left", "take the first right after the church", "then a
// right", "another left at the one after that", "turn left twice"), handed to the IrBuilder.
#pragma once

#include <vector>

#include "frontend/nl/Instruction.h"
#include "frontend/nl/IrBuilder.h"
#include "frontend/nl/Lexer.h"

namespace humanav::frontend::instruction {

// What earlier clauses said that a later one refers to: "the third one", "at the third" count what
// was counted last.
struct ClauseContext {
  ir::Feature last_feature = ir::Feature::None;
  ir::JunctionKind last_kind = ir::JunctionKind::Unknown;
  bool after_leaving = false;  // the clause before left a car park: a bare turn is out of it, not at a junction
  ReadingReport* report = nullptr;
};

// Parses `tokens` (one clause; the last token is End) into the builder. False after an error
// (reported).
bool parseActionClause(const std::vector<Token>& tokens, FileId file, DiagnosticEngine& diagnostics, Builder& builder,
                       ClauseContext& context);

}  // namespace humanav::frontend::instruction
