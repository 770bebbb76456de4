# libFuzzer targets, one per reader and one for the config parser (docs/reliability.md):
#   cmake -S . -B build-fuzz -G Ninja -DCRASS_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCRASS_BUILD_TESTS=OFF -DCRASS_BUILD_TOOLS=OFF \
#         -DCRASS_BUILD_VIEWER=OFF
#   cmake --build build-fuzz --target crass-fuzz
#   build-fuzz/fuzz/fuzz_ply -max_total_time=60 fuzz/corpus/ply
# The top-level CMakeLists compiles everything with -fsanitize=fuzzer-no-link,address,
# undefined when CRASS_FUZZ is on; the targets add the libFuzzer driver.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CRASS_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

add_custom_target(crass-fuzz)
foreach(target ply pcd obj xyz mesh config)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  if(target STREQUAL "config")
    target_link_libraries(fuzz_${target} PRIVATE crass::pipeline)
  else()
    target_link_libraries(fuzz_${target} PRIVATE crass::io)
  endif()
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(crass-fuzz fuzz_${target})
endforeach()

add_executable(crass-fuzz-corpus make_corpus.cpp)
target_link_libraries(crass-fuzz-corpus PRIVATE crass::pipeline)
# The corpus tool has its own main; it must not pull in libFuzzer's.
add_dependencies(crass-fuzz crass-fuzz-corpus)
