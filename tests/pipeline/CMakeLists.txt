add_executable(test_pipeline test_value.cpp test_config.cpp test_cavity_override.cpp
               test_runner.cpp test_output_plan.cpp test_mutation_fuzz.cpp test_maps_file.cpp
               test_parameter_table.cpp test_run_state.cpp)
target_link_libraries(test_pipeline PRIVATE crass::pipeline crass::assess_generators crass_test_main)
crass_set_warnings(test_pipeline)
catch_discover_tests(test_pipeline)
target_compile_definitions(test_pipeline PRIVATE CRASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
