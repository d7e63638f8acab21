// The JSON-lines scenario reader: one report per line, its fields located in the line for the
// diagnostics (the JSON library keeps no positions), nesting bounded before parsing.
#include <cctype>
#include <limits>
#include <nlohmann/json.hpp>

#include "ir/JsonDepth.h"
#include "ir/ProgramText.h"
#include "kb/Scenario.h"

namespace humanav::kb {
namespace {

namespace programtext = ir::programtext;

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
    {"feature", "feature", true},   {"traffic", "traffic", false},
};
constexpr std::string_view kIgnoredFields[] = {"step", "comment"};

// A JSON value in a message: short, printable, and never a deep recursion (depth is limited before
// parsing, and invalid UTF-8 is replaced instead of throwing).
std::string shortJson(const nlohmann::json& value) {
  return programtext::displayValue(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), 60);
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
  // "Gas station" and "gas-station" name the landmark gas_station. A value that names none stays as
  // written, so that its error shows what the scenario says.
  if (landmark) {
    std::string name = programtext::normaliseLandmark(text);
    if (programtext::isConstantName(name)) return ir::Term::constant(Symbol::intern(name), range);
    return ir::Term::string(Symbol::intern(text), range);
  }
  if (programtext::isConstantName(text)) return ir::Term::constant(Symbol::intern(text), range);
  return ir::Term::string(Symbol::intern(text), range);
}

}  // namespace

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
  if (ir::jsonDepth(line, ir::kMaxJsonDepth, &too_deep) > ir::kMaxJsonDepth) {
    std::uint32_t at = begin + static_cast<std::uint32_t>(too_deep);
    error(DiagId::LimitExceeded, {file, at, at + 1},
          "JSON nested deeper than " + std::to_string(ir::kMaxJsonDepth) + " levels; a report is one flat object");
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
          "closed_exit, feature or traffic");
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

}  // namespace humanav::kb
