// The tables of `humanav eval`, written from its rows (one llm::evalRowToJson object per
// instruction and model, in suite order): the paper's markdown tables (its Tables II-IV), one CSV
// row per reply, or one JSON document; each ends with, or holds, the summary per model.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "llm/Eval.h"

namespace humanav::cli {

// A section per instruction with a row per model, then the summary per model.
std::string renderEvalMarkdown(const llm::Suite& suite, const std::vector<nlohmann::ordered_json>& rows,
                               const std::string& suite_path, const std::string& dir);
// RFC 4180: a header line, one line per row, CRLF line ends.
std::string renderEvalCsv(const std::vector<nlohmann::ordered_json>& rows);
// {"suite", "responses", "source", "models", "instructions", "rows", "summary"}.
std::string renderEvalJson(const llm::Suite& suite, const std::vector<nlohmann::ordered_json>& rows,
                           const std::vector<std::string>& models, const std::string& suite_path,
                           const std::string& dir);

}  // namespace humanav::cli
