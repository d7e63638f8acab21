// The prompt of the LLM path, built from the knowledge base as the paper built it: the handbook's
// rules, the predicate schema with its sorts, the rules of the target dialect and the instruction.
// The wording lives in one versioned file (llm/PromptV1.cc); this builds the messages from it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "ir/Dialect.h"
#include "kb/Schema.h"
#include "llm/ChatClient.h"

namespace humanav::llm {

// The version of the wording; transcripts record it.
inline constexpr std::string_view kPromptVersion = "v1";

struct PromptInput {
  std::string_view handbook;           // the handbook's text (kb::handbookText() or the --kb file)
  const kb::Schema* schema = nullptr;  // the predicates and their sorts (kb::Schema::builtin())
  Dialect target = Dialect::Dlv;       // Dlv or Clingo
  std::string instruction;
  int horizon = 3;
};

// The system and the first user message.
std::vector<ChatMessage> initialMessages(const PromptInput& input);

// What the repair loop tells the model after a round that was not correct.
struct RepairFeedback {
  std::string verdict;                 // "under-constrained", "not valid syntax", ...
  std::string summary;                 // one sentence
  nlohmann::ordered_json diagnostics;  // array of {"id", "message", "text", "fixit"}
  std::string counterexample;          // a plan in words, with what it shows; may be empty
  std::string repaired;                // the program after humanav's repairs; may be empty
};

// The user message of a repair round.
std::string repairMessage(const RepairFeedback& feedback, Dialect target);

// The dialect as the prompt names it ("DLV", "clingo").
std::string_view promptDialectName(Dialect target);

}  // namespace humanav::llm
