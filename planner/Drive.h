// `drive`: replanning as sensor events arrive, incrementally. The problem is grounded with the
// junction kinds of every junction and each reported fact as #external atoms (false until
// reported); each event assigns the externals it reports and solves again on the same grounding
// (multi-shot). A report that is not declared yet (a blocked road, a landmark, ...) is declared by
// a new grounding, silently; one with a constant not known in advance (a new landmark) or outside
// the schema's sensor inputs re-grounds and says so.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "planner/Planner.h"
#include "planner/Problem.h"
#include "planner/Verify.h"

namespace humanav::planner {

// A landmark the instruction says the car will see (ir::Sighting, placed on the junctions from the
// car): at junction `junction`, or (`between`) on the road after it, which the sensors may report at
// either end (junction `junction` or the next one).
struct ExpectedSighting {
  std::string landmark;
  int junction = 0;  // 0 with `between`: the road before the first junction
  bool between = false;
};

struct DriveOptions {
  std::size_t model_limit = 100;            // plans enumerated per event (0 = all)
  bool incremental = true;                  // false: a fresh solver per event (the benchmark's baseline)
  std::vector<std::string> landmarks;       // landmark names to declare up front besides those in the inputs
  std::vector<ExpectedSighting> sightings;  // checked against every landmark an event reports
};

// A landmark reported at a junction where no sighting of the instruction expects it: a sign that the
// car is off the described route. Not a constraint: the plans are not changed by it.
struct OffRouteSighting {
  std::string landmark;
  int reported = 0;           // the junction the sensors report it at
  ExpectedSighting expected;  // where the instruction said it would be
  SourceRange range;          // the event's line
};

struct NextManeuver {
  int step = 0;
  std::optional<ir::Action> maneuver;  // nullopt when the plans disagree
  std::optional<int> exit;             // when every plan takes the same exit
  bool certain = false;                // every answer set (not only those enumerated) agrees
  std::vector<std::string> options;    // the maneuvers the plans offer when they disagree
};

struct DriveUpdate {
  std::size_t event = 0;
  PlanResult plans;
  std::optional<NextManeuver> next;
  bool impossible = false;
  std::vector<ConflictEntry> conflict;      // impossible: the reports and constraints that conflict
  std::vector<SensorFact> facts;            // what this event reported
  bool regrounded = false;                  // the event needed a new grounding (a constant not known in advance)
  std::vector<OffRouteSighting> off_route;  // landmarks reported away from where the instruction placed them
  std::string message;
  double seconds = 0;  // time spent solving this event
};

class DriveSession {
 public:
  // `problem` must outlive the session. `known_facts`: facts that may be reported later (e.g. the
  // whole event file when it is read ahead), so their constants are declared up front.
  DriveSession(const Problem& problem, SourceManager& sources, DiagnosticEngine& diagnostics, DriveOptions options = {},
               const std::vector<SensorFact>& known_facts = {});
  ~DriveSession();

  bool start();  // grounds; false on a grounding error (diagnosed)
  // The plans before any event (event 0).
  DriveUpdate initial();
  // Applies one event's facts and replans.
  DriveUpdate apply(const std::vector<SensorFact>& facts);
  // The car has passed junction `step` (its maneuver is then fixed to the agreed one).
  void passed(int step);
  // The `passed` event: the car left junction `step` (1..horizon). Every junction up to it that is
  // not passed yet is passed with the maneuver all answer sets agree on, and the drive replans from
  // the next one (`next` moves on). A junction whose maneuver the plans do not agree on stops the
  // walk: the update's message says so and `next` stays there.
  DriveUpdate pass(int step);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The landmark facts among `facts` that no sighting of their landmark expects at that junction, one
// entry per sighting of the landmark (none for a landmark the instruction did not describe).
std::vector<OffRouteSighting> offRouteSightings(const std::vector<ExpectedSighting>& sightings,
                                                const std::vector<SensorFact>& facts);
// "the bank was expected at junction 3 but is reported at junction 2"
std::string offRouteText(const OffRouteSighting& sighting);
// The update for a person (`drive --format text`): "event 2: next junction 1: straight; 4 plans",
// then one indented line for each landmark off the route, and the message (the conflict, when
// impossible).
std::string driveUpdateText(const DriveUpdate& update);

// `timing` adds "ms": the time the event took (for benchmarks; not deterministic).
nlohmann::ordered_json driveUpdateToJson(const DriveUpdate& update, bool timing = false);
// dumpJson(driveUpdateToJson(update, timing)) with `stats` (when given) as a last member "stats",
// written without building the JSON value of every plan.
std::string driveUpdateLine(const DriveUpdate& update, bool timing = false,
                            const nlohmann::ordered_json* stats = nullptr);

// Every sensor fact the schema allows over the horizon, each behind an external `hv_in(FACT)` with
// a bridge rule `p(V0,..) :- hv_in(p(V0,..)).` per predicate.
struct SensorExternals {
  std::string text;             // clingo: the bridge rules and #external declarations
  std::set<std::string> facts;  // the facts covered, e.g. "sensed(2,roundabout)"
};
SensorExternals sensorExternals(int horizon, const std::set<std::string>& landmarks);
// The external atom behind a sensor fact: "hv_in(sensed(2,roundabout))".
std::string sensorAtom(const std::string& fact);

}  // namespace humanav::planner
