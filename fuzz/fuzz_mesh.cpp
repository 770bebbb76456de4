// libFuzzer target: crass::loadMesh (faces, triangle strips, range grids of PLY and
// OBJ) must accept the input or throw IoError. The first byte picks the format (the
// reader goes by extension), the rest is the file.

#include "fuzz_target.h"

#include <crass/io/mesh_io.h>

#include <fstream>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  static const std::string base = "/dev/shm/crass-fuzz-mesh-" + std::to_string(::getpid());
  const std::string path = base + (data[0] % 2 ? ".obj" : ".ply");
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  return crass::fuzz::expectOwnErrors<crass::IoError>([&] { crass::loadMesh(path); });
}
