find_package(Catch2 REQUIRED)
include(Catch)
# Catch2's main, compiled once and linked by every test executable (Catch2's single
# header with CATCH_CONFIG_MAIN is the slowest file of the suite to compile: over a
# minute under the sanitizers, once per executable before). It links no crass library,
# so it is not instrumented: it is Catch2's runner, not code under test.
add_library(crass_test_main STATIC catch_main.cpp)
target_link_libraries(crass_test_main PUBLIC Catch2::Catch2)
crass_set_warnings(crass_test_main)
add_subdirectory(core)
add_subdirectory(filters)
add_subdirectory(assess)
add_subdirectory(io)
add_subdirectory(pipeline)

# find_package(crass) from another project, against the installed package; run.sh
# checks that the consumer is compiled and linked with this build's CRASS_SANITIZE.
add_test(NAME consumer.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR}
                 "${CRASS_SANITIZE}")
# The C++ files are formatted as .clang-format says (.ci/check_format.sh), where
# clang-format is installed and the sources are a git checkout (the script checks the
# files git tracks).
find_program(CRASS_CLANG_FORMAT clang-format)
find_program(CRASS_GIT git)
if(CRASS_CLANG_FORMAT AND CRASS_GIT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME format.clang_format
           COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${CRASS_CLANG_FORMAT}
                   bash ${PROJECT_SOURCE_DIR}/.ci/check_format.sh)
endif()
if(TARGET crass)
  add_subdirectory(tools)
endif()
if(TARGET crass::viewer)
  add_subdirectory(viewer)
endif()
