#include "planner/Plan.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <tuple>

namespace humanav::planner {

std::optional<GroundAtom> splitAtom(std::string_view text) {
  GroundAtom atom;
  std::size_t open = text.find('(');
  if (open == std::string_view::npos) {
    if (text.empty()) return std::nullopt;
    atom.predicate = std::string(text);
    return atom;
  }
  if (text.back() != ')') return std::nullopt;
  atom.predicate = std::string(text.substr(0, open));
  int depth = 0;
  bool in_string = false;
  std::size_t start = open + 1;
  for (std::size_t i = open + 1; i + 1 < text.size(); ++i) {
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
    else if (c == '(')
      ++depth;
    else if (c == ')')
      --depth;
    else if (c == ',' && depth == 0) {
      atom.args.emplace_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  atom.args.emplace_back(text.substr(start, text.size() - 1 - start));
  return atom;
}

namespace {

std::optional<int> toInt(std::string_view text) {
  int value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

int maneuverRank(const std::optional<ir::Action>& action) { return action ? static_cast<int>(*action) : -1; }

// By step, junction kind, maneuver, exit, detour, landmarks (without copying the landmarks).
bool stepLess(const PlanStep& x, const PlanStep& y) {
  auto key = [](const PlanStep& s) {
    return std::make_tuple(s.step, static_cast<int>(s.junction), maneuverRank(s.maneuver), s.exit.value_or(0),
                           s.detour);
  };
  auto a = key(x), b = key(y);
  if (a != b) return a < b;
  return x.landmarks < y.landmarks;
}

}  // namespace

bool planLess(const Plan& a, const Plan& b) {
  return std::lexicographical_compare(a.steps.begin(), a.steps.end(), b.steps.begin(), b.steps.end(), stepLess);
}

void sortPlans(std::vector<Plan>& plans) {
  std::sort(plans.begin(), plans.end(), planLess);
  plans.erase(std::unique(plans.begin(), plans.end()), plans.end());
}

namespace {

Plan emptyPlan(int horizon) {
  Plan plan;
  if (horizon < 0) horizon = 0;
  plan.steps.resize(static_cast<std::size_t>(horizon));
  for (int i = 0; i < horizon; ++i) plan.steps[static_cast<std::size_t>(i)].step = i + 1;
  return plan;
}

void finishPlan(Plan& plan) {
  for (auto& step : plan.steps) {
    std::sort(step.landmarks.begin(), step.landmarks.end());
    step.landmarks.erase(std::unique(step.landmarks.begin(), step.landmarks.end()), step.landmarks.end());
    plan.detour = plan.detour || step.detour;
  }
}

std::string argText(const solver::ModelArg& arg) {
  switch (arg.kind) {
    case solver::ModelArg::Kind::Number: return std::to_string(arg.number);
    case solver::ModelArg::Kind::Constant: return std::string(arg.name);
    case solver::ModelArg::Kind::Other: return arg.text;
  }
  return arg.text;
}

}  // namespace

namespace {

// `each(visit)` calls `visit` with every atom of the model.
template <typename ForEach>
Plan readSymbols(ForEach&& each, int horizon) {
  Plan plan = emptyPlan(horizon);
  horizon = static_cast<int>(plan.steps.size());
  // The text path reads the atoms sorted, so when a (malformed) knowledge base gives one step two
  // kinds, maneuvers or exits, the one whose atom text sorts last wins; the same rule here, with
  // the texts compared only when such a clash happens.
  struct Seen {
    const solver::ModelAtom* junction = nullptr;
    const solver::ModelAtom* maneuver = nullptr;
    const solver::ModelAtom* exit = nullptr;
  };
  std::vector<Seen> seen(plan.steps.size());
  auto text = [](const solver::ModelAtom& atom) {
    std::string out(atom.name);
    out += '(';
    for (std::size_t i = 0; i < atom.args.size(); ++i) out += (i ? "," : "") + argText(atom.args[i]);
    return out + ')';
  };
  auto later = [&](const solver::ModelAtom*& slot, const solver::ModelAtom& atom) {
    if (slot && plan.not_one_plan.empty() && text(*slot) != text(atom))
      plan.not_one_plan =
          "junction " + std::to_string(atom.args[0].number) + " has both " + text(*slot) + " and " + text(atom);
    if (slot && text(*slot) > text(atom)) return false;
    slot = &atom;
    return true;
  };
  using Kind = solver::ModelArg::Kind;
  each([&](const solver::ModelAtom& atom) {
    if (atom.negative || atom.args.empty() || atom.args[0].kind != Kind::Number) return;
    std::int64_t t = atom.args[0].number;
    if (t < 1 || t > horizon) return;
    PlanStep& step = plan.steps[static_cast<std::size_t>(t - 1)];
    Seen& slot = seen[static_cast<std::size_t>(t - 1)];
    std::string_view p = atom.name;
    std::size_t arity = atom.args.size();
    std::optional<ir::Action> action;
    if (p == "junction" && arity == 2) {
      if (auto kind = ir::parseJunctionKind(argText(atom.args[1])); kind && later(slot.junction, atom))
        step.junction = *kind;
    } else if (p == "cross_left" && arity == 1) {
      action = ir::Action::Left;
    } else if (p == "cross_straight" && arity == 1) {
      action = ir::Action::Straight;
    } else if (p == "cross_right" && arity == 1) {
      action = ir::Action::Right;
    } else if (p == "u_turn" && arity == 1) {
      action = ir::Action::UTurn;
    } else if (p == "take_exit" && arity == 2) {
      if (later(slot.exit, atom)) {
        const solver::ModelArg& exit = atom.args[1];
        step.exit = exit.kind == Kind::Number && exit.number >= std::numeric_limits<int>::min() &&
                            exit.number <= std::numeric_limits<int>::max()
                        ? std::optional<int>(static_cast<int>(exit.number))
                        : std::nullopt;
      }
    } else if (p == "detour" && arity == 1) {
      step.detour = true;
    } else if (p == "landmark" && arity == 2) {
      step.landmarks.push_back(argText(atom.args[1]));
    }
    if (action && later(slot.maneuver, atom)) step.maneuver = action;
  });
  finishPlan(plan);
  return plan;
}

}  // namespace

Plan readPlanSymbols(const std::vector<solver::ModelAtom>& atoms, int horizon) {
  return readSymbols(
      [&](auto&& visit) {
        for (const solver::ModelAtom& atom : atoms) visit(atom);
      },
      horizon);
}

Plan readPlanSymbols(const std::vector<solver::ModelAtom>& table, const std::vector<std::uint32_t>& atoms,
                     int horizon) {
  return readSymbols(
      [&](auto&& visit) {
        for (std::uint32_t index : atoms)
          if (index < table.size()) visit(table[index]);
      },
      horizon);
}

Plan readPlan(const std::vector<std::string>& atoms, int horizon) {
  Plan plan = emptyPlan(horizon);
  horizon = static_cast<int>(plan.steps.size());
  auto at = [&](const std::string& arg) -> PlanStep* {
    auto t = toInt(arg);
    if (!t || *t < 1 || *t > horizon) return nullptr;
    return &plan.steps[static_cast<std::size_t>(*t - 1)];
  };
  for (const std::string& text : atoms) {
    auto atom = splitAtom(text);
    if (!atom || atom->args.empty()) continue;
    PlanStep* step = at(atom->args[0]);
    if (!step) continue;
    const std::string& p = atom->predicate;
    // Two maneuvers, kinds or exits at one junction: not one plan (the first clash is named).
    auto clash = [&](const char* what, bool taken) {
      if (taken && plan.not_one_plan.empty())
        plan.not_one_plan = "junction " + atom->args[0] + " has two " + what + " (" + text + " among them)";
    };
    if (p == "junction" && atom->args.size() == 2) clash("kinds", step->junction != ir::JunctionKind::Unknown);
    if ((p == "cross_left" || p == "cross_straight" || p == "cross_right" || p == "u_turn") && atom->args.size() == 1)
      clash("maneuvers", step->maneuver.has_value());
    if (p == "take_exit" && atom->args.size() == 2) clash("exits", step->exit.has_value());
    if (p == "junction" && atom->args.size() == 2) {
      if (auto kind = ir::parseJunctionKind(atom->args[1])) step->junction = *kind;
    } else if (p == "cross_left" && atom->args.size() == 1) {
      step->maneuver = ir::Action::Left;
    } else if (p == "cross_straight" && atom->args.size() == 1) {
      step->maneuver = ir::Action::Straight;
    } else if (p == "cross_right" && atom->args.size() == 1) {
      step->maneuver = ir::Action::Right;
    } else if (p == "u_turn" && atom->args.size() == 1) {
      step->maneuver = ir::Action::UTurn;
    } else if (p == "take_exit" && atom->args.size() == 2) {
      step->exit = toInt(atom->args[1]);
    } else if (p == "detour" && atom->args.size() == 1) {
      step->detour = true;
    } else if (p == "landmark" && atom->args.size() == 2) {
      step->landmarks.push_back(atom->args[1]);
    }
  }
  finishPlan(plan);
  return plan;
}

std::string maneuverWord(const PlanStep& step) {
  return step.maneuver ? std::string(ir::actionName(*step.maneuver)) : std::string("none");
}

nlohmann::ordered_json stepToJson(const PlanStep& step) {
  nlohmann::ordered_json j;
  j["step"] = step.step;
  j["junction"] = std::string(ir::junctionKindName(step.junction));
  if (step.maneuver)
    j["maneuver"] = maneuverWord(step);
  else
    j["maneuver"] = nullptr;
  if (step.exit) j["exit"] = *step.exit;
  if (step.detour) j["detour"] = true;
  if (!step.landmarks.empty()) j["landmarks"] = step.landmarks;
  return j;
}

nlohmann::ordered_json planToJson(const Plan& plan) {
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const auto& step : plan.steps) steps.push_back(stepToJson(step));
  nlohmann::ordered_json j;
  j["steps"] = steps;
  j["detour"] = plan.detour;
  return j;
}

std::string dumpJson(const nlohmann::ordered_json& value) {
  if (value.is_object()) {
    std::string out = "{";
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      out += (first ? "" : ", ") + nlohmann::ordered_json(it.key()).dump() + ": " + dumpJson(it.value());
      first = false;
    }
    return out + "}";
  }
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + dumpJson(value[i]);
    return out + "]";
  }
  return value.dump();
}

void appendPlanJson(std::string& out, const Plan& plan) {
  out += "{\"steps\": [";
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    if (i) out += ", ";
    out += "{\"step\": ";
    out += std::to_string(step.step);
    out += ", \"junction\": \"";
    out += ir::junctionKindName(step.junction);
    out += "\", \"maneuver\": ";
    if (step.maneuver) {
      out += '"';
      out += ir::actionName(*step.maneuver);
      out += '"';
    } else {
      out += "null";
    }
    if (step.exit) {
      out += ", \"exit\": ";
      out += std::to_string(*step.exit);
    }
    if (step.detour) out += ", \"detour\": true";
    if (!step.landmarks.empty()) {
      out += ", \"landmarks\": [";
      for (std::size_t l = 0; l < step.landmarks.size(); ++l)
        out += (l ? ", " : "") + nlohmann::ordered_json(step.landmarks[l]).dump();  // quoted names escaped
      out += "]";
    }
    out += "}";
  }
  out += plan.detour ? "], \"detour\": true}" : "], \"detour\": false}";
}

