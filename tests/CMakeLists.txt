find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer: tests/unit/<layer>/*_test.cc -> humanav_<layer>_tests.
# A layer's tests link that layer (and what it builds on) only. Each gtest case is its own ctest
# case, unless HUMANAV_UNIT_WHOLE_BINARIES is on (one case per binary: unit/<layer>).
option(HUMANAV_UNIT_WHOLE_BINARIES "Register each unit test binary as one ctest case" OFF)
set(HUMANAV_TEST_LAYERS ir frontend kb backend solver planner passes llm cli)
set(HUMANAV_TEST_DEPS_ir humanav_ir)
set(HUMANAV_TEST_DEPS_frontend humanav_frontend)
set(HUMANAV_TEST_DEPS_kb humanav_kb)
set(HUMANAV_TEST_DEPS_backend humanav_backend humanav_frontend)
set(HUMANAV_TEST_DEPS_solver humanav_solver humanav_backend humanav_frontend)
set(HUMANAV_TEST_DEPS_planner humanav_planner)
set(HUMANAV_TEST_DEPS_passes humanav_passes humanav_frontend)
set(HUMANAV_TEST_DEPS_llm humanav_llm)
set(HUMANAV_TEST_DEPS_cli humanav_cli_lib)
foreach(layer IN LISTS HUMANAV_TEST_LAYERS)
  file(GLOB tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/${layer}/*_test.cc")
  list(GET HUMANAV_TEST_DEPS_${layer} 0 main_dep)
  if(tests AND TARGET ${main_dep})
    add_executable(humanav_${layer}_tests ${tests})
    target_compile_options(humanav_${layer}_tests PRIVATE ${HUMANAV_WARNINGS})
    target_compile_definitions(humanav_${layer}_tests PRIVATE
      HUMANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HUMANAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
    target_link_libraries(humanav_${layer}_tests PRIVATE ${HUMANAV_TEST_DEPS_${layer}} GTest::gtest GTest::gtest_main GTest::gmock)
    # NO_PRETTY_VALUES: a case is named by its index (or its name generator), never by its printed
    # value, which for a struct is its raw bytes, pointers included: the names changed with every build.
    if(HUMANAV_UNIT_WHOLE_BINARIES)
      # One ctest case per binary, all its cases in one process: the sanitized CI stage pays the
      # sanitizers' start-up and leak check 9 times instead of once per case (docs/testing.md).
      add_test(NAME unit/${layer} COMMAND humanav_${layer}_tests)
      set_tests_properties(unit/${layer} PROPERTIES LABELS "${layer};unit" TIMEOUT 1500)
    else()
      gtest_discover_tests(humanav_${layer}_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS ${layer})
    endif()
  endif()
endforeach()

# The clingo binary, the oracle of the suite's comparisons. When it is not installed the runners
# are given the bare name "clingo", find no such file and skip their comparisons, saying so.
find_program(HUMANAV_CLINGO_BIN clingo)
if(NOT HUMANAV_CLINGO_BIN)
  set(HUMANAV_CLINGO_BIN clingo)
endif()

# One ctest case per script: humanav_add_script_tests(PREFIX LABEL TIMEOUT SCRIPT...) registers
# PREFIX/<script name> as `bash SCRIPT humanav clingo`. Scripts named *lib.sh are helpers, not tests.
function(humanav_add_script_tests prefix label timeout)
  find_program(HUMANAV_BASH bash REQUIRED)
  foreach(script IN LISTS ARGN)
    get_filename_component(name "${script}" NAME_WE)
    if(name MATCHES "lib$")
      continue()
    endif()
    add_test(NAME "${prefix}/${name}" COMMAND ${HUMANAV_BASH} "${script}" $<TARGET_FILE:humanav> ${HUMANAV_CLINGO_BIN})
    set_tests_properties("${prefix}/${name}" PROPERTIES LABELS "${label}" TIMEOUT ${timeout})
  endforeach()
endfunction()

# Golden, conformance and CLI tests register themselves in these files (owned by their authors).
foreach(extra golden conformance cli security security/limits style llm)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${extra}.cmake")
    include("${CMAKE_CURRENT_SOURCE_DIR}/${extra}.cmake")
  endif()
endforeach()
