#pragma once

#include <stdexcept>
#include <string>

namespace crass {

/// A configuration mistake: an unknown stage or key, a wrong type, a bad unit. The
/// message is one line naming the file, the line, the stage and the key.
class ConfigError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A failure while running a pipeline on one scan (bad input cloud, a stage that
/// cannot run). The message is one line.
class RunError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace crass
