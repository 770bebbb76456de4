find_package(Catch2 REQUIRED)
include(Catch)
add_subdirectory(core)
add_subdirectory(filters)
add_subdirectory(assess)
add_subdirectory(io)
add_subdirectory(pipeline)

# find_package(crass) from another project, against the installed package.
add_test(NAME consumer.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR})
if(TARGET crass)
  add_subdirectory(tools)
endif()
if(TARGET crass::viewer)
  add_subdirectory(viewer)
endif()
