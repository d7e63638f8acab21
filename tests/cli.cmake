# CLI tests: each tests/cli/*.sh (except lib.sh) is one ctest case, run with bash against the real
# humanav binary and, where they compare, the clingo binary.
if(NOT TARGET humanav)
  message(STATUS "CLI tests: the humanav CLI is not built; skipped")
  return()
endif()
# The timeout is a hang detector: the sanitized binaries run 2-4x slower (cli/eval took 120 s under
# ASan on a loaded machine).
if(HUMANAV_SANITIZE)
  set(HUMANAV_CLI_TIMEOUT 480)
else()
  set(HUMANAV_CLI_TIMEOUT 180)
endif()
file(GLOB cli_scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh")
humanav_add_script_tests(cli cli ${HUMANAV_CLI_TIMEOUT} ${cli_scripts})
