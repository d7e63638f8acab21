#include "kb/Scenario.h"

#include <cctype>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "frontend/Parser.h"
#include "ir/InputFile.h"
#include "ir/ProgramText.h"

namespace humanav::kb {
namespace {

// Inputs that the planner sets from its options, not a scenario.
constexpr std::string_view kHorizonPredicates[] = {"step", "start"};

bool endsWith(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

namespace programtext = ir::programtext;

// A term as it is named in a message (never program text: that is programtext's job).
std::string termText(const ir::Term& term) {
  switch (term.kind) {
    case ir::TermKind::Integer: return std::to_string(term.value);
    case ir::TermKind::String: return "\"" + programtext::displayValue(term.name.str()) + "\"";
    default: return programtext::displayValue(term.name.str());
  }
}

ir::Statement factStatement(ir::Atom atom, SourceRange report) {
  ir::Literal literal = ir::Literal::ofAtom(std::move(atom));
  literal.range = report;
  ir::Rule rule;
  rule.head.kind = ir::HeadKind::Disjunction;
  rule.head.range = report;
  rule.head.disjuncts.push_back(std::move(literal));
  ir::Statement statement;
  statement.kind = ir::StatementKind::Rule;
  statement.data = std::move(rule);
  statement.range = report;
  return statement;
}

// "an intersection", "a roundabout".
std::string withArticle(const std::string& noun) {
  bool vowel = !noun.empty() && std::string_view("aeiou").find(noun[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + noun;
}

std::string listConstants(ir::Sort sort) {
  auto constants = ir::sortConstants(sort);
  std::string out;
  for (std::size_t i = 0; i < constants.size(); ++i) {
    if (i) out += i + 1 == constants.size() ? " or " : ", ";
    out += constants[i];
  }
  return out;
}

}  // namespace

ScenarioFormat detectScenarioFormat(std::string_view name, std::string_view text) {
  for (std::string_view json : {".jsonl", ".json", ".ndjson"})
    if (endsWith(name, json)) return ScenarioFormat::JsonLines;
  for (std::string_view asp : {".lp", ".dl", ".asp"})
    if (endsWith(name, asp)) return ScenarioFormat::Asp;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    return c == '{' ? ScenarioFormat::JsonLines : ScenarioFormat::Asp;
  }
  return ScenarioFormat::Asp;
}

const ir::Atom& ScenarioFact::atom() const { return statement.as<ir::Rule>().head.disjuncts.front().atom; }

std::string ScenarioFact::text() const {
  if (!atom_text.empty()) return atom_text;
  // Facts are validated when accepted; one that was built otherwise and cannot be written safely
  // becomes an atom of no predicate the knowledge base reads, never the raw text.
  const ir::Atom& a = atom();
  return programtext::groundAtomText(a.predicate.str(), a.args).value_or("hv_unwritable_fact");
}

std::optional<int> ScenarioFact::step() const {
  const ir::Atom& a = atom();
  const ir::PredicateSignature* signature = Schema::builtin().lookup(a.predicate.str(), a.arity());
  if (!signature || signature->arguments.empty() || signature->arguments[0] != ir::Sort::Step) return std::nullopt;
  if (a.args[0].kind != ir::TermKind::Integer) return std::nullopt;
  return static_cast<int>(a.args[0].value);
}

ir::Program Scenario::program() const {
  ir::Program program;
  program.dialect = Dialect::Auto;
  for (const ScenarioFact& fact : facts) program.statements.push_back(fact.statement);
  return program;
}

std::string Scenario::text() const {
  std::string out;
  for (const ScenarioFact& fact : facts) out += fact.text() + ".\n";
  return out;
}

ScenarioReader::ScenarioReader(SourceManager& sources, DiagnosticEngine& diagnostics, ScenarioOptions options)
    : sources_(sources),
      diagnostics_(diagnostics),
      options_(options),
      schema_(options.schema ? *options.schema : Schema::builtin()) {}

void ScenarioReader::error(DiagId id, SourceRange range, std::string message) {
  ++errors_;
  diagnostics_.report(id, range, std::move(message));
}

bool ScenarioReader::checkArguments(const ir::Atom& atom, const ir::PredicateSignature& signature, SourceRange report) {
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    const ir::Term& term = atom.args[i];
    ir::Sort sort = signature.arguments[i];
    SourceRange where = term.range.valid() ? term.range : report;
    if (!term.isGround()) {
      error(DiagId::ScenarioNotAFact, where,
            "a scenario fact must be ground; '" + signature.display() + "' has a variable here");
      return false;
    }
    if (sort == ir::Sort::Landmark) {
      // A JSON value is always a string: what matters is whether it names a landmark.
      std::optional<std::string> problem =
          in_json_ && term.kind == ir::TermKind::String
              ? programtext::landmarkProblem(programtext::normaliseLandmark(term.name.str()))
              : programtext::sortValueProblem(sort, term, options_.horizon);
      if (!problem) continue;
      Diagnostic& d = diagnostics_.report(DiagId::ScenarioBadValue, where,
                                          "'" + termText(term) + "' is not a landmark name: " + *problem);
      ++errors_;
      std::string suggestion = programtext::normaliseLandmark(term.name.str());
      if (!programtext::landmarkProblem(suggestion) && term.range.valid()) {
        // A JSON value keeps its quotes; in ASP the name replaces the string.
        d.fix(term.range, in_json_ ? "\"" + suggestion + "\"" : suggestion);
      } else {
        d.note(std::string(programtext::landmarkRule()));
      }
      return false;
    }
    if (ir::sortAdmits(sort, term, options_.horizon)) continue;
    bool integer = term.kind == ir::TermKind::Integer;
    if (sort == ir::Sort::Step && integer) {
      std::string horizon = options_.horizon > 0 ? "1.." + std::to_string(options_.horizon) : "1 or more";
      error(DiagId::ScenarioStepOutOfRange, where,
            "junction " + std::to_string(term.value) + " is outside the horizon (steps are " + horizon + ")");
      return false;
    }
    if (sort == ir::Sort::Exit && integer) {
      error(DiagId::ScenarioBadExit, where,
            "a four-exit roundabout has no exit " + std::to_string(term.value) + "; exits are 1..4");
      return false;
    }
    std::string got = termText(term);
    std::string expected(ir::sortDescription(sort));
    Diagnostic& d = diagnostics_.report(DiagId::ScenarioBadValue, where,
                                        "'" + got + "' is not a " + std::string(ir::sortName(sort)) + " (expected " +
                                            expected + ") in '" + signature.typed() + "'");
    ++errors_;
    // Suggest the closest constant of an enumerated sort ("Roundabout" -> "roundabout").
    std::string lowered;
    for (char c : std::string(term.name.str()))
      lowered += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string_view best;
    std::size_t best_distance = 0;
    for (std::string_view constant : ir::sortConstants(sort)) {
      std::size_t distance = editDistance(lowered, constant);
      if (best.empty() || distance < best_distance) {
        best = constant;
        best_distance = distance;
      }
    }
    if (!best.empty() && best_distance * 3 <= std::max(lowered.size(), best.size())) {
      d.note("did you mean '" + std::string(best) + "'?");
      if (term.range.valid()) {
        bool quoted = sources_.text(term.range).starts_with("\"");
        d.fix(term.range, quoted ? "\"" + std::string(best) + "\"" : std::string(best));
      }
    } else if (!ir::sortConstants(sort).empty()) {
      d.note("a " + std::string(ir::sortName(sort)) + " is " + listConstants(sort));
    }
    return false;
  }
  return true;
}

bool ScenarioReader::checkContradictions(const ir::Atom& atom, SourceRange report) {
  std::string_view predicate = atom.predicate.str();
  if (predicate == "traffic") {
    std::string side = termText(atom.args[0]);
    for (const auto& [other, where] : traffic_) {
      if (other == side) continue;
      Diagnostic& d =
          diagnostics_.report(DiagId::ScenarioContradiction, report,
                              "traffic is reported as " + side + "-hand here and as " + other + "-hand before");
      ++errors_;
      d.note("the earlier report is here", where);
      return false;
    }
    traffic_.emplace(side, report);
    return true;
  }
  // A closed exit implies a roundabout; a sensed kind is the kind.
  std::string kind;
  if (predicate == "sensed")
    kind = termText(atom.args[1]);
  else if (predicate == "closed_exit")
    kind = "roundabout";
  else
    return true;
  std::int64_t step = atom.args[0].value;
  auto [it, inserted] = kinds_.emplace(step, KindReport{kind, report});
  if (inserted || it->second.kind == kind) return true;
  std::string said = predicate == "closed_exit" ? "a roundabout (it has a closed exit)" : withArticle(kind);
  Diagnostic& d = diagnostics_.report(DiagId::ScenarioContradiction, report,
                                      "junction " + std::to_string(step) + " is reported as " + said +
                                          ", but an earlier report says it is " + withArticle(it->second.kind));
  ++errors_;
  d.note("the earlier report is here", it->second.range);
  return false;
}

bool ScenarioReader::accept(ir::Atom atom, SourceRange report, SourceRange value_range,
                            std::vector<ScenarioFact>& out) {
  std::string_view name = atom.predicate.str();
  const ir::PredicateSignature* signature = schema_.lookup(name, atom.arity());
  bool horizon_input = false;
  for (std::string_view p : kHorizonPredicates) horizon_input |= name == p;
  if (!signature || signature->role != ir::PredicateRole::Input || horizon_input || atom.classical_negation) {
    std::string shown = (atom.classical_negation ? "-" : "") + std::string(name) + "/" + std::to_string(atom.arity());
    std::string why;
    if (horizon_input)
      why = "'" + shown + "' is set by the horizon (--horizon), not by a scenario";
    else if (signature)
      why = "'" + shown + "' is derived by the knowledge base; a scenario reports only its inputs";
    else
      why = "'" + shown + "' is not an input of the knowledge base";
    Diagnostic& d =
        diagnostics_.report(DiagId::ScenarioUnknownPredicate, atom.range.valid() ? atom.range : report, why);
    ++errors_;
    if (!signature && !horizon_input) {
      const ir::PredicateSignature* close = schema_.closest(name);
      if (close && close->role == ir::PredicateRole::Input)
        d.note("did you mean '" + close->display() + "'?");
      else {
        std::string inputs;
        for (const auto& s : schema_.signatures())
          if (s.role == ir::PredicateRole::Input && s.name.str() != "step" && s.name.str() != "start")
            inputs += (inputs.empty() ? "" : ", ") + s.typed();
        d.note("scenario facts are " + inputs);
      }
    }
    return false;
  }
  if (!checkArguments(atom, *signature, report)) return false;
  if (!checkContradictions(atom, report)) return false;
  std::string why;
  std::optional<std::string> text = programtext::groundAtomText(atom.predicate.str(), atom.args, &why);
  if (!text) {
    error(DiagId::ScenarioBadValue, atom.range.valid() ? atom.range : report,
          "this fact cannot be written as a program: " + why);
    return false;
  }
  ScenarioFact fact;
  fact.atom_text = std::move(*text);
  fact.event = events_;
  fact.value_range = value_range.valid() ? value_range : report;
  if (!atom.range.valid()) atom.range = report;
  fact.statement = factStatement(std::move(atom), report);
  if (!seen_.insert(fact.text()).second) return true;  // the same report again adds nothing
  facts_.push_back(fact);
  out.push_back(std::move(fact));
  return true;
}

std::vector<ScenarioFact> ScenarioReader::feedAsp(FileId file) {
  std::vector<ScenarioFact> out;
  frontend::ParseOptions options;
  options.dialect = options_.dialect;
  options.resolve_includes = false;
  frontend::ParseSummary summary =
      frontend::parseBuffer(file, sources_, diagnostics_, options, [&](ir::Statement&& statement) {
        ++events_;
        bool fact = statement.kind == ir::StatementKind::Rule;
        if (fact) {
          const ir::Rule& rule = statement.as<ir::Rule>();
          fact = rule.isFact() && rule.head.disjuncts[0].kind == ir::LiteralKind::Atom &&
                 rule.head.disjuncts[0].sign == ir::NafSign::None && !rule.head.disjuncts[0].conditional;
        }
        if (!fact) {
          error(DiagId::ScenarioNotAFact, statement.range,
                "a scenario holds only facts such as 'sensed(2,roundabout).', not a " +
                    std::string(ir::statementKindName(statement.kind)) +
                    (statement.kind == ir::StatementKind::Rule ? " with a body, a disjunction or a choice" : ""));
          return;
        }
        ir::Atom atom = statement.as<ir::Rule>().head.disjuncts[0].atom;
        SourceRange value = atom.args.empty() ? statement.range : atom.args.back().range;
        accept(std::move(atom), statement.range, value, out);
      });
  if (!summary.ok) ++errors_;
  return out;
}

std::vector<ScenarioFact> ScenarioReader::feedText(std::string name, std::uint32_t line, const std::string& text,
                                                   ScenarioFormat format) {
  // Leading newlines put the event on its own line number, so diagnostics say name:line:column.
  std::uint32_t padding = line > 1 ? line - 1 : 0;
  std::string padded(padding, '\n');
  padded += text;
  if (format == ScenarioFormat::Auto) format = detectScenarioFormat({}, text);
  FileId file = sources_.addBuffer(std::move(name), std::move(padded), Origin::Scenario);
  if (format == ScenarioFormat::JsonLines) return feedJsonLines(file);
  return feedAsp(file);
}

Scenario loadScenario(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                      const ScenarioOptions& options) {
  ScenarioReader reader(sources, diagnostics, options);
  ScenarioFormat format = options.format;
  if (format == ScenarioFormat::Auto) format = detectScenarioFormat(sources.buffer(file).name, sources.text(file));
  Scenario scenario;
  scenario.facts = format == ScenarioFormat::JsonLines ? reader.feedJsonLines(file) : reader.feedAsp(file);
  scenario.ok = reader.ok();
  return scenario;
}

std::optional<Scenario> loadScenarioFile(const std::string& path, SourceManager& sources, DiagnosticEngine& diagnostics,
                                         const ScenarioOptions& options) {
  ReadResult read = readInputFile(path, "the scenario");
  if (!read.ok()) {
    diagnostics.report(read.status == ReadStatus::TooLarge ? DiagId::LimitExceeded : DiagId::IoError, {}, read.message);
    return std::nullopt;
  }
  FileId file = sources.addBuffer(path, std::move(read.text), Origin::Scenario);
  return loadScenario(file, sources, diagnostics, options);
}

}  // namespace humanav::kb