std::string planToText(const Plan& plan) {
  std::string out;
  for (const auto& step : plan.steps) {
    if (!out.empty()) out += ", ";
    out += std::to_string(step.step);
    out += ' ';
    out += ir::junctionKindName(step.junction);
    out += ": ";
    out += step.maneuver ? ir::actionName(*step.maneuver) : std::string_view("none");
    if (step.exit) {
      out += " (exit ";
      out += std::to_string(*step.exit);
      out += ')';
    }
    if (step.detour) out += " [detour]";
    for (const auto& landmark : step.landmarks) {
      out += " @";
      out += landmark;
    }
  }
  if (out.empty()) out = "(no junctions)";
  return out;
}

bool planFollows(const Plan& plan, const ir::ManeuverSequence& expected) {
  if (expected.steps.size() > plan.steps.size()) return false;
  for (std::size_t i = 0; i < expected.steps.size(); ++i) {
    const ir::ManeuverStep& want = expected.steps[i];
    const PlanStep& got = plan.steps[i];
    if (want.junction != ir::JunctionKind::Unknown && got.junction != want.junction) return false;
    if (!want.landmark.empty() &&
        std::find(got.landmarks.begin(), got.landmarks.end(), want.landmark) == got.landmarks.end())
      return false;
    switch (want.action) {
      case ir::Action::Any: break;
      case ir::Action::Exit:
        if (got.junction != ir::JunctionKind::Roundabout || got.exit != want.exit) return false;
        break;
      default:
        if (got.maneuver != want.action) return false;
    }
  }
  return true;
}

}  // namespace humanav::planner
