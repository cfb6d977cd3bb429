# The exact linear Rayleigh-Taylor growth rate of bench/rt_linear.py against closed forms and
# published relations (Python: numpy, scipy).
add_test(NAME verification.rt_linear COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rt_linear.py)
set_tests_properties(verification.rt_linear PROPERTIES LABELS "verification" TIMEOUT 120)

# The cheap half of the stability matrix (bench/stability.py --cheap, docs/stability.md): every run
# finishes within its bounds or stops with a named reason, never NaN output, never a hang.
add_test(NAME stability.cheap
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/stability.py --cheap
                 --disph-run $<TARGET_FILE:disph-run> --out ${CMAKE_BINARY_DIR}/stability)
set_tests_properties(stability.cheap PROPERTIES LABELS "stability" TIMEOUT 900)

# The accuracy sweep harness (bench/accuracy/run.sh --quick): one tiny case over every series, CSV columns,
# measured costs, the page and its plot.
add_test(NAME bench.accuracy_quick
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_accuracy_quick.py ${CMAKE_BINARY_DIR})
set_tests_properties(bench.accuracy_quick PROPERTIES LABELS "bench" TIMEOUT 120)
