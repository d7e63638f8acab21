# ---------------------------------------------------------------------------------------------
# style: formatting is enforced by the suite, so CI (which runs the suite) enforces it.
add_test(NAME style/clang-format COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/style/clang_format.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(style/clang-format PROPERTIES LABELS "style" SKIP_RETURN_CODE 77 TIMEOUT 300)
