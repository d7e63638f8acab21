// `eval --report FILE.html`: the paper's table per instruction and model as one self-contained
// HTML page (no script, nothing fetched), each row's verdict as written and after the repairs, and,
// on demand (an HTML <details>, no script), the counterexample and missing plans drawn beside the
// intended one (planner/PlanPicture.h). Built from renderEvalJson's document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace humanav::cli {

std::string renderEvalHtml(const nlohmann::ordered_json& eval_document, const std::string& command);

}  // namespace humanav::cli
