# disphctl: unit tests of the client module (no sockets) and, with the server, loopback tests.
add_executable(unit_client unit/url_test.cpp unit/resume_test.cpp unit/problem_test.cpp unit/retry_test.cpp
               unit/job_format_test.cpp ${PROJECT_SOURCE_DIR}/tests/main.cpp)
target_link_libraries(unit_client PRIVATE disph_client disph_warnings Catch2::Catch2)
# One CTest entry for the whole binary: labels given to catch_discover_tests lose their list form.
add_test(NAME client.unit COMMAND unit_client)
set_tests_properties(client.unit PROPERTIES LABELS "unit;client" TIMEOUT 60)

# The OpenAPI document: well-formed, references resolve, same operations as docs/api.md.
add_test(NAME client.openapi COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_openapi.py ${PROJECT_SOURCE_DIR})
set_tests_properties(client.openapi PROPERTIES LABELS "client" TIMEOUT 60)

# disphctl against a real disphd on a loopback port (only with the server in the tree).
if(TARGET disphd)
  foreach(group jobs limits)
    add_test(NAME client.loopback.${group}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disphctl_loopback.sh $<TARGET_FILE:disphctl> $<TARGET_FILE:disphd>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/loopback-${group} ${group})
    set_tests_properties(client.loopback.${group} PROPERTIES LABELS "client" TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()

  # The Python client (client/python) against a real disphd, with Debian's interpreter (python_client.py: offline
  # needs no server; install pip-installs the package into a directory).
  foreach(group offline jobs fetch errors queue auth install)
    add_test(NAME client.python.${group}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_client.py $<TARGET_FILE:disphd> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/python ${group})
    set_tests_properties(client.python.${group} PROPERTIES LABELS "client;client-python" TIMEOUT 300
                         ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
  # examples/rti-growth.ipynb executed headless with jupyter nbconvert against a live disphd (about 30 s).
  add_test(NAME client.notebook
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_client.py $<TARGET_FILE:disphd> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/python notebook)
  set_tests_properties(client.notebook PROPERTIES LABELS "notebook" TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1")
endif()
