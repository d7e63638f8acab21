# Benchmarks (owner: ci). Google Benchmark binaries are built here; the whole-process comparisons
# are bench/*.sh (numbers and commands in docs/PERFORMANCE.md). Never run as tests.
find_package(benchmark REQUIRED)

if(TARGET humanav_frontend)
  add_executable(humanav_parse_bench parse_bench.cc)
  target_compile_options(humanav_parse_bench PRIVATE ${HUMANAV_WARNINGS})
  target_link_libraries(humanav_parse_bench PRIVATE humanav_frontend benchmark::benchmark)
endif()
if(TARGET humanav_nl)
  add_executable(humanav_nl_reader_bench nl_reader_bench.cc)
  target_compile_options(humanav_nl_reader_bench PRIVATE ${HUMANAV_WARNINGS})
  target_compile_definitions(humanav_nl_reader_bench PRIVATE HUMANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(humanav_nl_reader_bench PRIVATE humanav_nl benchmark::benchmark)
endif()
if(TARGET humanav_ir)
  add_executable(humanav_symbol_bench symbol_bench.cc)
  target_compile_options(humanav_symbol_bench PRIVATE ${HUMANAV_WARNINGS})
  target_link_libraries(humanav_symbol_bench PRIVATE humanav_ir absl::flat_hash_set absl::hash benchmark::benchmark)
endif()

# ---------------------------------------------------------------------------------------------
# planner benchmarks (owner: planner engineer): they live in bench/planner.cmake.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/planner.cmake")
  include("${CMAKE_CURRENT_SOURCE_DIR}/planner.cmake")
endif()
