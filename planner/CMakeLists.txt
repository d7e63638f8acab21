# The semantic navigation planner: plans, verification, explanations and incremental driving.
# It builds on every lower layer; until they all exist the planner is not built.
foreach(required humanav_frontend humanav_kb humanav_backend humanav_solver)
  if(NOT TARGET ${required})
    message(STATUS "planner: ${required} is not defined yet; the planner is not built")
    return()
  endif()
endforeach()

# The built-in handbook compiled at build time (planner/CompiledKb.h): a host tool built from our
# own parser and emitter writes its clingo text and source map into the build tree (never in git).
add_executable(humanav_kbc tools/kbc.cc)
target_include_directories(humanav_kbc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(humanav_kbc PRIVATE ${HUMANAV_WARNINGS})
target_link_libraries(humanav_kbc PRIVATE humanav_kb humanav_backend humanav_frontend)
set(HUMANAV_COMPILED_KB_CC "${CMAKE_CURRENT_BINARY_DIR}/CompiledHandbook.cc")
add_custom_command(
  OUTPUT "${HUMANAV_COMPILED_KB_CC}"
  COMMAND humanav_kbc "${HUMANAV_COMPILED_KB_CC}"
  DEPENDS humanav_kbc
  COMMENT "Compiling the built-in handbook for clingo"
  VERBATIM)

humanav_library(humanav_planner
  SOURCES Plan.cc PlanPicture.cc Svg.cc HtmlReport.cc Problem.cc Fragment.cc RouteBound.cc Symbolic.cc Planner.cc
          Verify.cc Drive.cc Explain.cc Describe.cc CompiledKb.cc "${HUMANAV_COMPILED_KB_CC}"
  DEPS humanav_solver humanav_kb humanav_backend humanav_frontend)
