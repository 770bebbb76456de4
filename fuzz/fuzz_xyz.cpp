// libFuzzer target: crass::loadXyz must accept the input or throw IoError.

#include "fuzz_target.h"

#include <crass/io/xyz_io.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = crass::fuzz::memoryFile(data, size);
  return crass::fuzz::expectOwnErrors<crass::IoError>([&] { crass::loadXyz(path); });
}
