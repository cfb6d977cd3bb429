# Throughput benchmarks (not tests): see bench/README.md.
add_executable(disph-throughput throughput.cpp)
target_link_libraries(disph-throughput PRIVATE disph_engine disph_warnings CLI11::CLI11)
set_target_properties(disph-throughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(disph-viscous-flows viscous_flows.cpp)
target_link_libraries(disph-viscous-flows PRIVATE disph_engine disph_warnings CLI11::CLI11)
target_include_directories(disph-viscous-flows PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(disph-viscous-flows PRIVATE DISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(disph-viscous-flows PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(disph-accuracy-case accuracy/accuracy_case.cpp)
target_link_libraries(disph-accuracy-case PRIVATE disph_engine disph_warnings CLI11::CLI11)
target_include_directories(disph-accuracy-case PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(disph-accuracy-case PRIVATE DISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(disph-accuracy-case PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(disph-diffusion-stiffness diffusion_stiffness.cpp)
target_link_libraries(disph-diffusion-stiffness PRIVATE disph_core disph_warnings)
target_include_directories(disph-diffusion-stiffness PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(disph-diffusion-stiffness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
