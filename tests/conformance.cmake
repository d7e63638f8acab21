# Conformance tests against programs and inputs that nobody here wrote. Each block has an owner;
# keep the blocks separate.

# ---------------------------------------------------------------------------------------------
# conformance: DLV2 parser corpus and bad input (owner: ci)
# Both drive the real `humanav` binary. Under the sanitizers, `ulimit -v` is off (ASan reserves
# terabytes of address space) and the hang detector is more generous.
if(TARGET humanav)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  if(HUMANAV_SANITIZE)
    set(HUMANAV_CONFORMANCE_LIMITS --timeout 240 --memory-limit-mib 0)
  else()
    set(HUMANAV_CONFORMANCE_LIMITS --timeout 60 --memory-limit-mib 2048)
  endif()

  # The corpus is read from ../shared beside the source tree at run time; absent: skipped (77).
  add_test(NAME conformance.dlv2_corpus
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/conformance/dlv2_corpus_test.py"
            --humanav $<TARGET_FILE:humanav> --corpus "${PROJECT_SOURCE_DIR}/../shared/corpora/dlv2-parser"
            --jobs 2 ${HUMANAV_CONFORMANCE_LIMITS})
  set_tests_properties(conformance.dlv2_corpus PROPERTIES LABELS "conformance" SKIP_RETURN_CODE 77
    TIMEOUT 3000 PROCESSORS 2)

  # One test per bad input; big inputs are generated into the build tree and deleted afterwards.
  # The cases are listed by the script itself, so a new case needs no edit here.
  execute_process(COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/conformance/bad_input_test.py" --list
    OUTPUT_VARIABLE HUMANAV_BAD_INPUT_CASES OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  string(REPLACE "\n" ";" HUMANAV_BAD_INPUT_CASES "${HUMANAV_BAD_INPUT_CASES}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/conformance/bad_input_test.py")
  foreach(case IN LISTS HUMANAV_BAD_INPUT_CASES)
    add_test(NAME conformance.bad_input.${case}
      COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/conformance/bad_input_test.py"
              --humanav $<TARGET_FILE:humanav> --workdir "${CMAKE_CURRENT_BINARY_DIR}/bad_input/${case}"
              --case ${case} ${HUMANAV_CONFORMANCE_LIMITS})
    set_tests_properties(conformance.bad_input.${case} PROPERTIES LABELS "conformance;bad_input" TIMEOUT 600)
  endforeach()
endif()
# ------------------------------------------------------------------------- end of block (ci)

# ---------------------------------------------------------------------------------------------
# conformance: emitter round trips over the gringo examples, clingo binary as oracle (owner: be)
# Exit code 77 (skipped) when /usr/share/doc/gringo/examples or the clingo binary is absent.
if(TARGET humanav_backend AND TARGET humanav_frontend)
  add_executable(humanav_roundtrip "${CMAKE_CURRENT_SOURCE_DIR}/conformance/roundtrip_main.cc")
  target_compile_options(humanav_roundtrip PRIVATE ${HUMANAV_WARNINGS})
  target_link_libraries(humanav_roundtrip PRIVATE humanav_backend humanav_frontend nlohmann_json::nlohmann_json fmt::fmt)
  add_test(NAME conformance.roundtrip
    COMMAND humanav_roundtrip --examples /usr/share/doc/gringo/examples
            --cases "${CMAKE_CURRENT_SOURCE_DIR}/conformance/roundtrip_cases.txt"
            --clingo "${HUMANAV_CLINGO_BIN}" --work "${CMAKE_CURRENT_BINARY_DIR}/roundtrip" --timeout 10)
  set_tests_properties(conformance.roundtrip PROPERTIES LABELS "conformance" SKIP_RETURN_CODE 77 TIMEOUT 3000)
  # DLV2's parser tests read as DLV2, emitted for clingo and through DLV; skipped when ../shared is absent.
  add_test(NAME conformance.roundtrip_dlv2
    COMMAND humanav_roundtrip --dlv2-corpus "${PROJECT_SOURCE_DIR}/../shared/corpora/dlv2-parser"
            --clingo "${HUMANAV_CLINGO_BIN}" --work "${CMAKE_CURRENT_BINARY_DIR}/roundtrip_dlv2" --timeout 10)
  set_tests_properties(conformance.roundtrip_dlv2 PROPERTIES LABELS "conformance" SKIP_RETURN_CODE 77 TIMEOUT 3000)
endif()
# ------------------------------------------------------------------------- end of block (be)

# ---------------------------------------------------------------------------------------------
# conformance: no false alarms from the checks (owner: lint)
# `humanav check` must report no error on a clingo example that clingo grounds, nor on a DLV2
# corpus program whose .printed form clingo grounds; prints the warnings per id. Skipped (77)
# when the clingo binary is absent; each corpus is skipped on its own when absent.
if(TARGET humanav)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME conformance.lint_no_false_alarms
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/conformance/lint_corpus_test.py"
            --humanav $<TARGET_FILE:humanav> --clingo "${HUMANAV_CLINGO_BIN}"
            --cases "${CMAKE_CURRENT_SOURCE_DIR}/conformance/roundtrip_cases.txt"
            --corpus "${PROJECT_SOURCE_DIR}/../shared/corpora/dlv2-parser" --jobs 2)
  set_tests_properties(conformance.lint_no_false_alarms PROPERTIES LABELS "conformance" SKIP_RETURN_CODE 77
    TIMEOUT 3000 PROCESSORS 2)
endif()
# ------------------------------------------------------------------------- end of block (lint)

# ---------------------------------------------------------------------------------------------
# conformance: round-trip fuzzing of the emitters, clingo binary as oracle (owner: harden-semantics)
# 300 generated programs with fixed seeds, each emitted for clingo and through DLV and back, solved
# by clingo before and after; skipped (77) without the clingo binary. The long run is
# scripts/fuzz-roundtrip.sh.
if(TARGET humanav)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME conformance.roundtrip_fuzz
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/conformance/roundtrip_fuzz.py"
            --humanav $<TARGET_FILE:humanav> --clingo "${HUMANAV_CLINGO_BIN}" --seeds 0:300 --jobs 2
            --work "${CMAKE_CURRENT_BINARY_DIR}/roundtrip_fuzz")
  set_tests_properties(conformance.roundtrip_fuzz PROPERTIES LABELS "conformance" SKIP_RETURN_CODE 77
    TIMEOUT 900 PROCESSORS 2)
  # Safety like clingo: 300 generated rules binding X only through arithmetic, humanav check against
  # clingo's own "'X' is unsafe".
  add_test(NAME conformance.safety_fuzz
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/conformance/safety_fuzz.py"
            --humanav $<TARGET_FILE:humanav> --clingo "${HUMANAV_CLINGO_BIN}" --seeds 0:300 --jobs 2)
  set_tests_properties(conformance.safety_fuzz PROPERTIES LABELS "conformance" SKIP_RETURN_CODE 77
    TIMEOUT 900 PROCESSORS 2)
endif()
# ------------------------------------------------------------------- end of block (harden-semantics)
