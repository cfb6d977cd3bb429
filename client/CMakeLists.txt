# disphctl: the command-line client. disph_client holds the HTTP part (testable without sockets apart
# from beast_transport.cpp); the executable adds the commands and the command line.
if(NOT TARGET Boost::headers)
  find_package(Boost 1.74 CONFIG QUIET)
  disph_require(Boost libboost-dev)
endif()
if(NOT TARGET OpenSSL::Crypto)
  find_package(OpenSSL QUIET)
  disph_require(OpenSSL libssl-dev)
endif()
find_package(Threads REQUIRED)

add_library(disph_client STATIC
  src/api.cpp src/beast_transport.cpp src/http.cpp src/job_format.cpp src/problem.cpp
  src/resume.cpp src/retry.cpp src/sha256.cpp src/url.cpp)
target_include_directories(disph_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(disph_client PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE disph_warnings Boost::headers OpenSSL::Crypto Threads::Threads)

add_executable(disphctl apps/disphctl.cpp apps/job_commands.cpp apps/spec_commands.cpp apps/fetch_command.cpp
               apps/preview_command.cpp apps/upload_command.cpp)
target_link_libraries(disphctl PRIVATE disph_client disph_scenario disph_warnings CLI11::CLI11)
set_target_properties(disphctl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
