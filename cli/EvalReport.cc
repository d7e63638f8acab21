// The tables of `humanav eval` (EvalReport.h).
#ifdef HUMANAV_HAVE_PLANNER
#include "cli/EvalReport.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <sstream>

#include "llm/Prompt.h"

namespace humanav::cli {
namespace {

using Json = nlohmann::ordered_json;

// ---------------------------------------------------------------- reports

struct ModelSummary {
  std::size_t replies = 0, assessed = 0, unavailable = 0;
  std::size_t syntax = 0, semantic = 0, syntax_repaired = 0, semantic_repaired = 0;
  std::size_t lines_correct = 0, correct_for_lines = 0;
};

std::map<std::string, ModelSummary> summarise(const std::vector<Json>& rows) {
  std::map<std::string, ModelSummary> by_model;
  for (const Json& row : rows) {
    ModelSummary& s = by_model[row["model"].get<std::string>()];
    ++s.replies;
    if (row["status"] != "assessed") {
      ++s.unavailable;
      continue;
    }
    ++s.assessed;
    const Json& before = row["before"];
    const Json& after = row["after"];
    s.syntax += before["syntax_valid"].get<bool>();
    s.semantic += before["semantic_correct"].get<bool>();
    s.syntax_repaired += after["syntax_valid"].get<bool>();
    s.semantic_repaired += after["semantic_correct"].get<bool>();
    if (before["semantic_correct"].get<bool>()) {
      ++s.correct_for_lines;
      s.lines_correct += before["lines"].get<std::size_t>();
    }
  }
  return by_model;
}

Json summaryJson(const std::map<std::string, ModelSummary>& by_model) {
  Json out = Json::array();
  for (const auto& [model, s] : by_model) {
    Json j;
    j["model"] = model;
    j["replies"] = s.replies;
    j["assessed"] = s.assessed;
    j["unavailable"] = s.unavailable;
    j["syntax_valid"] = s.syntax;
    j["semantic_correct"] = s.semantic;
    j["syntax_valid_repaired"] = s.syntax_repaired;
    j["semantic_correct_repaired"] = s.semantic_repaired;
    j["mean_lines_correct"] =
        s.correct_for_lines
            ? Json(std::round(10.0 * static_cast<double>(s.lines_correct) / static_cast<double>(s.correct_for_lines)) /
                   10.0)
            : Json(nullptr);
    out.push_back(j);
  }
  return out;
}

std::string mark(bool ok) { return ok ? "✓" : "✗"; }

// A markdown table cell: no line break, no unescaped bar.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r' || c == '\t')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string diagnosticIds(const Json& stage) {
  std::string out;
  for (const auto& id : stage["diagnostics"]) out += (out.empty() ? "" : ", ") + id.get<std::string>();
  return out.empty() ? "—" : out;
}

// Like the paper: Lines only for a correct reply ("-" otherwise).
std::string linesCell(const Json& stage) {
  return stage["semantic_correct"].get<bool>() ? std::to_string(stage["lines"].get<std::size_t>()) : "-";
}

std::string verdictCell(const Json& stage) {
  bool ok = stage["semantic_correct"].get<bool>();
  if (ok) return mark(true);
  return stage["verdict"].is_null() ? mark(false) : mark(false) + " " + stage["verdict"].get<std::string>();
}

}  // namespace

