cmake_minimum_required(VERSION 3.20)
project(humanav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(HUMANAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HUMANAV_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(HUMANAV_TESTS "Build the tests" ON)
option(HUMANAV_BENCH "Build the benchmarks" ON)

if(HUMANAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to our own code only; generated ANTLR sources get their own flags in grammar/.
set(HUMANAV_WARNINGS -Wall -Wextra -Werror)
if(HUMANAV_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 with -fsanitize=address reports false -Wmaybe-uninitialized inside libstdc++'s <regex>
  # and std::function; the normal build keeps the warning.
  list(APPEND HUMANAV_WARNINGS -Wno-maybe-uninitialized)
endif()

# ccache, when installed, makes rebuilds in other worktrees and build dirs cheap (scripts/build.sh
# sets CCACHE_BASEDIR so that paths inside the checkout do not enter the hash).
find_program(HUMANAV_CCACHE ccache)
if(HUMANAV_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${HUMANAV_CCACHE}")
endif()

find_package(PkgConfig REQUIRED)
find_package(fmt REQUIRED)
find_package(absl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CURL REQUIRED)
find_package(Threads REQUIRED)

# clingo 5.4.1: the library from Debian's gringo package, headers fetched by scripts/setup.sh.
set(HUMANAV_CLINGO_INCLUDE "${CMAKE_BINARY_DIR}/_deps/clingo/include" CACHE PATH "clingo.h / clingo.hh")
if(NOT EXISTS "${HUMANAV_CLINGO_INCLUDE}/clingo.hh")
  message(FATAL_ERROR "clingo headers not found in ${HUMANAV_CLINGO_INCLUDE}; run scripts/setup.sh ${CMAKE_BINARY_DIR}")
endif()
find_library(HUMANAV_CLINGO_LIB NAMES clingo libclingo.so.3 PATHS /usr/lib /usr/lib/x86_64-linux-gnu REQUIRED)
add_library(clingo_lib INTERFACE)
target_include_directories(clingo_lib SYSTEM INTERFACE "${HUMANAV_CLINGO_INCLUDE}")
target_link_libraries(clingo_lib INTERFACE "${HUMANAV_CLINGO_LIB}")

find_program(ANTLR4_TOOL antlr4 REQUIRED)
find_path(ANTLR4_INCLUDE antlr4-runtime.h PATH_SUFFIXES antlr4-runtime REQUIRED)
find_library(ANTLR4_RUNTIME NAMES antlr4-runtime REQUIRED)

# Helper: one library per folder, our warnings, include root = repository root.
function(humanav_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HUMANAV_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

# Layers, lowest first: a folder uses only the folders added before it.
foreach(layer ir grammar frontend kb backend solver planner passes llm cli)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()

if(HUMANAV_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HUMANAV_BENCH AND EXISTS "${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
# The libFuzzer targets (clang only; scripts/fuzz.sh configures build-fuzz for them): the parser
# (ASP and LLM replies) and the planner's inputs (scenario JSON lines, events, --expect).
if(HUMANAV_FUZZ)
  add_subdirectory(frontend/fuzz)
  if(TARGET humanav_planner)
    add_subdirectory(planner/fuzz)
  endif()
endif()
