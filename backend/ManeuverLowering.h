// Lowering of the Maneuver IR (ir/Maneuver.h) to constraints over the knowledge base's predicates,
// as IR statements that the emitters print for DLV or clingo. The output is built only from
// validated IR values: junction numbers, the fixed maneuver vocabulary (cross_left, cross_straight,
// cross_right, u_turn, take_exit, junction) and landmark names of the landmark sort. Each
// statement keeps the range of the words it came from and a comment saying what it requires.
//
//   a step at junction N          :- not cross_left(N).        (ID0 of the paper, one per step)
//                                 :- not take_exit(N,2).       :- not junction(N,intersection).
//   a step at landmark L          :- landmark(T,L), not cross_right(T).
//   junctions before it           :- before_landmark(T,L), not cross_straight(T).
//                                 :- step(T), #count{T0 : landmark(T0,L)} = 0, not cross_straight(T).
//   the k-th junction after it    :- landmark(T,L), step(T1), T1 = T+k, not cross_left(T1).
//
// When steps come before the landmark (junctions 1..c), the landmark rules add `T > c`.
#pragma once

#include "backend/Emitter.h"
#include "ir/Ir.h"
#include "ir/Maneuver.h"

namespace humanav::backend {

//   the n-th junction with feature F (counted after junction c, or from the car):
//                                 :- feature(T,F), #count{S : feature(S,F), S > c, S <= T} = n, not cross_left(T).
//   junctions before it           :- step(T1), #count{S : feature(S,F), S > c, S <= T1} < n, not cross_straight(T1).
//
// A second landmark or counted feature after the first is not lowered (`unsupported` says so and
// the program stops before it): lower the sequence a scenario placed instead.
ir::Program lowerManeuvers(const ir::ManeuverSequence& sequence, std::string* unsupported = nullptr);

// lowerManeuvers, emitted for `target` (Dialect::Dlv or Dialect::Clingo).
EmitResult emitManeuvers(const ir::ManeuverSequence& sequence, Dialect target, DiagnosticEngine& diagnostics);

}  // namespace humanav::backend
