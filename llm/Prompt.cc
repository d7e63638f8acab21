#include "llm/Prompt.h"

#include <set>

#include "ir/Sort.h"
#include "llm/PromptV1.h"

namespace humanav::llm {
namespace {

// Replaces every {{NAME}} of `values` in `text`, in one pass (a value is never re-scanned, so an
// instruction that contains "{{HANDBOOK}}" stays as written).
std::string fill(std::string_view text, const std::vector<std::pair<std::string_view, std::string>>& values) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t open = text.find("{{", at);
    if (open == std::string_view::npos) break;
    std::size_t close = text.find("}}", open + 2);
    if (close == std::string_view::npos) break;
    std::string_view name = text.substr(open + 2, close - open - 2);
    const std::string* value = nullptr;
    for (const auto& [key, v] : values)
      if (key == name) value = &v;
    out.append(text.substr(at, open - at));
    if (value)
      out += *value;
    else
      out.append(text.substr(open, close + 2 - open));
    at = close + 2;
  }
  out.append(text.substr(at));
  return out;
}

std::string schemaLines(const kb::Schema& schema, ir::PredicateRole role, std::set<ir::Sort>& sorts) {
  std::string out;
  for (const auto& signature : schema.signatures()) {
    if (signature.role != role) continue;
    for (ir::Sort sort : signature.arguments) sorts.insert(sort);
    out += "- " + signature.typed() + ": " + signature.doc + "\n";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

}  // namespace

std::string_view promptDialectName(Dialect target) { return target == Dialect::Clingo ? "clingo" : "DLV"; }

std::vector<ChatMessage> initialMessages(const PromptInput& input) {
  std::string dialect(promptDialectName(input.target));
  std::set<ir::Sort> sorts;
  const kb::Schema& schema = input.schema ? *input.schema : kb::Schema::builtin();
  std::string inputs = schemaLines(schema, ir::PredicateRole::Input, sorts);
  std::string outputs = schemaLines(schema, ir::PredicateRole::Output, sorts);
  std::string sort_lines;
  for (ir::Sort sort : sorts)
    sort_lines += "- " + std::string(ir::sortName(sort)) + ": " + std::string(ir::sortDescription(sort)) + "\n";
  if (!sort_lines.empty()) sort_lines.pop_back();
  std::string handbook(input.handbook);
  while (!handbook.empty() && (handbook.back() == '\n' || handbook.back() == '\r')) handbook.pop_back();
  std::vector<std::pair<std::string_view, std::string>> values = {
      {"DIALECT", dialect},
      {"HANDBOOK", handbook},
      {"SCHEMA_INPUTS", inputs},
      {"SCHEMA_OUTPUTS", outputs},
      {"SORTS", sort_lines},
      {"DIALECT_RULES", std::string(input.target == Dialect::Clingo ? prompt_v1::kClingoRules : prompt_v1::kDlvRules)},
      {"INSTRUCTION", input.instruction},
      {"HORIZON", std::to_string(input.horizon)},
  };
  return {{"system", fill(prompt_v1::kSystem, values)}, {"user", fill(prompt_v1::kUser, values)}};
}

std::string repairMessage(const RepairFeedback& feedback, Dialect target) {
  std::string diagnostics;
  if (feedback.diagnostics.is_array())
    for (const auto& d : feedback.diagnostics) diagnostics += d.dump() + "\n";
  if (diagnostics.empty())
    diagnostics = std::string(prompt_v1::kNoDiagnostics);
  else
    diagnostics.pop_back();
  std::string repaired = feedback.repaired.empty()
                             ? std::string(prompt_v1::kNoRepair)
                             : fill(prompt_v1::kRepairedProgram,
                                    {{"PROGRAM", feedback.repaired + (feedback.repaired.back() == '\n' ? "" : "\n")}});
  std::vector<std::pair<std::string_view, std::string>> values = {
      {"DIALECT", std::string(promptDialectName(target))},
      {"VERDICT", feedback.verdict},
      {"SUMMARY", feedback.summary},
      {"DIAGNOSTICS", diagnostics},
      {"COUNTEREXAMPLE",
       feedback.counterexample.empty() ? std::string(prompt_v1::kNoCounterexample) : feedback.counterexample},
      {"REPAIRED", repaired},
  };
  return fill(prompt_v1::kRepair, values);
}

}  // namespace humanav::llm
