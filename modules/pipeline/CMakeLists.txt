# config/default.yaml is compiled into the library, so the file and the binary
# cannot drift apart.
set(CRASS_DEFAULT_CONFIG ${PROJECT_SOURCE_DIR}/config/default.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CRASS_DEFAULT_CONFIG})
file(READ ${CRASS_DEFAULT_CONFIG} CRASS_DEFAULT_CONFIG_TEXT)
configure_file(src/default_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp @ONLY)

crass_add_module(pipeline
  SOURCES
    src/value.cpp
    src/stage_config.cpp
    src/run_state.cpp
    src/stage_registry.cpp
    src/cavity_override.cpp
    src/config.cpp
    src/runner.cpp
    src/output_plan.cpp
    src/report.cpp
    src/maps_file.cpp
    src/maps_writer.cpp
    src/stages/normals_stage.cpp
    src/stages/pcl_adapters.cpp
    src/stages/smoothing_stage.cpp
    src/stages/simplification_stage.cpp
    src/stages/boundary_stage.cpp
    src/stages/fill_stage.cpp
    src/parameter_docs.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp
  PUBLIC_DEPS crass::filters crass::io yaml-cpp
  PRIVATE_DEPS pcl_filters)
target_compile_definitions(crass_pipeline PRIVATE CRASS_VERSION_STRING="${PROJECT_VERSION}")
