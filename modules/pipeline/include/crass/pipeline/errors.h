#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace crass {

/// Where a configuration mistake is: what its message names, as data (the Python
/// module's ConfigError attributes). Empty text and line 0 where the message names
/// none.
struct ConfigPlace {
  /// The configuration's name as messages give it: its path, "<string>", "built-in
  /// default"; empty for an error of a --set override that names no file.
  std::string file;
  /// 1-based line in that file; 0 for none.
  int line = 0;
  /// The stage ("fill") or section ("amd", "outputs", "inputs", "cavities").
  std::string stage;
  /// The key (a top-level one is a section's name: "unknown section 'colour'").
  std::string key;
};

/// A configuration mistake: an unknown stage or key, a wrong type, a bad unit. The
/// message is one line naming the file, the line, the stage and the key; `place()`
/// holds the same as data.
class ConfigError : public std::runtime_error {
public:
  ConfigError(const std::string& message, ConfigPlace place)
  : std::runtime_error(message), place_(std::make_shared<const ConfigPlace>(std::move(place)))
  {}

  const ConfigPlace&
  place() const noexcept
  {
    return *place_;
  }

private:
  std::shared_ptr<const ConfigPlace> place_; // shared, so copying the exception cannot throw
};

/// A failure while running a pipeline on one scan (bad input cloud, a stage that
/// cannot run). The message is one line.
class RunError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace crass
