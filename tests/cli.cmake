# CLI tests: each tests/cli/*.sh (except lib.sh) is one ctest case, run with bash against the real
# humanav binary and, where they compare, the clingo binary.
if(NOT TARGET humanav)
  message(STATUS "CLI tests: the humanav CLI is not built; skipped")
  return()
endif()
find_program(HUMANAV_BASH bash REQUIRED)
find_program(HUMANAV_CLINGO_BIN clingo)
if(NOT HUMANAV_CLINGO_BIN)
  set(HUMANAV_CLINGO_BIN clingo)  # the scripts skip their comparisons when it is missing
endif()
# The timeout is a hang detector: the sanitized binaries run 2-4x slower (cli/eval took 120 s under
# ASan on a loaded machine).
if(HUMANAV_SANITIZE)
  set(HUMANAV_CLI_TIMEOUT 480)
else()
  set(HUMANAV_CLI_TIMEOUT 180)
endif()
file(GLOB cli_scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh")
foreach(script IN LISTS cli_scripts)
  get_filename_component(name "${script}" NAME_WE)
  if(name STREQUAL "lib")
    continue()
  endif()
  add_test(NAME "cli/${name}" COMMAND ${HUMANAV_BASH} "${script}" $<TARGET_FILE:humanav> ${HUMANAV_CLINGO_BIN})
  set_tests_properties("cli/${name}" PROPERTIES LABELS "cli" TIMEOUT ${HUMANAV_CLI_TIMEOUT})
endforeach()
