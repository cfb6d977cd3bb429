# libFuzzer harnesses (DISPH_FUZZ=ON, clang; with DISPH_SANITIZE="address;undefined"): the scenario spec
# path and the HTTP request parser. Each CTest fuzzes for 30 s from its seeds (label "fuzz"; scripts/fuzz builds and
# runs them, scripts/test after the suite); UBSan's reports halt like ASan's, so that any finding fails. A longer run:
#   build-fuzz/tests/fuzz/fuzz_spec -max_total_time=600 CORPUS_DIR schemas/examples
add_executable(fuzz_spec fuzz_spec.cpp)
target_link_libraries(fuzz_spec PRIVATE disph_scenario disph_warnings)
add_executable(fuzz_http fuzz_http.cpp ${PROJECT_SOURCE_DIR}/server/src/http_range.cpp ${PROJECT_SOURCE_DIR}/server/src/http_types.cpp)
target_include_directories(fuzz_http PRIVATE ${PROJECT_SOURCE_DIR}/server/include)
target_compile_definitions(fuzz_http PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
target_link_libraries(fuzz_http PRIVATE Boost::headers disph_warnings)
foreach(harness fuzz_spec fuzz_http)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()

set(_seeds_fuzz_spec ${PROJECT_SOURCE_DIR}/schemas/examples)
set(_seeds_fuzz_http ${CMAKE_CURRENT_SOURCE_DIR}/http-seeds)
foreach(harness fuzz_spec fuzz_http)
  add_test(NAME fuzz.${harness}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
                   sh -c "mkdir -p corpus-${harness} && exec $<TARGET_FILE:${harness}> -max_total_time=30 -timeout=10 -rss_limit_mb=2048 corpus-${harness} ${_seeds_${harness}}"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz.${harness} PROPERTIES LABELS "fuzz" TIMEOUT 120)
endforeach()
