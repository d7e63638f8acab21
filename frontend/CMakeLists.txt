# The ASP frontend: statement scanner, ANTLR-driven statement parser and typed IR builder.
# LLM reply extraction (Reply.cc) is owned by another engineer and compiled in when present.
set(HUMANAV_FRONTEND_SOURCES
  Scanner.cc
  FastPath.cc
  Arithmetic.cc
  StatementParser.cc
  SyntaxErrors.cc
  TreeBuilder.cc
  TreeBuilderBodies.cc
  TreeBuilderTerms.cc
  TreeBuilderDirectives.cc
  DialectAdvice.cc
  Parser.cc)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Reply.cc")
  list(APPEND HUMANAV_FRONTEND_SOURCES Reply.cc)
endif()
# The English reader (frontend/nl/) is a library of its own, linked by everything that links the frontend.
add_subdirectory(nl)
humanav_library(humanav_frontend
  SOURCES ${HUMANAV_FRONTEND_SOURCES}
  DEPS humanav_ir humanav_nl fmt::fmt)
# ANTLR stays private: nothing above frontend sees its types or headers.
target_link_libraries(humanav_frontend PRIVATE humanav_grammar)
# The ANTLR headers come in as system headers (see grammar/); the runtime is built without char8_t.
set_source_files_properties(StatementParser.cc SyntaxErrors.cc TreeBuilder.cc TreeBuilderBodies.cc TreeBuilderTerms.cc
  TreeBuilderDirectives.cc PROPERTIES COMPILE_OPTIONS "-fno-char8_t")

