file(GLOB HUMANAV_CHECK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/checks/*.cc")
# The solver-backed checks (passes/SolverAnalysis.h) ask the planner's grounding of KB + program.
humanav_library(humanav_passes
  SOURCES PassManager.cc Registry.cc SolverAnalysis.cc ${HUMANAV_CHECK_SOURCES}
  DEPS humanav_ir humanav_planner)
