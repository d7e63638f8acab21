# Resource-limit tests (issue 6): each tests/security/limits_*.sh (except limits_lib.sh) is one ctest
# case, run with bash against the real humanav binary (and the clingo binary, to show that it
# crashes where humanav contains the crash).
if(NOT TARGET humanav)
  message(STATUS "limits tests: the humanav CLI is not built; skipped")
  return()
endif()
file(GLOB limits_scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/limits_*.sh")
humanav_add_script_tests(security security 600 ${limits_scripts})
