# Helpers shared by every crass target.

# Warnings that the project keeps at zero; CI turns them into errors.
function(crass_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CRASS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC 12 with -fsanitize at -O1 reports libstdc++'s own std::regex / std::function
  # moves as maybe-uninitialized (Catch2 includes <regex>); a false positive there.
  if(CRASS_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# CRASS_SANITIZE (address, undefined, ...) on a library, PUBLIC so that whatever links
# it (tests, tools, an installed consumer through the exported target) is built and
# linked the same way. Eigen turns its aligned allocator off under ASan (Memory.h tests
# __SANITIZE_ADDRESS__) and then frees through a stored offset: memory that Debian's
# non-ASan PCL allocated with plain malloc would be freed wrongly. glibc's malloc is
# 16-byte aligned on x86-64, so EIGEN_MALLOC_ALREADY_ALIGNED=1 keeps Eigen on malloc/free,
# as in PCL. CRASS_FUZZ adds libFuzzer's coverage instrumentation.
function(crass_set_sanitizers target)
  if(NOT CRASS_SANITIZE)
    return()
  endif()
  set(flags -fsanitize=${CRASS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CRASS_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  target_compile_options(${target} PUBLIC ${flags})
  target_link_options(${target} PUBLIC -fsanitize=${CRASS_SANITIZE})
  target_compile_definitions(${target} PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endfunction()

# crass_add_module(<name> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Builds library crass_<name> with alias crass::<name>, headers in include/, and
# installs and exports it.
function(crass_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target crass_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(crass::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME crass_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  crass_set_warnings(${target})
  crass_set_sanitizers(${target})
  install(TARGETS ${target} EXPORT crassTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
