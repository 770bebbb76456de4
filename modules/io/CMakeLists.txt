crass_add_module(io
  SOURCES
    src/atomic_file.cpp
    src/cloud_io.cpp
    src/file_buffer.cpp
    src/json.cpp
    src/lzf.cpp
    src/mesh_io.cpp
    src/obj_io.cpp
    src/pcd_reader.cpp
    src/pcd_writer.cpp
    src/ply_reader.cpp
    src/ply_writer.cpp
    src/xyz_io.cpp
  PUBLIC_DEPS pcl_common)
