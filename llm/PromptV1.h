// The wording of prompt v1 (llm/PromptV1.cc), declared once for the file that defines it and for
// llm/Prompt.cc, which fills its placeholders.
#pragma once

#include <string_view>

namespace humanav::llm::prompt_v1 {

extern const std::string_view kSystem;
extern const std::string_view kUser;
extern const std::string_view kDlvRules;
extern const std::string_view kClingoRules;
extern const std::string_view kRepair;
extern const std::string_view kNoDiagnostics;
extern const std::string_view kNoCounterexample;
extern const std::string_view kNoRepair;
extern const std::string_view kRepairedProgram;

}  // namespace humanav::llm::prompt_v1
