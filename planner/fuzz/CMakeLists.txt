# libFuzzer targets for the untrusted inputs of the planner (scripts/fuzz.sh builds them with clang
# in build-fuzz, as frontend/fuzz/ is built): scenario JSON lines, the `drive` event stream and the
# `--expect` notation. Each checks that whatever it accepts becomes well-formed program text.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HUMANAV_FUZZ=ON needs clang: configure with CC=clang CXX=clang++ (see scripts/fuzz.sh)")
endif()
foreach(target scenario events expect)
  add_executable(humanav_${target}_fuzz ${target}_fuzz.cc)
  target_compile_options(humanav_${target}_fuzz PRIVATE ${HUMANAV_WARNINGS})
  target_link_options(humanav_${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(humanav_${target}_fuzz PRIVATE humanav_planner humanav_kb)
endforeach()
