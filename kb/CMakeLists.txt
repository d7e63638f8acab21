# The handbook is compiled into the library: a generated source holds its bytes (never in git).
set(HUMANAV_HANDBOOK_CC "${CMAKE_CURRENT_BINARY_DIR}/HandbookText.cc")
add_custom_command(
  OUTPUT "${HUMANAV_HANDBOOK_CC}"
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/handbook.dl -DOUTPUT=${HUMANAV_HANDBOOK_CC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_handbook.cmake
  DEPENDS handbook.dl embed_handbook.cmake
  COMMENT "Embedding kb/handbook.dl"
  VERBATIM)

# kb/ parses through the frontend; until the frontend library exists the layer is not built.
if(TARGET humanav_frontend)
  humanav_library(humanav_kb
    SOURCES Handbook.cc KnowledgeBase.cc Schema.cc Scenario.cc ScenarioJson.cc "${HUMANAV_HANDBOOK_CC}"
    DEPS humanav_frontend nlohmann_json::nlohmann_json)
endif()
