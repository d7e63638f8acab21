// The tables of `humanav eval`: the paper's Tables II-IV in markdown, one CSV row per reply, or
// the whole run as JSON, each with a summary per model. The rows are llm::evalRowToJson objects.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "llm/Eval.h"

namespace humanav::cli {

// Where the rows' replies came from, for the reports.
struct ReplyOrigin {
  std::string kind = "recorded";  // "recorded", "llm" or "replay"
  std::string where;              // DIR, the URL or the transcript
  int rounds = 0;                 // the repair loop's (llm, replay)
  std::string dialect;            // the dialect asked for (llm, replay)
  std::string transcript;         // --transcript FILE, or empty
};

std::string renderEvalMarkdown(const llm::Suite& suite, const std::vector<nlohmann::ordered_json>& rows,
                               const std::string& suite_path, const ReplyOrigin& origin);
std::string renderEvalCsv(const std::vector<nlohmann::ordered_json>& rows);
std::string renderEvalJson(const llm::Suite& suite, const std::vector<nlohmann::ordered_json>& rows,
                           const std::vector<std::string>& models, const std::string& suite_path,
                           const ReplyOrigin& origin);

}  // namespace humanav::cli
