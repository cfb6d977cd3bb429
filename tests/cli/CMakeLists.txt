# Command-line contract of disph-run, checked on the real program.
add_test(NAME cli.disph_run_contract
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disph_run_contract.sh $<TARGET_FILE:disph-run> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(cli.disph_run_contract PROPERTIES LABELS "cli" TIMEOUT 300)
add_test(NAME cli.disph_run_estimate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disph_run_estimate.sh $<TARGET_FILE:disph-run> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work-estimate)
set_tests_properties(cli.disph_run_estimate PROPERTIES LABELS "cli" TIMEOUT 120)
add_test(NAME cli.disph_run_threads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disph_run_threads.sh $<TARGET_FILE:disph-run> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work-threads)
set_tests_properties(cli.disph_run_threads PROPERTIES LABELS "cli" TIMEOUT 120)
# SWIFT/GADGET initial conditions written with Debian's h5py (docs/initial-conditions.md).
add_test(NAME cli.initial_conditions
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/initial_conditions.py $<TARGET_FILE:disph-run>
                 ${CMAKE_CURRENT_BINARY_DIR}/work-initial-conditions)
set_tests_properties(cli.initial_conditions PROPERTIES LABELS "cli" TIMEOUT 300)
