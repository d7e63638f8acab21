file(GLOB HUMANAV_LLM_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
add_library(humanav_llm STATIC ${HUMANAV_LLM_SOURCES})
target_compile_options(humanav_llm PRIVATE ${HUMANAV_WARNINGS})
target_include_directories(humanav_llm PUBLIC ${PROJECT_SOURCE_DIR})
# libcurl is loaded at run time (llm/CurlLibrary.h): only its headers are used here.
target_link_libraries(humanav_llm PUBLIC humanav_passes humanav_planner ${CMAKE_DL_LIBS})
target_include_directories(humanav_llm PRIVATE ${CURL_INCLUDE_DIRS})
