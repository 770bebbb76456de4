# The Python package `crass` (docs/python.md): the extension crass._core over
# crass::pipeline, built with nanobind. In a CMake build (-DCRASS_BUILD_PYTHON=ON) the
# package is assembled in ${CMAKE_CURRENT_BINARY_DIR}/crass, importable with
# PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}; `pip install .` (scikit-build-core,
# pyproject.toml) builds only this target and installs it into the wheel.
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR AND NOT nanobind_ROOT)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE nanobind_found)
  if(NOT nanobind_found EQUAL 0)
    message(FATAL_ERROR "CRASS_BUILD_PYTHON needs nanobind for ${Python_EXECUTABLE} "
                        "(pip install nanobind; bash .ci/setup.sh test sets up .venv with it)")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)

# NB_SUPPRESS_WARNINGS: nanobind's and Python's headers are system headers, so the
# project's -Wall -Wextra -Wpedantic -Werror apply to crass's own code only.
nanobind_add_module(crass_python NB_STATIC NB_SUPPRESS_WARNINGS src/module.cpp src/cloud_arrays.cpp)
set_target_properties(crass_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/crass)
target_link_libraries(crass_python PRIVATE crass::pipeline)
target_compile_definitions(crass_python PRIVATE CRASS_VERSION_STRING="${PROJECT_VERSION}")
crass_set_warnings(crass_python)

# The pure-Python part next to the extension, so the build tree is the package.
file(GLOB_RECURSE crass_python_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/crass CONFIGURE_DEPENDS
     crass/*.py crass/*.pyi crass/py.typed)
foreach(file IN LISTS crass_python_files)
  configure_file(crass/${file} ${CMAKE_CURRENT_BINARY_DIR}/crass/${file} COPYONLY)
endforeach()

if(SKBUILD)
  # The wheel: scikit-build-core adds python/crass itself (wheel.packages).
  install(TARGETS crass_python LIBRARY DESTINATION crass COMPONENT python)
endif()

# pytest suites (python/tests), one ctest test per file: `ctest -R python`.
if(CRASS_BUILD_TESTS)
  set(crass_pytest_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "PYTHONDONTWRITEBYTECODE=1")
  if(TARGET crass)
    list(APPEND crass_pytest_env "CRASS_BINARY=$<TARGET_FILE:crass>")
  endif()
  foreach(suite api arrays errors fill gil batch open3d)
    add_test(NAME python.${suite}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT "${crass_pytest_env}")
  endforeach()
  # Timing: two threads against two processes, with no other suite of this run beside it.
  set_tests_properties(python.gil PROPERTIES RUN_SERIAL TRUE)
endif()
