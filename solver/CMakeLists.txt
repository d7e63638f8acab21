# The embedded clingo 5.4.1 (see docs/solver.md).
# The solver reads backend::SourceMap; until backend/ builds its library, depend on the IR only.
if(TARGET humanav_backend)
  set(HUMANAV_SOLVER_BELOW humanav_backend)
else()
  set(HUMANAV_SOLVER_BELOW humanav_ir)
endif()
humanav_library(humanav_solver
  SOURCES Solver.cc ClingoMessage.cc InputGuard.cc GuardRewrite.cc MinimalConflict.cc
  DEPS ${HUMANAV_SOLVER_BELOW} clingo_lib fmt::fmt Threads::Threads)
