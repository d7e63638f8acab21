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

// The JSON fields a report may carry and the input predicate each becomes.
struct JsonField {
  std::string_view field;
  std::string_view predicate;
  bool needs_step;
};
constexpr JsonField kJsonFields[] = {
    {"junction", "sensed", true},   {"blocked", "blocked", true},
    {"no_turn", "no_turn", true},   {"one_way_against", "one_way_against", true},
    {"landmark", "landmark", true}, {"closed_exit", "closed_exit", true},
    {"traffic", "traffic", false},
};
constexpr std::string_view kIgnoredFields[] = {"step", "comment"};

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

// A JSON value in a message: short, printable, and never a deep recursion (depth is limited before
// parsing, and invalid UTF-8 is replaced instead of throwing).
std::string shortJson(const nlohmann::json& value) {
  return programtext::displayValue(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), 60);
}

// JSON nesting deeper than this is refused before parsing (a report is one flat object).
constexpr int kMaxJsonDepth = 64;

// The deepest nesting of [ and { outside strings, stopping early once past kMaxJsonDepth; the
// offset where the limit was passed is stored in `at`.
int jsonDepth(std::string_view text, std::size_t& at) {
  int depth = 0;
  int deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
      if (deepest > kMaxJsonDepth) {
        at = i;
        return deepest;
      }
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return deepest;
}

// Thrown by the parser callback when an object repeats a key.
struct DuplicateKey {
  std::string key;
};

// The source range of a JSON field's key and of its value inside one line (found by scanning the
// text, since the JSON library does not keep positions).
struct FieldRanges {
  SourceRange key;
  SourceRange value;
};
FieldRanges locateField(std::string_view line, FileId file, std::uint32_t line_begin, std::string_view field) {
  FieldRanges ranges{{file, line_begin, static_cast<std::uint32_t>(line_begin + line.size())},
                     {file, line_begin, static_cast<std::uint32_t>(line_begin + line.size())}};
  std::string quoted = "\"" + std::string(field) + "\"";
  std::size_t key = line.find(quoted);
  if (key == std::string_view::npos) return ranges;
  ranges.key = {file, static_cast<std::uint32_t>(line_begin + key),
                static_cast<std::uint32_t>(line_begin + key + quoted.size())};
  std::size_t pos = key + quoted.size();
  while (pos < line.size() && (std::isspace(static_cast<unsigned char>(line[pos])) || line[pos] == ':')) ++pos;
  std::size_t end = pos;
  if (end < line.size() && line[end] == '"') {
    ++end;
    while (end < line.size() && line[end] != '"') end += line[end] == '\\' ? 2 : 1;
    end = std::min(end + 1, line.size());
  } else {
    while (end < line.size() && line[end] != ',' && line[end] != '}' &&
           !std::isspace(static_cast<unsigned char>(line[end])))
      ++end;
  }
  if (end > pos)
    ranges.value = {file, static_cast<std::uint32_t>(line_begin + pos), static_cast<std::uint32_t>(line_begin + end)};
  return ranges;
}

