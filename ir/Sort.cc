#include "ir/Sort.h"

#include <algorithm>
#include <array>

namespace humanav::ir {
namespace {

struct SortInfo {
  std::string_view name;
  std::string_view description;
};

constexpr std::array<SortInfo, static_cast<std::size_t>(Sort::Count)> kSorts = {{
#define HUMANAV_SORT_INFO(Name, Spelling, Doc) {Spelling, Doc},
    HUMANAV_SORTS(HUMANAV_SORT_INFO)
#undef HUMANAV_SORT_INFO
}};

constexpr std::array<std::string_view, 2> kJunctionKinds = {"intersection", "roundabout"};
constexpr std::array<std::string_view, 4> kDirections = {"left", "straight", "right", "back"};
constexpr std::array<std::string_view, 2> kSides = {"left", "right"};
constexpr std::array<std::string_view, 4> kHeadings = {"n", "e", "s", "w"};
constexpr std::array<std::string_view, 2> kTrafficSides = {"right", "left"};
constexpr std::array<std::string_view, 2> kPatternTags = {"same", "other"};
constexpr std::array<std::string_view, 3> kFeatures = {"traffic_light", "stop_sign", "t_junction"};

}  // namespace

std::string_view sortName(Sort sort) { return kSorts.at(static_cast<std::size_t>(sort)).name; }
std::string_view sortDescription(Sort sort) { return kSorts.at(static_cast<std::size_t>(sort)).description; }

std::optional<Sort> parseSort(std::string_view name) {
  for (std::size_t i = 0; i < kSorts.size(); ++i)
    if (kSorts[i].name == name) return static_cast<Sort>(i);
  return std::nullopt;
}

std::span<const std::string_view> sortConstants(Sort sort) {
  switch (sort) {
    case Sort::JunctionKind: return kJunctionKinds;
    case Sort::Direction: return kDirections;
    case Sort::Side: return kSides;
    case Sort::Heading: return kHeadings;
    case Sort::TrafficSide: return kTrafficSides;
    case Sort::PatternTag: return kPatternTags;
    case Sort::Feature: return kFeatures;
    default: return {};
  }
}

std::optional<IntegerRange> sortIntegerRange(Sort sort, std::int64_t horizon) {
  std::optional<std::int64_t> horizon_bound;
  if (horizon > 0) horizon_bound = horizon;
  switch (sort) {
    case Sort::Step: return IntegerRange{1, horizon_bound};
    case Sort::Stage: return IntegerRange{0, horizon_bound};
    case Sort::Exit:
    case Sort::TurnIndex: return IntegerRange{1, 4};
    case Sort::Coordinate: return IntegerRange{0, std::nullopt};
    default: return std::nullopt;
  }
}

bool sortAdmits(Sort sort, const Term& term, std::int64_t horizon) {
  if (!term.isGround()) return true;
  // `step(1..2)`, `exit(J, 1;2)`: every value the interval or the pool stands for. An empty interval
  // (`3..1`) stands for none, which no sort refuses.
  if (term.kind == TermKind::Pool)
    return std::all_of(term.args.begin(), term.args.end(),
                       [&](const Term& element) { return sortAdmits(sort, element, horizon); });
  if (term.kind == TermKind::Interval && term.args.size() == 2) {
    const Term& low = term.args[0];
    const Term& high = term.args[1];
    if (low.kind != TermKind::Integer || high.kind != TermKind::Integer) return true;  // arithmetic: unknown here
    return low.value > high.value || (sortAdmits(sort, low, horizon) && sortAdmits(sort, high, horizon));
  }
  if (auto range = sortIntegerRange(sort, horizon)) {
    if (term.kind != TermKind::Integer) return false;
    return term.value >= range->low && (!range->high || term.value <= *range->high);
  }
  // Landmarks are an open sort: any constant or string names one.
  if (sort == Sort::Landmark) return term.kind == TermKind::Constant || term.kind == TermKind::String;
  if (term.kind != TermKind::Constant) return false;
  for (std::string_view constant : sortConstants(sort))
    if (term.name.str() == constant) return true;
  return false;
}

std::string_view predicateRoleName(PredicateRole role) {
  switch (role) {
    case PredicateRole::Input: return "input";
    case PredicateRole::Output: return "output";
    case PredicateRole::Internal: return "internal";
  }
  return "output";
}

std::string PredicateSignature::display() const { return std::string(name.str()) + "/" + std::to_string(arity()); }

std::string PredicateSignature::typed() const {
  std::string out(name.str());
  if (arguments.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    if (i) out += ", ";
    out += sortName(arguments[i]);
  }
  out += ')';
  return out;
}

}  // namespace humanav::ir
