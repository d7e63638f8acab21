// How long a route the symbolic verifier must check so that its verdict holds for every longer one
// (docs/planner.md, "Every route length", has the proof). The handbook is local in time: what holds
// at a junction depends on its own kind, maneuver and reports (the pose is derived, never
// constrained). Constraints that read only such local predicates, compare junction numbers with
// constants and each other (no arithmetic on them) and count with constant thresholds cannot tell
// a junction past every constant they name from another one: a plan that breaks the instruction,
// or a realisation it excludes, on a route longer than the bound stays one after deleting an
// uninvolved junction there. So a witness on any route implies one on a route of at most `to`.
// Anything the analysis does not cover leaves `proven` false with the reason.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "ir/Ir.h"

namespace humanav::planner {

struct RouteBound {
  int from = 1;         // the shortest route checked: the instruction's reach
  int to = 1;           // the longest route checked
  bool proven = false;  // no witness on routes from..to implies none on any longer route
  std::string reason;   // when not proven: why, in words (with the statement's text)
  SourceRange where;    // the statement the reason is about (may be invalid)
  // The terms of the bound (for --format json and docs): the largest number the constraints name,
  // the junctions one violated constraint involves, those the counts need.
  std::int64_t largest_number = 0;
  int witness_junctions = 0;
  int counted_junctions = 0;
};

struct RouteBoundOptions {
  int reach = 1;                           // the junctions the instruction speaks about (|expected|)
  std::int64_t largest_scenario_step = 0;  // the largest junction a scenario fact names
  bool builtin_kb = true;                  // the proof is about the built-in handbook
  int cap = 64;                            // never check longer routes than this
  int unproven_span = 4;                   // routes checked beyond the reach when no bound is derived
  int landmark_names = 0;                  // landmarks that may be placed (named by constraints, sequence, scenario)
  // (predicate, value) pairs that the scenario places and the check does not vary, e.g.
  // ("feature", "traffic_light"): at junctions up to largest_scenario_step only.
  std::set<std::pair<std::string, std::string>> sparse_values;
};

// `statements`: every constraint statement (rules, constraints, directives) in the fragment.
RouteBound deriveRouteBound(const std::vector<const ir::Statement*>& statements, const RouteBoundOptions& options,
                            const SourceManager& sources);

// Whether the analysis classifies a knowledge-base predicate of the built-in schema as local in
// time (its truth at junction T depends on T's own choices and reports only). Every predicate of
// kb/schema.def must be classified (tests/unit/planner/route_bound_test.cc).
// LandmarkOrder: whether T comes before or after a landmark's junction; unchanged by deleting a
// junction that holds no landmark, so the junctions that hold one are kept (counted_junctions).
// Prefix: depends on the junctions up to T only (the heading after T): fine at a junction the
// constraints name by its number (never deleted), route-wide when T is a variable.
enum class Locality : std::uint8_t { Local, Static, LandmarkOrder, Prefix, RouteWide, Unknown };
Locality predicateLocality(std::string_view name, std::size_t arity);

}  // namespace humanav::planner
