# The ANTLR4 grammar, generated into the build tree (never committed). Debian's antlr4_generate()
# helper is broken, so the tool is called directly. Generated code is compiled without -Werror and
# with -fno-char8_t (4.7.2 output uses u8 literals as char under C++20).
set(HUMANAV_GRAMMAR_OUT "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(HUMANAV_GRAMMAR_SOURCES
  "${HUMANAV_GRAMMAR_OUT}/AspLexer.cpp"
  "${HUMANAV_GRAMMAR_OUT}/AspParser.cpp")
set(HUMANAV_GRAMMAR_HEADERS
  "${HUMANAV_GRAMMAR_OUT}/AspLexer.h"
  "${HUMANAV_GRAMMAR_OUT}/AspParser.h")

add_custom_command(
  OUTPUT ${HUMANAV_GRAMMAR_SOURCES} ${HUMANAV_GRAMMAR_HEADERS}
  COMMAND "${ANTLR4_TOOL}" -Dlanguage=Cpp -no-listener -no-visitor -package humanav_grammar
          -o "${HUMANAV_GRAMMAR_OUT}" -Xexact-output-dir
          "${CMAKE_CURRENT_SOURCE_DIR}/AspLexer.g4"
  COMMAND "${ANTLR4_TOOL}" -Dlanguage=Cpp -no-listener -no-visitor -package humanav_grammar
          -o "${HUMANAV_GRAMMAR_OUT}" -Xexact-output-dir -lib "${HUMANAV_GRAMMAR_OUT}"
          "${CMAKE_CURRENT_SOURCE_DIR}/AspParser.g4"
  COMMAND ${CMAKE_COMMAND} -DFILE=${HUMANAV_GRAMMAR_OUT}/AspLexer.cpp -DCLASS=AspLexer -DINPUT_TYPE=CharStream
          -P "${CMAKE_CURRENT_SOURCE_DIR}/lazy_atn.cmake"
  COMMAND ${CMAKE_COMMAND} -DFILE=${HUMANAV_GRAMMAR_OUT}/AspParser.cpp -DCLASS=AspParser -DINPUT_TYPE=TokenStream
          -P "${CMAKE_CURRENT_SOURCE_DIR}/lazy_atn.cmake"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/AspLexer.g4" "${CMAKE_CURRENT_SOURCE_DIR}/AspParser.g4"
          "${CMAKE_CURRENT_SOURCE_DIR}/lazy_atn.cmake"
  COMMENT "Generating the ASP parser with ANTLR"
  VERBATIM)

add_library(humanav_grammar STATIC ${HUMANAV_GRAMMAR_SOURCES})
target_compile_options(humanav_grammar PRIVATE -fno-char8_t -w)
target_include_directories(humanav_grammar SYSTEM PUBLIC "${HUMANAV_GRAMMAR_OUT}" "${ANTLR4_INCLUDE}")
target_link_libraries(humanav_grammar PUBLIC ${ANTLR4_RUNTIME})
