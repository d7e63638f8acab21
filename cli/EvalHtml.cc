#include "cli/EvalHtml.h"

#include "ir/Maneuver.h"
#include "planner/HtmlReport.h"
#include "planner/PlanPicture.h"

namespace humanav::cli {

namespace {

using Json = nlohmann::ordered_json;
using planner::htmlEscape;

std::string text(const Json& value) {
  if (value.is_null()) return "\xE2\x80\x94";
  if (value.is_boolean()) return value.get<bool>() ? "\xE2\x9C\x93" : "\xE2\x9C\x97";  // ✓ ✗
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

const Json& at(const Json& object, const char* key) {
  static const Json kNull;
  return object.is_object() && object.contains(key) ? object[key] : kNull;
}

// "✓", or "✗ wrong": the verdict after the mark when it is not correct.
std::string semantic(const Json& assessed) {
  std::string mark = text(at(assessed, "semantic_correct"));
  const Json& verdict = at(assessed, "verdict");
  if (at(assessed, "semantic_correct") == Json(false) && verdict.is_string()) mark += " " + verdict.get<std::string>();
  return mark;
}

std::string diagnosticIds(const Json& assessed) {
  std::string ids;
  // The rows list ids (llm::evalRowToJson); a full diagnostic object is read for its id too.
  for (const auto& d : at(assessed, "diagnostics")) {
    std::string id = d.is_string() ? d.get<std::string>() : text(at(d, "id"));
    ids += (ids.empty() ? "" : ", ") + id;
  }
  return ids.empty() ? "\xE2\x80\x94" : ids;
}

// The pictures of one row (its reply as written and repaired), or "" when it has no plan to draw.
std::string pictures(const Json& row, int& counter) {
  std::string out;
  std::optional<ir::ManeuverSequence> expected;
  if (at(row, "expected").is_string()) expected = ir::parseManeuverList(row["expected"].get<std::string>(), nullptr);
  for (const char* side : {"reply", "repaired"}) {
    const Json& assessed = at(at(row, "assessment"), side);
    auto counterexample = planner::planFromJson(at(assessed, "counterexample"));
    auto missing = planner::planFromJson(at(assessed, "missing"));
    if (!counterexample && !missing) continue;
    std::vector<planner::PlanPanel> panels;
    if (counterexample && expected)
      panels.push_back({"intended: the expected sequence over the same junctions",
                        planner::intendedPlanLike(*counterexample, *expected, planner::Traffic::Right)});
    if (counterexample) panels.push_back({"counterexample (admitted, breaks the sequence)", *counterexample});
    if (missing) panels.push_back({"missing (intended, excluded)", *missing});
    planner::PictureOptions options;
    options.xml_declaration = false;
    options.title = std::string(side == std::string("reply") ? "as written" : "after the repairs") + ": " +
                    text(at(assessed, "verdict"));
    options.id = "hv" + std::to_string(++counter);
    out += "<div class=\"picture\">" + planner::plansToSvg(panels, options) + "</div>\n";
  }
  return out;
}

}  // namespace

std::string renderEvalHtml(const Json& document, const std::string& command) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
      "img-src data:\">\n<title>humanav eval</title>\n<style>\n"
      "body{font-family:sans-serif;margin:1.5em;color:#111}h2{font-size:1.15em;margin-top:1.6em;"
      "border-bottom:1px solid #999}\ntable{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .5em;"
      "text-align:left;vertical-align:top}\n.picture svg{max-width:100%;height:auto}summary{cursor:pointer}\n"
      "</style>\n</head>\n<body>\n<h1>humanav eval</h1>\n";
  out += "<p>command: <code>" + htmlEscape(command) + "</code></p>\n";
  out += "<p>suite: <code>" + htmlEscape(text(at(document, "suite"))) +
         "</code>, replies: " + htmlEscape(text(at(document, "source"))) + " <code>" +
         htmlEscape(text(at(document, "responses"))) + "</code></p>\n";
  int counter = 0;
  for (const auto& instruction : at(document, "instructions")) {
    std::string id = text(at(instruction, "id"));
    out += "<h2>" + htmlEscape(id) + ": " + htmlEscape(text(at(instruction, "instruction"))) + "</h2>\n";
    out += "<p>expected: <code>" + htmlEscape(text(at(instruction, "expected"))) + "</code></p>\n";
    out +=
        "<table class=\"eval\">\n<tr><th>Model</th><th>Syntax</th><th>Semantic</th><th>Lines</th>"
        "<th>Syntax (repaired)</th><th>Semantic (repaired)</th><th>Lines (repaired)</th><th>Rounds</th>"
        "<th>Diagnostics</th><th>Plans</th></tr>\n";
    for (const auto& row : at(document, "rows")) {
      if (text(at(row, "id")) != id) continue;
      const Json& before = at(row, "before");
      const Json& after = at(row, "after");
      out += "<tr class=\"row\"><td>" + htmlEscape(text(at(row, "model"))) + "</td>";
      if (at(row, "status") != Json("assessed")) {
        out += "<td colspan=\"8\">" + htmlEscape(text(at(row, "status"))) + ": " +
               htmlEscape(text(at(row, "message"))) + "</td><td></td></tr>\n";
        continue;
      }
      out += "<td>" + htmlEscape(text(at(before, "syntax_valid"))) + "</td><td>" + htmlEscape(semantic(before)) +
             "</td><td>" + htmlEscape(text(at(before, "lines"))) + "</td><td>" +
             htmlEscape(text(at(after, "syntax_valid"))) + "</td><td>" + htmlEscape(semantic(after)) + "</td><td>" +
             htmlEscape(text(at(after, "lines"))) + "</td><td>" + htmlEscape(text(at(row, "rounds"))) + "</td><td>" +
             htmlEscape(diagnosticIds(before)) + "</td><td>";
      std::string drawn = pictures(row, counter);
      if (!drawn.empty()) out += "<details><summary>show the plans</summary>\n" + drawn + "</details>";
      out += "</td></tr>\n";
    }
    out += "</table>\n";
  }
  out += "<h2>Summary per model</h2>\n<table class=\"summary\">\n<tr>";
  const Json& summary = at(document, "summary");
  std::vector<std::string> keys;
  if (summary.is_array() && !summary.empty() && summary[0].is_object())
    for (const auto& [key, value] : summary[0].items()) keys.push_back(key);
  for (const auto& key : keys) out += "<th>" + htmlEscape(key) + "</th>";
  out += "</tr>\n";
  for (const auto& entry : summary) {
    out += "<tr>";
    for (const auto& key : keys) out += "<td>" + htmlEscape(text(at(entry, key.c_str()))) + "</td>";
    out += "</tr>\n";
  }
  out += "</table>\n</body>\n</html>\n";
  return out;
}

}  // namespace humanav::cli
