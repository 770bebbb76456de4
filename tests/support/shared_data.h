#pragma once

// Where the real scans of ../shared/data are, for the suites that read them in place.

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace crass::test {

/// The folder of real scans (CRASS_SHARED_DATA overrides the compiled-in
/// CRASS_SHARED_DATA_DIR), or "" when it is absent.
inline std::string
sharedDataDir()
{
  std::string dir;
  if (const char* env = std::getenv("CRASS_SHARED_DATA"))
    dir = env;
#ifdef CRASS_SHARED_DATA_DIR
  if (dir.empty())
    dir = CRASS_SHARED_DATA_DIR;
#endif
  std::error_code ignored;
  return !dir.empty() && std::filesystem::is_directory(dir, ignored) ? dir : std::string();
}

} // namespace crass::test
