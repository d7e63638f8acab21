# Golden tests: every tests/golden/**/*.lp, *.dl and *.md file is one ctest case, run through the
# real humanav binary by golden_runner (expectations in the file's comments, optional sidecars
# NAME.clingo.lp, NAME.dl, NAME.sol; see tests/golden/README.md). The glob is re-run at build time,
# so a new case appears without re-running cmake by hand.
if(NOT TARGET humanav)
  message(STATUS "golden tests: the humanav CLI is not built; skipped")
  return()
endif()

add_executable(golden_runner ${CMAKE_CURRENT_SOURCE_DIR}/golden/runner/golden_runner.cc)
target_compile_options(golden_runner PRIVATE ${HUMANAV_WARNINGS})
target_link_libraries(golden_runner PRIVATE nlohmann_json::nlohmann_json)

set(golden_dir "${CMAKE_CURRENT_SOURCE_DIR}/golden")
# The clingo binary, when installed, is the oracle for the answer-set sidecars (NAME.sol).
set(golden_oracle "")
if(IS_ABSOLUTE "${HUMANAV_CLINGO_BIN}")  # found (tests/CMakeLists.txt)
  set(golden_oracle "${HUMANAV_CLINGO_BIN}")
endif()
file(GLOB_RECURSE golden_candidates CONFIGURE_DEPENDS RELATIVE "${golden_dir}"
     "${golden_dir}/*.lp" "${golden_dir}/*.dl" "${golden_dir}/*.md")
foreach(case IN LISTS golden_candidates)
  get_filename_component(case_name "${case}" NAME)
  get_filename_component(case_dir "${case}" DIRECTORY)
  get_filename_component(case_stem "${case}" NAME_WE)
  if(case_name STREQUAL "README.md" OR case_name MATCHES "\\.clingo\\.lp$")
    continue()  # documentation and emitted-code sidecars
  endif()
  if(case_name MATCHES "\\.dl$")
    set(stem_path "${golden_dir}/${case_dir}/${case_stem}")
    if(EXISTS "${stem_path}.lp" OR EXISTS "${stem_path}.md")
      continue()  # the DLV sidecar of NAME.lp / NAME.md
    endif()
  endif()
  add_test(NAME "golden/${case}" COMMAND golden_runner $<TARGET_FILE:humanav> "${golden_dir}/${case}" ${golden_oracle})
  set_tests_properties("golden/${case}" PROPERTIES LABELS "golden" TIMEOUT 60)
endforeach()
