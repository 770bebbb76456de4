crass_add_module(io
  SOURCES
    src/atomic_file.cpp
    src/ply_writer.cpp
  PUBLIC_DEPS pcl_common)
