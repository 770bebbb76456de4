find_package(Catch2 REQUIRED)
include(Catch)
add_subdirectory(core)
add_subdirectory(filters)
