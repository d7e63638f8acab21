#include "llm/Assess.h"

#include <algorithm>
#include <cctype>

#include "frontend/Parser.h"
#include "frontend/Reply.h"
#include "ir/Split.h"
#include "kb/Scenario.h"
#include "passes/KbSetup.h"
#include "planner/Plan.h"
#include "planner/Problem.h"

namespace humanav::llm {
namespace {

using Json = nlohmann::ordered_json;

// The offending text of a diagnostic, shortened for a table cell or a prompt.
constexpr std::size_t kMaxOffendingText = 200;

bool markdownName(std::string_view path) {
  auto endsWith = [&](std::string_view suffix) {
    return path.size() >= suffix.size() && path.substr(path.size() - suffix.size()) == suffix;
  };
  return endsWith(".md") || endsWith(".markdown") || endsWith(".txt");
}

Finding toFinding(const Diagnostic& d, const SourceManager& sources) {
  Finding f;
  f.id = std::string(diagInfo(d.diag).id);
  f.severity = std::string(severityName(d.severity));
  f.message = d.message;
  if (d.range.valid()) {
    PresumedLocation b = sources.presumedBegin(d.range);
    PresumedLocation e = sources.presumed(d.range.file, d.range.end);
    f.file = std::string(b.file);
    f.line = b.line;
    f.column = b.column;
    f.end_line = e.line;
    f.end_column = e.column;
    std::string_view text = sources.text(d.range);
    f.text = std::string(text.substr(0, kMaxOffendingText));
    if (text.size() > kMaxOffendingText) f.text += "...";
  }
  for (const DiagNote& n : d.notes) f.notes.push_back(n.message);
  for (const FixIt& x : d.fixits) {
    Finding::Fix fix;
    if (x.range.valid()) {
      PresumedLocation b = sources.presumedBegin(x.range);
      PresumedLocation e = sources.presumed(x.range.file, x.range.end);
      fix = {b.line, b.column, e.line, e.column, x.replacement};
    } else {
      fix.replacement = x.replacement;
    }
    f.fixits.push_back(std::move(fix));
  }
  return f;
}

// What both stages are assessed against.
struct Context {
  const ir::ManeuverSequence& expected;
  int horizon;
  SourceManager& sources;
  const passes::Knowledge& knowledge;
  const std::vector<planner::SensorFact>& scenario;
  const std::vector<Finding>& scenario_errors;
};

// Reads, checks (with the built-in KB's names and sorts) and verifies one buffer, read in `dialect`.
// `reply`: cut the code out of it first.
Stage assessBuffer(FileId file, bool reply, Dialect dialect, const Context& context) {
  SourceManager& sources = context.sources;
  const int horizon = context.horizon;
  Stage stage;
  DiagnosticEngine engine(sources);
  CollectingDiagnosticConsumer collect;
  engine.addConsumer(&collect);
  FileId code = file;
  if (reply) {
    auto extracted = frontend::extractReplyCode(file, sources, engine);
    if (extracted) code = *extracted;
  }
  if (!reply || code != file) {
    stage.has_code = true;
    stage.code = std::string(sources.text(code));
    stage.lines = codeLines(stage.code);
    frontend::ParseOptions parse;
    parse.dialect = dialect;
    frontend::ParseSummary summary;
    ir::Program program = frontend::parseProgram(code, sources, engine, parse, &summary);
    stage.dialect = program.dialect != Dialect::Auto ? program.dialect : summary.dialect;
    stage.syntax_valid = summary.ok;
    if (summary.ok) {
      passes::CheckEnvironment environment{sources, engine, nullptr, dialect, false};
      passes::runAllChecks(program, environment, &context.knowledge, nullptr, std::nullopt, horizon);
      planner::ProblemOptions problem_options;
      problem_options.compiled_kb = true;
      problem_options.horizon = horizon;
      problem_options.constraints_dialect = dialect;
      problem_options.constraint_programs.push_back(std::move(program));
      problem_options.scenario = context.scenario;
      auto problem =
          context.scenario_errors.empty() ? planner::Problem::load(problem_options, sources, engine) : std::nullopt;
      if (problem) stage.verify = planner::verify(*problem, context.expected, sources, engine);
      stage.semantic_correct = stage.verify && stage.verify->verdict == planner::Verdict::Correct;
    }
  }
  engine.flush();
  for (const Diagnostic& d : collect.diagnostics) {
    stage.diagnostics.push_back(toFinding(d, sources));
    if (d.severity >= Severity::Error) ++stage.errors;
    if (d.severity == Severity::Warning) ++stage.warnings;
  }
  for (const Finding& f : context.scenario_errors) {
    stage.diagnostics.push_back(f);
    ++stage.errors;
  }
  return stage;
}

Json fixJson(const Finding::Fix& fix) {
  Json j;
  j["line"] = fix.line ? Json(fix.line) : Json(nullptr);
  j["column"] = fix.line ? Json(fix.column) : Json(nullptr);
  j["end_line"] = fix.line ? Json(fix.end_line) : Json(nullptr);
  j["end_column"] = fix.line ? Json(fix.end_column) : Json(nullptr);
  j["replacement"] = fix.replacement;
  return j;
}

Json planOrNull(const std::optional<planner::Plan>& plan) { return plan ? planner::planToJson(*plan) : Json(nullptr); }

}  // namespace

std::size_t codeLines(std::string_view code) {
  // Block comments (%* ... *%) become blanks that keep their line breaks; then every line whose
  // first visible character is not '%' is code.
  std::string text(code);
  for (std::size_t open = text.find("%*"); open != std::string::npos; open = text.find("%*", open)) {
    std::size_t close = text.find("*%", open + 2);
    std::size_t end = close == std::string::npos ? text.size() : close + 2;
    for (std::size_t i = open; i < end; ++i)
      if (text[i] != '\n') text[i] = ' ';
    open = end;
  }
  std::size_t lines = 0;
  for (std::string_view line : ir::split(text, '\n')) {
    std::size_t first = line.find_first_not_of(" \t\r\f\v");
    if (first != std::string_view::npos && line[first] != '%') ++lines;
  }
  return lines;
}

Assessment assessReply(std::string_view reply, std::string_view name, const ir::ManeuverSequence& expected,
                       const AssessOptions& options) {
  Assessment a;
  a.name = std::string(name);
  a.expected = ir::formatManeuverSequence(expected);
  int steps = static_cast<int>(expected.steps.size());
  a.horizon = std::max(options.horizon, steps);
  if (reply.size() > options.max_reply_bytes) {
    Finding f;
    f.id = "limit-exceeded";
    f.severity = "error";
    f.file = a.name;
    f.message = "the reply has " + std::to_string(reply.size()) + " bytes, more than the limit of " +
                std::to_string(options.max_reply_bytes) + "; it was not read";
    a.reply.diagnostics.push_back(f);
    a.reply.errors = 1;
    a.repaired = a.reply;
    return a;
  }
  SourceManager sources;
  const passes::Knowledge knowledge = passes::Knowledge::builtin();
  FileId file = sources.addBuffer(a.name, std::string(reply), Origin::LlmReply);
  const Buffer& buffer = sources.buffer(file);
  bool is_reply = buffer.text.find('\0') == std::string::npos &&
                  (markdownName(buffer.name) || frontend::looksLikeReply(buffer.text));
  std::vector<planner::SensorFact> facts;
  std::vector<Finding> scenario_errors;
  if (!options.scenario.empty()) {
    FileId scenario_file = sources.addBuffer("<scenario>", options.scenario, Origin::Scenario);
    DiagnosticEngine scenario_engine(sources);
    CollectingDiagnosticConsumer scenario_collect;
    scenario_engine.addConsumer(&scenario_collect);
    kb::ScenarioOptions scenario_options;
    scenario_options.horizon = a.horizon;
    kb::Scenario scenario = kb::loadScenario(scenario_file, sources, scenario_engine, scenario_options);
    scenario_engine.flush();
    for (const Diagnostic& d : scenario_collect.diagnostics)
      if (d.severity >= Severity::Error) scenario_errors.push_back(toFinding(d, sources));
    for (const auto& fact : scenario.facts) facts.push_back({fact.text(), fact.statement.range});
  }
  const Context context{expected, a.horizon, sources, knowledge, facts, scenario_errors};
  a.claimed = options.dialect != Dialect::Auto ? options.dialect : is_reply ? claimedDialect(reply) : Dialect::Auto;
  a.reply = assessBuffer(file, is_reply, a.claimed, context);

  passes::RepairOptions repair_options;
  repair_options.parse.dialect = Dialect::Auto;
  repair_options.reply = is_reply ? passes::ReplyDetection::Always : passes::ReplyDetection::Never;
  repair_options.target = options.target               ? options.target
                          : a.claimed != Dialect::Auto ? std::optional<Dialect>(a.claimed)
                                                       : std::nullopt;
  repair_options.knowledge = &knowledge;
  repair_options.horizon = a.horizon;
  repair_options.kb_request = [&](int horizon) {
    passes::KbRequest request;
    request.horizon = horizon;
    if (!facts.empty()) request.scenarios.emplace_back("<scenario>", facts);
    return std::optional<passes::KbRequest>(request);
  };
  DiagnosticEngine engine(sources);
  CollectingDiagnosticConsumer collect;
  engine.addConsumer(&collect);
  passes::RepairResult repaired = passes::repair(file, sources, engine, repair_options);
  engine.flush();
  a.changes = repaired.changes;
  if (repaired.failure != passes::RepairResult::Failure::None || !repaired.parse_ok) {
    a.repaired = a.reply;  // nothing the repairs could do: the reply stands as it was
    return a;
  }
  FileId out = sources.addBuffer(a.name + " (repaired)", repaired.text, Origin::Synthesised);
  a.repaired = assessBuffer(out, false, repaired.target, context);
  return a;
}

Dialect claimedDialect(std::string_view reply) {
  std::optional<Dialect> claim;
  bool unnamed = false;
  for (std::string_view line : ir::split(reply, '\n')) {
    std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || (line.substr(first, 3) != "```" && line.substr(first, 3) != "~~~")) continue;
    std::string_view info = line.substr(first + 3);
    info.remove_prefix(std::min(info.find_first_not_of("`~ \t"), info.size()));
    std::string word;
    for (char c : info) {
      if (std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == ',') break;
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (word.empty()) continue;  // a closing fence, or an opening one without a name
    std::optional<Dialect> named = word == "dlv"    ? std::optional(Dialect::Dlv)
                                   : word == "dlv2" ? std::optional(Dialect::Dlv2)
                                   : word == "clingo" || word == "gringo" || word == "lp"
                                       ? std::optional(Dialect::Clingo)
                                       : std::nullopt;
    if (!named) {
      unnamed = true;
      continue;
    }
    if (claim && *claim != *named) return Dialect::Auto;
    claim = named;
  }
  return claim && !unnamed ? *claim : Dialect::Auto;
}

const planner::Plan* counterexample(const Stage& stage) {
  return stage.verify && stage.verify->counterexample ? &*stage.verify->counterexample : nullptr;
}

Json findingToJson(const Finding& f) {
  Json j;
  j["id"] = f.id;
  j["severity"] = f.severity;
  j["message"] = f.message;
  j["file"] = f.file.empty() ? Json(nullptr) : Json(f.file);
  j["line"] = f.line ? Json(f.line) : Json(nullptr);
  j["column"] = f.line ? Json(f.column) : Json(nullptr);
  j["end_line"] = f.line ? Json(f.end_line) : Json(nullptr);
  j["end_column"] = f.line ? Json(f.end_column) : Json(nullptr);
  j["text"] = f.text;
  j["notes"] = f.notes;
  j["fixits"] = Json::array();
  for (const auto& fix : f.fixits) j["fixits"].push_back(fixJson(fix));
  return j;
}

Json stageToJson(const Stage& s) {
  Json j;
  j["has_code"] = s.has_code;
  j["syntax_valid"] = s.syntax_valid;
  j["dialect"] = s.has_code ? Json(std::string(dialectName(s.dialect))) : Json(nullptr);
  j["semantic_correct"] = s.semantic_correct;
  j["verdict"] = s.verify ? Json(std::string(planner::verdictName(s.verify->verdict))) : Json(nullptr);
  j["summary"] = s.verify ? Json(s.verify->summary) : Json(nullptr);
  j["lines"] = s.lines;
  j["errors"] = s.errors;
  j["warnings"] = s.warnings;
  j["diagnostics"] = Json::array();
  for (const auto& f : s.diagnostics) j["diagnostics"].push_back(findingToJson(f));
  j["counterexample"] = s.verify ? planOrNull(s.verify->counterexample) : Json(nullptr);
  j["missing"] = s.verify ? planOrNull(s.verify->missing) : Json(nullptr);
  j["conflict"] = s.verify ? planner::conflictToJson(s.verify->conflict) : Json::array();
  j["code"] = s.code;
  return j;
}

Json assessmentToJson(const Assessment& a) {
  Json j;
  j["name"] = a.name;
  j["claimed"] = a.claimed == Dialect::Auto ? Json(nullptr) : Json(std::string(dialectName(a.claimed)));
  j["expected"] = a.expected;
  j["horizon"] = a.horizon;
  j["reply"] = stageToJson(a.reply);
  j["repaired"] = stageToJson(a.repaired);
  j["changes"] = Json::array();
  for (const auto& c : a.changes) j["changes"].push_back(passes::repairChangeJson(c));
  return j;
}

Json feedbackJson(const Stage& s) {
  Json j;
  j["verdict"] = s.verify          ? Json(std::string(planner::verdictName(s.verify->verdict)))
                 : !s.has_code     ? Json("no-code")
                 : !s.syntax_valid ? Json("syntax-error")
                                   : Json("not-verified");
  j["summary"] = s.verify ? Json(s.verify->summary) : Json(nullptr);
  j["diagnostics"] = Json::array();
  for (const auto& f : s.diagnostics) {
    Json d;
    d["id"] = f.id;
    d["severity"] = f.severity;
    d["message"] = f.message;
    d["line"] = f.line ? Json(f.line) : Json(nullptr);
    d["column"] = f.line ? Json(f.column) : Json(nullptr);
    d["text"] = f.text;
    d["fixits"] = Json::array();
    for (const auto& fix : f.fixits) d["fixits"].push_back(fixJson(fix));
    j["diagnostics"].push_back(std::move(d));
  }
  j["counterexample"] = s.verify ? planOrNull(s.verify->counterexample) : Json(nullptr);
  j["missing"] = s.verify ? planOrNull(s.verify->missing) : Json(nullptr);
  j["conflict"] = s.verify ? planner::conflictToJson(s.verify->conflict) : Json::array();
  return j;
}

}  // namespace humanav::llm