std::string renderEvalMarkdown(const llm::Suite& suite, const std::vector<Json>& rows, const std::string& suite_path,
                               const ReplyOrigin& origin) {
  std::ostringstream out;
  out << "# humanav eval: " << cell(suite_path);
  if (origin.kind == "recorded")
    out << ", replies from " << cell(origin.where) << "\n\n";
  else
    out << ", replies " << (origin.kind == "replay" ? "replayed from " : "of the models at ") << cell(origin.where)
        << " (prompt " << llm::kPromptVersion << ", " << origin.dialect << ", up to " << origin.rounds << " round"
        << (origin.rounds == 1 ? "" : "s") << ")\n\n";
  out << "Syntax: the reply's code parses without errors in the dialect it claims (--from, else its code "
         "fences). Semantic: `verify` (the solver) finds that the plans of the knowledge base, the scenario and "
         "the reply's constraints are exactly the realisations of the expected sequence. Lines: lines of ASP code "
         "of a correct reply, as the paper counts them. Repaired: the same after humanav's repairs (`fix --kb "
         "builtin`). "
      << (origin.kind == "recorded"
              ? "Rounds: 0 for recorded replies.\n"
              : "Rounds: the rounds of the repair loop the model's conversation took (1: its first reply was its "
                "last); the other columns are those of its last reply.\n");
  for (const auto& entry : suite.entries) {
    out << "\n## " << cell(entry.id) << ": " << cell(entry.instruction) << "\n\nexpected: `" << cell(entry.expected)
        << "`\n\n";
    out << "| Model | Syntax | Semantic | Lines | Syntax (repaired) | Semantic (repaired) | Lines (repaired) | Rounds "
           "| Diagnostics |\n";
    out << "|---|:-:|:-:|--:|:-:|:-:|--:|--:|---|\n";
    for (const Json& row : rows) {
      if (row["id"] != entry.id) continue;
      out << "| " << cell(row["model"].get<std::string>()) << " | ";
      if (row["status"] != "assessed") {
        out << "— | — | — | — | — | — | — | " << row["status"].get<std::string>() << ": "
            << cell(row["message"].is_string() ? row["message"].get<std::string>() : "") << " |\n";
        continue;
      }
      const Json& b = row["before"];
      const Json& a = row["after"];
      out << mark(b["syntax_valid"].get<bool>()) << " | " << verdictCell(b) << " | " << linesCell(b) << " | "
          << mark(a["syntax_valid"].get<bool>()) << " | " << verdictCell(a) << " | " << linesCell(a) << " | "
          << row["rounds"].get<int>() << " | " << cell(diagnosticIds(b)) << " |\n";
    }
  }
  out << "\n## Summary per model\n\n";
  out << "| Model | Replies | Unavailable | Syntax | Semantic | Syntax (repaired) | Semantic (repaired) | Mean lines "
         "(correct) |\n";
  out << "|---|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const Json& s : summaryJson(summarise(rows))) {
    auto frac = [&](const char* key) {
      return std::to_string(s[key].get<std::size_t>()) + "/" + std::to_string(s["replies"].get<std::size_t>());
    };
    out << "| " << cell(s["model"].get<std::string>()) << " | " << s["replies"].get<std::size_t>() << " | "
        << s["unavailable"].get<std::size_t>() << " | " << frac("syntax_valid") << " | " << frac("semantic_correct")
        << " | " << frac("syntax_valid_repaired") << " | " << frac("semantic_correct_repaired") << " | "
        << (s["mean_lines_correct"].is_null() ? std::string("-")
                                              : fmt::format("{:g}", s["mean_lines_correct"].get<double>()))
        << " |\n";
  }
  return out.str();
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string renderEvalCsv(const std::vector<Json>& rows) {
  std::ostringstream out;
  out << "id,model,status,syntax,semantic,verdict,lines,syntax_repaired,semantic_repaired,verdict_repaired,"
         "lines_repaired,rounds,changes,diagnostics,diagnostics_repaired,file,message\r\n";
  auto flag = [](const Json& stage, const char* key) {
    return stage.is_null() ? std::string() : std::string(stage[key].get<bool>() ? "1" : "0");
  };
  auto text = [](const Json& stage, const char* key) {
    return stage.is_null() || stage[key].is_null() ? std::string()
           : stage[key].is_string()                ? stage[key].get<std::string>()
                                                   : stage[key].dump();
  };
  auto ids = [](const Json& stage) {
    std::string out;
    if (stage.is_null()) return out;
    for (const auto& id : stage["diagnostics"]) out += (out.empty() ? "" : " ") + id.get<std::string>();
    return out;
  };
  for (const Json& row : rows) {
    const Json& b = row["before"];
    const Json& a = row["after"];
    std::vector<std::string> fields = {row["id"].get<std::string>(),
                                       row["model"].get<std::string>(),
                                       row["status"].get<std::string>(),
                                       flag(b, "syntax_valid"),
                                       flag(b, "semantic_correct"),
                                       text(b, "verdict"),
                                       text(b, "lines"),
                                       flag(a, "syntax_valid"),
                                       flag(a, "semantic_correct"),
                                       text(a, "verdict"),
                                       text(a, "lines"),
                                       std::to_string(row["rounds"].get<int>()),
                                       std::to_string(row["changes"].size()),
                                       ids(b),
                                       ids(a),
                                       row["file"].get<std::string>(),
                                       row["message"].is_string() ? row["message"].get<std::string>() : ""};
    for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << csvField(fields[i]);
    out << "\r\n";
  }
  return out.str();
}

std::string renderEvalJson(const llm::Suite& suite, const std::vector<Json>& rows,
                           const std::vector<std::string>& models, const std::string& suite_path,
                           const ReplyOrigin& origin) {
  Json doc;
  doc["suite"] = suite_path;
  doc["responses"] = origin.kind == "recorded" ? Json(origin.where) : Json(nullptr);
  doc["source"] = origin.kind;
  if (origin.kind != "recorded")
    doc["llm"] = {{"url", origin.kind == "llm" ? Json(origin.where) : Json(nullptr)},
                  {"replay", origin.kind == "replay" ? Json(origin.where) : Json(nullptr)},
                  {"prompt", std::string(llm::kPromptVersion)},
                  {"dialect", origin.dialect},
                  {"rounds", origin.rounds},
                  {"transcript", origin.transcript.empty() ? Json(nullptr) : Json(origin.transcript)}};
  doc["models"] = models;
  doc["instructions"] = Json::array();
  for (const auto& e : suite.entries) {
    Json j;
    j["id"] = e.id;
    j["line"] = e.line;
    j["instruction"] = e.instruction;
    j["expected"] = e.expected;
    j["scenario"] = e.scenario.empty() ? Json(nullptr) : Json(e.scenario);
    doc["instructions"].push_back(j);
  }
  doc["rows"] = rows;
  doc["summary"] = summaryJson(summarise(rows));
  return doc.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
