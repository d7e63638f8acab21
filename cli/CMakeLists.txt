# The humanav CLI. The commands live in an OBJECT library so that their static registration
# (registerCommand in each cmd_*.cc) is never dropped by the linker, as it would be from an archive.
# cmd_*.cc is globbed so that commands written by other engineers are picked up when they appear.
foreach(required humanav_frontend humanav_kb humanav_backend humanav_solver humanav_passes)
  if(NOT TARGET ${required})
    message(STATUS "humanav CLI: ${required} is not defined yet; the CLI is not built")
    return()
  endif()
endforeach()

file(GLOB humanav_cli_commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc")
# Every .cc here but main.cc is the CLI library (cmd_*.cc are globbed above only to name them).
file(GLOB humanav_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
list(REMOVE_ITEM humanav_cli_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cc")
add_library(humanav_cli_lib OBJECT ${humanav_cli_sources})
target_include_directories(humanav_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(humanav_cli_lib PRIVATE ${HUMANAV_WARNINGS})
target_compile_definitions(humanav_cli_lib PRIVATE HUMANAV_VERSION="${PROJECT_VERSION}")
target_link_libraries(humanav_cli_lib PUBLIC humanav_passes humanav_frontend humanav_kb humanav_backend humanav_solver
                      humanav_ir fmt::fmt nlohmann_json::nlohmann_json)
# The planner layer is optional: its commands appear when its library exists.
if(TARGET humanav_planner)
  target_link_libraries(humanav_cli_lib PUBLIC humanav_planner)
endif()
if(TARGET humanav_planner)
  target_compile_definitions(humanav_cli_lib PUBLIC HUMANAV_HAVE_PLANNER=1)
endif()
# The LLM layer (llm/: reply assessment, the client and the repair loop) sits below the CLI.
if(TARGET humanav_llm)
  target_link_libraries(humanav_cli_lib PUBLIC humanav_llm)
endif()

add_executable(humanav main.cc)
target_compile_options(humanav PRIVATE ${HUMANAV_WARNINGS})
target_compile_definitions(humanav PRIVATE HUMANAV_VERSION="${PROJECT_VERSION}")
target_link_libraries(humanav PRIVATE humanav_cli_lib)
set_target_properties(humanav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