// A JSON value as an ASP term: integers stay integers, names that are identifiers become
// constants, other strings stay strings (and then fail the sort check with a clear message).
std::optional<ir::Term> jsonTerm(const nlohmann::json& value, SourceRange range, bool landmark) {
  if (value.is_number_unsigned() &&
      value.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
    return std::nullopt;
  if (value.is_number_integer()) return ir::Term::integer(value.get<std::int64_t>(), range);
  if (!value.is_string()) return std::nullopt;
  std::string text = value.get<std::string>();
  // "Gas station" and "gas-station" name the landmark gas_station.
  if (landmark) text = programtext::normaliseLandmark(text);
  if (programtext::isConstantName(text)) return ir::Term::constant(Symbol::intern(text), range);
  return ir::Term::string(Symbol::intern(text), range);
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
      std::optional<std::string> problem = in_json_ && term.kind == ir::TermKind::String
                                               ? programtext::landmarkProblem(term.name.str())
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

std::vector<ScenarioFact> ScenarioReader::feedJsonLine(FileId file, std::uint32_t begin, std::uint32_t end) {
  std::vector<ScenarioFact> out;
  std::string_view line = sources_.text(file).substr(begin, end - begin);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  bool blank = true;
  for (char c : line) blank &= std::isspace(static_cast<unsigned char>(c)) != 0;
  if (blank) return out;
  ++events_;
  SourceRange whole{file, begin, static_cast<std::uint32_t>(begin + line.size())};

  in_json_ = true;
  struct Reset {
    bool& flag;
    ~Reset() { flag = false; }
  } reset{in_json_};
  std::size_t too_deep = 0;
  if (jsonDepth(line, too_deep) > kMaxJsonDepth) {
    std::uint32_t at = begin + static_cast<std::uint32_t>(too_deep);
    error(DiagId::LimitExceeded, {file, at, at + 1},
          "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels; a report is one flat object");
    return out;
  }
  nlohmann::json object;
  try {
    // Duplicate keys are refused (JSON leaves them undefined; the library would keep the last).
    std::vector<std::set<std::string>> keys;
    nlohmann::json::parser_callback_t check = [&keys](int, nlohmann::json::parse_event_t event,
                                                      nlohmann::json& parsed) {
      using Event = nlohmann::json::parse_event_t;
      if (event == Event::object_start)
        keys.emplace_back();
      else if (event == Event::object_end && !keys.empty())
        keys.pop_back();
      else if (event == Event::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
        throw DuplicateKey{parsed.get<std::string>()};
      return true;
    };
    object = nlohmann::json::parse(line, check);
  } catch (const DuplicateKey& duplicate) {
    FieldRanges ranges = locateField(line, file, begin, duplicate.key);
    // locateField finds the first occurrence; point at the second.
    std::string quoted = "\"" + duplicate.key + "\"";
    std::size_t first = line.find(quoted);
    std::size_t second = first == std::string_view::npos ? first : line.find(quoted, first + quoted.size());
    SourceRange where = second == std::string_view::npos
                            ? ranges.key
                            : SourceRange{file, static_cast<std::uint32_t>(begin + second),
                                          static_cast<std::uint32_t>(begin + second + quoted.size())};
    Diagnostic& d = diagnostics_.report(
        DiagId::ScenarioSyntax, where,
        "the key '" + programtext::displayValue(duplicate.key) + "' appears twice in one report; give each field once");
    ++errors_;
    if (first != std::string_view::npos && second != std::string_view::npos)
      d.note("the first one is here", ranges.key);
    return out;
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based position where parsing failed.
    std::uint32_t at = begin + static_cast<std::uint32_t>(std::min<std::size_t>(e.byte ? e.byte - 1 : 0, line.size()));
    std::string what = e.what();
    std::size_t colon = what.rfind(": ");
    error(DiagId::ScenarioSyntax, {file, at, std::min<std::uint32_t>(at + 1, whole.end)},
          "not valid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
    return out;
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number too large to represent
    error(DiagId::ScenarioSyntax, whole, std::string("not a usable JSON report: ") + e.what());
    return out;
  }
  if (!object.is_object()) {
    error(DiagId::ScenarioSyntax, whole,
          "a scenario line must be a JSON object such as {\"step\": 1, \"junction\": \"roundabout\"}");
    return out;
  }

  // Unknown fields first: they are the likeliest typo.
  bool field_errors = false;
  std::vector<const JsonField*> reports;
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (std::string_view ignored : kIgnoredFields) known |= key == ignored;
    for (const JsonField& field : kJsonFields) {
      if (key != field.field) continue;
      known = true;
      reports.push_back(&field);
    }
    if (known) continue;
    field_errors = true;
    FieldRanges ranges = locateField(line, file, begin, key);
    Diagnostic& d = diagnostics_.report(DiagId::ScenarioUnknownField, ranges.key,
                                        "unknown scenario field '" + programtext::displayValue(key) + "'");
    ++errors_;
    std::string_view best;
    std::size_t best_distance = 0;
    std::string all;
    for (const JsonField& field : kJsonFields) {
      all += (all.empty() ? "" : ", ") + std::string(field.field);
      std::size_t distance = editDistance(key, field.field);
      if (best.empty() || distance < best_distance) {
        best = field.field;
        best_distance = distance;
      }
    }
    if (best_distance * 3 <= std::max(key.size(), best.size())) {
      d.note("did you mean '" + std::string(best) + "'?");
      d.fix(ranges.key, "\"" + std::string(best) + "\"");
    } else {
      d.note("a report has \"step\" and one or more of " + all + " (or \"comment\")");
    }
  }
  if (field_errors) return out;
  if (reports.empty()) {
    error(DiagId::ScenarioSyntax, whole,
          "this line reports nothing; give one of junction, blocked, no_turn, one_way_against, landmark, "
          "closed_exit or traffic");
    return out;
  }

  std::optional<ir::Term> step;
  if (object.contains("step")) {
    FieldRanges ranges = locateField(line, file, begin, "step");
    const nlohmann::json& value = object["step"];
    if (!value.is_number_integer()) {
      error(DiagId::ScenarioBadValue, ranges.value,
            "\"step\" must be a junction number (an integer 1 or more), not " + shortJson(value));
      return out;
    }
    if (value.is_number_unsigned() &&
        value.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<std::int64_t>::max())) {
      error(DiagId::ScenarioStepOutOfRange, ranges.value, "junction " + value.dump() + " is outside the horizon");
      return out;
    }
    step = ir::Term::integer(value.get<std::int64_t>(), ranges.value);
  }

  for (const JsonField* field : reports) {
    FieldRanges ranges = locateField(line, file, begin, field->field);
    const nlohmann::json& value = object[std::string(field->field)];
    if (field->needs_step && !step) {
      error(DiagId::ScenarioSyntax, ranges.key,
            "a \"" + std::string(field->field) + "\" report needs the \"step\" (junction number) it is about");
      continue;
    }
    if (field->field == "junction" && value.is_string() && value.get<std::string>() == "unknown") {
      Diagnostic& d = diagnostics_.report(DiagId::ScenarioBadValue, ranges.value,
                                          "a junction kind is intersection or roundabout, not unknown");
      ++errors_;
      d.note("leave a junction out of the scenario while its kind is unknown: the planner considers both kinds");
      continue;
    }
    std::optional<ir::Term> term = jsonTerm(value, ranges.value, field->field == "landmark");
    if (!term) {
      error(DiagId::ScenarioBadValue, ranges.value,
            "\"" + std::string(field->field) + "\" must be " +
                (field->field == "closed_exit" ? "an exit number 1..4" : "a name in quotes") + ", not " +
                shortJson(value));
      continue;
    }
    ir::Atom atom;
    atom.predicate = Symbol::intern(field->predicate);
    atom.range = whole;
    if (field->needs_step) atom.args.push_back(*step);
    atom.args.push_back(std::move(*term));
    accept(std::move(atom), whole, ranges.value, out);
  }
  return out;
}

std::vector<ScenarioFact> ScenarioReader::feedJsonLines(FileId file) {
  std::vector<ScenarioFact> out;
  std::string_view text = sources_.text(file);
  std::uint32_t begin = 0;
  while (begin <= text.size()) {
    std::size_t newline = text.find('\n', begin);
    std::uint32_t end = newline == std::string_view::npos ? static_cast<std::uint32_t>(text.size())
                                                          : static_cast<std::uint32_t>(newline);
    for (ScenarioFact& fact : feedJsonLine(file, begin, end)) out.push_back(std::move(fact));
    if (newline == std::string_view::npos) break;
    begin = end + 1;
  }
  return out;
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

std::vector<ScenarioFact> ScenarioReader::feedText(std::string name, std::uint32_t line, std::string text,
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
