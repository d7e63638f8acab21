#include "planner/HtmlReport.h"

#include "ir/Diagnostic.h"
#include "planner/Svg.h"

namespace humanav::planner {

using Json = nlohmann::ordered_json;

std::string htmlEscape(std::string_view text) {
  // The same escaping as XML (planner/Svg.h): HTML text and quoted attributes need no more.
  return xmlEscape(text);
}

std::optional<Plan> planFromJson(const Json& json) {
  if (!json.is_object() || !json.contains("steps") || !json["steps"].is_array()) return std::nullopt;
  Plan plan;
  for (const auto& s : json["steps"]) {
    if (!s.is_object() || !s.contains("step") || !s["step"].is_number_integer()) return std::nullopt;
    PlanStep step;
    step.step = s["step"].get<int>();
    if (s.contains("junction") && s["junction"].is_string())
      step.junction = ir::parseJunctionKind(s["junction"].get<std::string>()).value_or(ir::JunctionKind::Unknown);
    if (s.contains("maneuver") && s["maneuver"].is_string()) {
      std::string word = s["maneuver"].get<std::string>();
      if (word == "left") step.maneuver = ir::Action::Left;
      if (word == "straight") step.maneuver = ir::Action::Straight;
      if (word == "right") step.maneuver = ir::Action::Right;
      if (word == "u_turn") step.maneuver = ir::Action::UTurn;
    }
    if (s.contains("exit") && s["exit"].is_number_integer()) step.exit = s["exit"].get<int>();
    if (s.contains("detour") && s["detour"].is_boolean()) step.detour = s["detour"].get<bool>();
    if (s.contains("landmarks") && s["landmarks"].is_array())
      for (const auto& l : s["landmarks"])
        if (l.is_string()) step.landmarks.push_back(l.get<std::string>());
    plan.detour = plan.detour || step.detour;
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

Plan intendedPlanLike(const Plan& like, const ir::ManeuverSequence& expected, Traffic traffic) {
  Plan plan;
  for (std::size_t i = 0; i < like.steps.size(); ++i) {
    PlanStep step;
    step.step = like.steps[i].step;
    step.junction = like.steps[i].junction;
    step.landmarks = like.steps[i].landmarks;
    if (i < expected.steps.size()) {
      const ir::ManeuverStep& want = expected.steps[i];
      if (want.junction != ir::JunctionKind::Unknown) step.junction = want.junction;
      std::optional<int> exit;
      switch (want.action) {
        case ir::Action::Left: step.maneuver = ir::Action::Left; break;
        case ir::Action::Straight: step.maneuver = ir::Action::Straight; break;
        case ir::Action::Right: step.maneuver = ir::Action::Right; break;
        case ir::Action::UTurn: step.maneuver = ir::Action::UTurn; break;
        case ir::Action::Exit:
          step.junction = ir::JunctionKind::Roundabout;
          exit = want.exit;
          break;
        case ir::Action::Any:
          step.maneuver = like.steps[i].maneuver;
          step.exit = like.steps[i].exit;
          break;
      }
      if (want.action == ir::Action::Exit && exit) {
        // exit_direction/3 of the handbook.
        const bool left = traffic == Traffic::Left;
        switch (*exit) {
          case 1: step.maneuver = left ? ir::Action::Left : ir::Action::Right; break;
          case 2: step.maneuver = ir::Action::Straight; break;
          case 3: step.maneuver = left ? ir::Action::Right : ir::Action::Left; break;
          default: step.maneuver = ir::Action::UTurn; break;
        }
        step.exit = exit;
      } else if (want.action != ir::Action::Any && step.junction == ir::JunctionKind::Roundabout && step.maneuver) {
        const bool left = traffic == Traffic::Left;
        switch (*step.maneuver) {
          case ir::Action::Left: step.exit = left ? 1 : 3; break;
          case ir::Action::Straight: step.exit = 2; break;
          case ir::Action::Right: step.exit = left ? 3 : 1; break;
          default: step.exit = 4; break;
        }
      }
    } else {
      step.maneuver = like.steps[i].maneuver;
      step.exit = like.steps[i].exit;
      step.detour = like.steps[i].detour;
    }
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

namespace {

constexpr int kMaxDepth = 16;

std::string scalarText(const Json& value) {
  if (value.is_null()) return "\xE2\x80\x94";  // an em dash: nothing
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

class HtmlWriter {
 public:
  explicit HtmlWriter(const ReportInput& input) : input_(input) {}

  std::string write() {
    out_ += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    // Nothing may be fetched: no script, no connection, images only inline.
    out_ +=
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
        "img-src data:\">\n";
    out_ += "<title>" + htmlEscape(input_.title) + "</title>\n";
    out_ +=
        "<style>\n"
        "body{font-family:sans-serif;margin:1.5em;color:#111;max-width:1200px}\n"
        "h1{font-size:1.4em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #999}\n"
        "table{border-collapse:collapse;margin:.4em 0}td,th{border:1px solid #bbb;padding:.25em .6em;"
        "text-align:left;vertical-align:top}\n"
        ".passed{font-weight:bold}.failed{font-weight:bold;text-decoration:underline}.skipped{font-style:italic}\n"
        "pre{background:#f5f5f5;padding:.4em;overflow-x:auto}code{font-family:monospace}\n"
        ".error{border-left:4px solid #b71c1c;padding-left:.6em}.warning{border-left:4px dashed #8d6e00;"
        "padding-left:.6em}.note{border-left:4px dotted #555;padding-left:.6em}\n"
        ".picture svg{max-width:100%;height:auto}\n"
        "</style>\n</head>\n<body>\n";
    out_ += "<h1>" + htmlEscape(input_.title) + ": <span class=\"" + std::string(input_.passed ? "passed" : "failed") +
            "\">" + (input_.passed ? "passed" : "FAILED") + "</span></h1>\n";
    if (!input_.command.empty()) out_ += "<p>command: <code>" + htmlEscape(input_.command) + "</code></p>\n";
    writeStages();
    writePlans();
    writeDiagnostics();
    for (const auto& stage : input_.stages)
      if (stage.is_object() && stage.contains("detail") && !stage["detail"].is_null()) writeStageDetail(stage);
    out_ += "</body>\n</html>\n";
    return std::move(out_);
  }

 private:
  void writeStages() {
    out_ += "<h2>Stages</h2>\n<table class=\"stages\">\n<tr><th>stage</th><th>result</th><th>summary</th></tr>\n";
    for (const auto& stage : input_.stages) {
      if (!stage.is_object()) continue;
      bool skipped = stage.value("skipped", false);
      bool passed = stage.value("passed", false);
      std::string status = skipped ? "skipped" : passed ? "passed" : "failed";
      std::string word = skipped ? "not run" : passed ? "\xE2\x9C\x93 passed" : "\xE2\x9C\x97 FAILED";
      out_ += "<tr class=\"stage\"><td>" + htmlEscape(scalarText(stage.value("name", Json()))) + "</td><td class=\"" +
              status + "\">" + htmlEscape(word) + "</td><td>" + htmlEscape(scalarText(stage.value("summary", Json()))) +
              "</td></tr>\n";
    }
    out_ += "</table>\n";
  }

  void writeDiagnostics() {
    out_ += "<h2>Diagnostics</h2>\n";
    if (!input_.diagnostics.is_array() || input_.diagnostics.empty()) {
      out_ += "<p>none</p>\n";
      return;
    }
    for (const auto& d : input_.diagnostics) {
      if (!d.is_object()) continue;
      std::string severity = scalarText(d.value("severity", Json("error")));
      std::string css = severity == "error" || severity == "fatal" ? "error"
                        : severity == "warning"                    ? "warning"
                                                                   : "note";
      std::string file = d.contains("file") && d["file"].is_string() ? d["file"].get<std::string>() : "";
      int line = d.contains("line") && d["line"].is_number_integer() ? d["line"].get<int>() : 0;
      int column = d.contains("column") && d["column"].is_number_integer() ? d["column"].get<int>() : 0;
      std::string id = scalarText(d.value("id", Json("")));
      std::string where = file;
      if (line > 0) where += ":" + std::to_string(line);
      if (column > 0) where += ":" + std::to_string(column);
      out_ += "<div class=\"diagnostic " + css + "\">\n<p><code>" + htmlEscape(where) + "</code> <b>" +
              htmlEscape(severity) + "</b>: " + htmlEscape(scalarText(d.value("message", Json("")))) + " [<code>" +
              htmlEscape(id) + "</code>, docs/diagnostics/" + htmlEscape(id) + ".md]</p>\n";
      if (line > 0 && input_.source_line) {
        if (auto text = input_.source_line(file, line)) {
          std::string caret;
          if (column > 0) caret = "\n" + std::string(std::to_string(line).size() + 3 + column - 1, ' ') + "^";
          out_ += "<pre class=\"source\">" + htmlEscape(std::to_string(line) + " | " + *text + caret) + "</pre>\n";
        }
      }
      if (d.contains("notes") && d["notes"].is_array())
        for (const auto& note : d["notes"])
          if (note.is_object())
            out_ += "<p>note: " + htmlEscape(scalarText(note.value("message", Json("")))) + "</p>\n";
      if (d.contains("fixits") && d["fixits"].is_array())
        for (const auto& fix : d["fixits"])
          if (fix.is_object()) {
            std::string replacement = scalarText(fix.value("replacement", Json("")));
            bool insert = fix.value("line", Json()) == fix.value("end_line", Json()) &&
                          fix.value("column", Json()) == fix.value("end_column", Json());
            std::string at = scalarText(fix.value("line", Json())) + ":" + scalarText(fix.value("column", Json()));
            out_ += "<p>fix-it: " +
                    std::string(insert                ? "insert "
                                : replacement.empty() ? "delete"
                                                      : "replace with ") +
                    (replacement.empty() ? "" : "<code>" + htmlEscape(replacement) + "</code>") + " at " +
                    htmlEscape(at) + "</p>\n";
          }
      out_ += "</div>\n";
    }
  }

  // The verdicts' plans first: what the car would do, beside what was intended.
  void writePlans() {
    std::size_t before = out_.size();
    out_ += "<h2>What the car would do</h2>\n";
    std::size_t heading = out_.size();
    for (const auto& stage : input_.stages) {
      if (!stage.is_object() || !stage.contains("detail")) continue;
      const Json& detail = stage["detail"];
      if (detail.is_array()) {
        for (const auto& entry : detail)
          if (entry.is_object() && entry.contains("verdict")) writePictures(entry);
      } else if (detail.is_object() && detail.contains("verdict")) {
        writePictures(detail);
      }
    }
    if (out_.size() == heading) out_.resize(before);
  }

  void writeStageDetail(const Json& stage) {
    out_ += "<h2>Stage " + htmlEscape(scalarText(stage.value("name", Json()))) + "</h2>\n";
    const Json& detail = stage["detail"];
    if (detail.is_array()) {
      for (const auto& entry : detail) writeEntry(entry);
    } else {
      writeEntry(detail);
    }
  }

  // One result (a verify result, a scenario's consistency, ...): pictures first, then every field.
  void writeEntry(const Json& entry) {
    if (!entry.is_object()) {
      writeValue(entry, 0);
      return;
    }
    if (entry.contains("scope")) {
      out_ += "<h3>Scope of the proof</h3>\n";
      writeValue(entry["scope"], 0);
    }
    writeValue(entry, 0);
  }

  void writePictures(const Json& entry) {
    std::optional<Plan> counterexample =
        entry.contains("counterexample") ? planFromJson(entry["counterexample"]) : std::nullopt;
    std::optional<Plan> missing = entry.contains("missing") ? planFromJson(entry["missing"]) : std::nullopt;
    if (!counterexample && !missing) return;
    std::vector<PlanPanel> panels;
    if (counterexample && input_.expected)
      panels.push_back({"intended: the expected sequence over the same junctions",
                        intendedPlanLike(*counterexample, *input_.expected, input_.picture.traffic)});
    if (counterexample) panels.push_back({"counterexample (admitted, breaks the sequence)", *counterexample});
    if (missing) panels.push_back({"missing (intended, excluded by the constraints)", *missing});
    PictureOptions options = input_.picture;
    options.xml_declaration = false;
    options.title = "verdict: " + scalarText(entry["verdict"]) +
                    (entry.contains("scenario") && entry["scenario"].is_string()
                         ? " (scenario " + entry["scenario"].get<std::string>() + ")"
                         : std::string());
    options.id = "hv" + std::to_string(++pictures_);
    out_ += "<div class=\"picture\">\n" + plansToSvg(panels, options) + "</div>\n";
  }

  void writeValue(const Json& value, int depth) {
    if (depth > kMaxDepth) {
      out_ += "<code>" + htmlEscape(value.dump()) + "</code>";
      return;
    }
    if (auto plan = planFromJson(value)) {
      out_ += "<code>" + htmlEscape(planToText(*plan)) + "</code>";
      return;
    }
    if (value.is_object()) {
      out_ += "<table class=\"detail\">\n";
      for (const auto& [key, item] : value.items()) {
        out_ += "<tr><th>" + htmlEscape(key) + "</th><td>";
        writeValue(item, depth + 1);
        out_ += "</td></tr>\n";
      }
      out_ += "</table>\n";
    } else if (value.is_array()) {
      if (value.empty()) {
        out_ += "none";
        return;
      }
      out_ += "<ol>\n";
      for (const auto& item : value) {
        out_ += "<li>";
        writeValue(item, depth + 1);
        out_ += "</li>\n";
      }
      out_ += "</ol>\n";
    } else {
      out_ += htmlEscape(scalarText(value));
    }
  }

  const ReportInput& input_;
  std::string out_;
  int pictures_ = 0;
};

}  // namespace

std::string reportToHtml(const ReportInput& input) { return HtmlWriter(input).write(); }

}  // namespace humanav::planner
