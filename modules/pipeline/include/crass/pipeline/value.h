#pragma once

#include <crass/core/length.h>

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace crass {

/// The types a configuration key can have.
enum class KeyType {
  Length,  ///< a number in cloud units, or "<x> amd"
  Angle,   ///< a number in radians, or "<x> pi", or "<x> deg"
  Integer, ///< a whole number
  Number,  ///< a real number without unit
  Boolean, ///< true / false
  Degree,  ///< a Bezier degree: N, or [N, M]
  Text,    ///< a string
  Point,   ///< [x, y, z] in cloud units
};

/// Name of a key type as shown in `crass stages` and in error messages.
const char*
toString(KeyType type);

/// One key of a stage (or of a config section): name, type, unit, default, doc.
struct KeySpec {
  std::string name;
  KeyType type = KeyType::Number;
  /// The default as it would be written in YAML ("1.5 amd", "0.48 pi", "true").
  std::string default_value;
  std::string doc;
};

/// A parsed key value. Only the member matching `type` is meaningful.
struct Value {
  KeyType type = KeyType::Number;
  Length length;
  double number = 0.0;    // Angle (radians), Number, Integer
  bool boolean = false;
  std::array<int, 2> degree{{2, 2}};
  std::string text;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// Parses `node` as a value of `spec`. Throws ConfigError with `where` ("FILE:LINE:
/// stage 'x'") and the key name in the message when the node does not fit.
Value
parseValue(const YAML::Node& node, const KeySpec& spec, const std::string& where);

/// Parses the spec's default (it must be valid: a bug otherwise).
Value
defaultValue(const KeySpec& spec);

/// The value as resolved text for reports: lengths in cloud units for `amd`
/// (and the AMD multiple when given so), angles in radians.
std::string
describeValue(const Value& value, double amd);

/// "FILE:LINE" of a node (LINE 1-based; just FILE when the node has no mark).
std::string
locationOf(const std::string& file, const YAML::Node& node);

} // namespace crass
