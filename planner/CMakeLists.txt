# The semantic navigation planner: plans, verification, explanations and incremental driving.
# It builds on every lower layer; until they all exist the planner is not built.
foreach(required humanav_frontend humanav_kb humanav_backend humanav_solver)
  if(NOT TARGET ${required})
    message(STATUS "planner: ${required} is not defined yet; the planner is not built")
    return()
  endif()
endforeach()
humanav_library(humanav_planner
  SOURCES Plan.cc Problem.cc Planner.cc Verify.cc Drive.cc Explain.cc Describe.cc
  DEPS humanav_solver humanav_kb humanav_backend humanav_frontend)
