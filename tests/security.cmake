# Security cases (tests/security/, docs/SECURITY.md): run through the real humanav binary by
# tests/security/run_security.py, one ctest case per case file plus one for the breakout matrix.
# Case files other engineers add to tests/security/cases/ are picked up (the glob re-runs).
if(NOT TARGET humanav)
  message(STATUS "security tests: the humanav CLI is not built; skipped")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "security tests: no python3; skipped")
  return()
endif()
set(runner "${CMAKE_CURRENT_SOURCE_DIR}/security/run_security.py")
file(GLOB security_cases CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/security/cases/*.json")
foreach(case_file IN LISTS security_cases)
  get_filename_component(name "${case_file}" NAME_WE)
  add_test(NAME "security/${name}"
           COMMAND ${Python3_EXECUTABLE} ${runner} $<TARGET_FILE:humanav> ${HUMANAV_CLINGO_BIN} ${case_file})
  set_tests_properties("security/${name}" PROPERTIES LABELS "security" TIMEOUT 900)
endforeach()
add_test(NAME "security/breakouts"
         COMMAND ${Python3_EXECUTABLE} ${runner} $<TARGET_FILE:humanav> ${HUMANAV_CLINGO_BIN} --breakouts)
set_tests_properties("security/breakouts" PROPERTIES LABELS "security" TIMEOUT 900)

# The semantic suite of issue 15 (tests/security/semantics/): every constraint case gated and the
# verdict compared with a brute-force oracle (every route length n..n+4 and every scenario of a
# small junction world, solved by the clingo binary). One ctest case: the runner pools 2 workers.
add_test(NAME "security/semantics"
         COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/security/semantics/run_semantics.py"
                 $<TARGET_FILE:humanav> ${HUMANAV_CLINGO_BIN} --jobs 2)
set_tests_properties("security/semantics" PROPERTIES LABELS "security;semantics" TIMEOUT 1800 SKIP_RETURN_CODE 77)
