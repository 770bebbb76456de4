// libFuzzer target: crass::parseConfig must accept the text or throw ConfigError.

#include "fuzz_target.h"

#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  return crass::fuzz::expectOwnErrors<crass::ConfigError>([&] { crass::parseConfig(text, "fuzz.yaml"); });
}
