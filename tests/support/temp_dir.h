#pragma once

// A fresh directory for one test, removed with everything in it afterwards. Shared
// by the test suites that write files.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <stdlib.h>

namespace crass::test {

class TempDir {
public:
  explicit TempDir(const std::string& prefix = "crass_test")
  {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir&
  operator=(const TempDir&) = delete;

  /// The path of `name` inside the directory.
  std::string
  file(const std::string& name) const
  {
    return (path_ / name).string();
  }

  const std::filesystem::path&
  path() const
  {
    return path_;
  }

  /// Names of the entries in the directory.
  std::vector<std::string>
  entries() const
  {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
      names.push_back(entry.path().filename().string());
    return names;
  }

private:
  std::filesystem::path path_;
};

} // namespace crass::test
