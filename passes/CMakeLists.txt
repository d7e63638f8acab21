file(GLOB HUMANAV_CHECK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/checks/*.cc")
file(GLOB HUMANAV_ANALYSIS_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/analyses/*.cc")
# The solver-backed checks (passes/SolverAnalysis.h) ask the planner's grounding of KB + program.
humanav_library(humanav_passes
  SOURCES PassManager.cc Registry.cc Knowledge.cc Suggestions.cc CheckSupport.cc SolverAnalysis.cc KbSetup.cc Repair.cc ${HUMANAV_ANALYSIS_SOURCES} ${HUMANAV_CHECK_SOURCES}
  DEPS humanav_planner humanav_kb humanav_frontend humanav_ir fmt::fmt absl::flat_hash_map absl::flat_hash_set)
