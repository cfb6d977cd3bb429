# disphd tests, label "server": handlers, router, store, range parser and problems without sockets
# (tests/unit/server, Catch2), and loopback tests of a real disphd on an ephemeral port
# (tests/server/disphd_loopback.py, Python standard library).
file(GLOB _server_unit_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../unit/server/*.cpp)
add_executable(unit_server ${_server_unit_src} ${CMAKE_CURRENT_SOURCE_DIR}/../main.cpp)
target_link_libraries(unit_server PRIVATE disph_server disph_warnings Catch2::Catch2)
target_compile_definitions(unit_server PRIVATE DISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(unit_server TEST_PREFIX "server.unit." PROPERTIES
  ENVIRONMENT "OMP_NUM_THREADS=1" LABELS "server" TIMEOUT 300)

# One CTest per group of a loopback script: NAME_PREFIX.GROUP runs SCRIPT DISPHD SOURCE WORK GROUP.
function(disph_loopback_tests script name_prefix)
  foreach(group ${ARGN})
    add_test(NAME ${name_prefix}.${group}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:disphd> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/work ${group})
    set_tests_properties(${name_prefix}.${group} PROPERTIES LABELS "server" TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endfunction()

disph_loopback_tests(disphd_loopback.py server.loopback lifecycle bad-input crash concurrency downloads auth shutdown limits)
disph_loopback_tests(disphd_hardening.py server.hardening hostile-json costly-specs validate-cost handler-timeout stuck-queue job-data rate-limit worker-faults data-lock restarts disk-full output-quota
                     permissions ownership http-protocol slowloris kill-cycles)
disph_loopback_tests(disphd_uploads.py server.uploads upload refusals)

# The web page in Debian's headless Chromium against a live disphd: the DOM after a short job, a screenshot, the
# token prompt (label browser, about 30 s; skipped, exit 77, where chromium is missing or cannot start).
add_test(NAME server.browser.page
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web_browser.py $<TARGET_FILE:disphd> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work page)
set_tests_properties(server.browser.page PROPERTIES LABELS "browser" TIMEOUT 300 SKIP_RETURN_CODE 77
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# The preview renderer itself on the 2-D and 3-D sample snapshots that tests/compat writes.
add_test(NAME server.preview.render
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/render_preview_check.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tests/compat/samples ${CMAKE_CURRENT_BINARY_DIR}/work/render-preview)
set_tests_properties(server.preview.render PROPERTIES FIXTURES_REQUIRED disph_compat_samples LABELS "server"
                     TIMEOUT 120)
