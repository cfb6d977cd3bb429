# disphd: the HTTP job server. disph_server holds everything but main(), so that the handlers, the
# store and the range parser are tested without sockets (tests/unit/server).
set(DISPH_CONFIG_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/schemas/disphd-config.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DISPH_CONFIG_SCHEMA_FILE})
file(READ ${DISPH_CONFIG_SCHEMA_FILE} DISPH_CONFIG_SCHEMA_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/config_schema_text.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/disph/server/config_schema_text.hpp @ONLY)

# Text files compiled into disphd, so that it reads nothing from the source tree at run time: the web page
# (server/web) and the preview renderer (server/preview). Each becomes a std::string_view in
# generated/disph/server/embedded/SYMBOL.hpp, rewritten only when the file changed.
function(disph_embed_text file symbol)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} _text)
  string(FIND "${_text}" ")disph_embedded\"" _clash)
  if(NOT _clash EQUAL -1)
    message(FATAL_ERROR "${file} contains the raw-string delimiter )disph_embedded\"")
  endif()
  set(_header ${CMAKE_CURRENT_BINARY_DIR}/generated/disph/server/embedded/${symbol}.hpp)
  file(WRITE ${_header}.new "// Generated from ${file} at configure time.\n#pragma once\n#include <string_view>\n"
       "namespace disph::server::embedded {\n"
       "inline constexpr std::string_view ${symbol} = R\"disph_embedded(${_text})disph_embedded\";\n}\n")
  configure_file(${_header}.new ${_header} COPYONLY)
endfunction()
disph_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/web/index.html index_html)
disph_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/web/app.js app_js)
disph_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/web/style.css style_css)
disph_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/preview/render_preview.py render_preview_py)

file(GLOB _disph_server_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(disph_server STATIC ${_disph_server_src})
target_include_directories(disph_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(disph_server PUBLIC disph_engine Boost::headers SQLite::SQLite3 OpenSSL::Crypto Threads::Threads
                      PRIVATE disph_warnings)
target_compile_definitions(disph_server PUBLIC BOOST_BEAST_USE_STD_STRING_VIEW)

add_executable(disphd apps/disphd.cpp)
target_link_libraries(disphd PRIVATE disph_server disph_warnings CLI11::CLI11)
set_target_properties(disphd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
