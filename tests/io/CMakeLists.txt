add_executable(test_io
  test_atomic_file.cpp
  test_json.cpp
  test_point_conversion.cpp
  test_cloud_io.cpp
  test_lzf.cpp
  test_mesh_io.cpp
  test_obj_io.cpp
  test_pcd_reader.cpp
  test_pcd_writer.cpp
  test_ply_columns.cpp
  test_ply_reader.cpp
  test_ply_writer.cpp
  test_shared_data.cpp
  test_xyz_io.cpp)
target_link_libraries(test_io PRIVATE crass::io yaml-cpp crass_test_main)
# The real scans next to the repository, when present (the environment variable
# CRASS_SHARED_DATA overrides this); tests skip them with a warning otherwise.
target_compile_definitions(test_io PRIVATE CRASS_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
crass_set_warnings(test_io)
catch_discover_tests(test_io)

# Not a test: times loadCloud on a generated 1M-point binary PLY with normals.
# ninja -C build io_read_speed && ./build/tests/io/io_read_speed [points] [runs]
add_executable(io_read_speed EXCLUDE_FROM_ALL io_read_speed.cpp)
target_link_libraries(io_read_speed PRIVATE crass::io)
crass_set_warnings(io_read_speed)
