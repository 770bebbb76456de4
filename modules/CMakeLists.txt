add_subdirectory(core)
add_subdirectory(filters)
add_subdirectory(assess)
add_subdirectory(io)
