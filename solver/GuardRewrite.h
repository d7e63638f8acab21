// The guard rewrite behind Solver::addGuarded: every statement of a parsed clingo program gets the
// guard atom as one more body literal, so that switching the guard (an external) switches the whole
// group on or off without grounding it again (verify, drive, minimal conflicts).
#pragma once

#include <clingo.hh>
#include <vector>

namespace humanav::solver {

// Adds `guard` (a positive function symbol) to the body of every statement that has a body.
void addGuardLiteral(std::vector<Clingo::AST::Statement>& statements, const Clingo::Symbol& guard);

}  // namespace humanav::solver
