#pragma once

#include <crass/core/length.h>
#include <crass/pipeline/errors.h>

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <array>
#include <functional>
#include <optional>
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
  Degree,  ///< a Bezier degree: N, [N, M] or auto
  Text,    ///< a string (an output pattern)
  Point,   ///< [x, y, z] in cloud units
  Enum,    ///< one of the key's `choices`
};

/// Name of a key type as shown in `crass stages` and in error messages.
const char*
toString(KeyType type);

/// The admissible values of a numeric key, both ends included unless open. Lengths:
/// in multiples of the AMD (a length in cloud units is checked once the scan's AMD is
/// known); angles: radians; points: each coordinate.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;

  static Range
  closed(double lo, double hi)
  {
    return {lo, hi, false};
  }

  /// (lo, hi]: e.g. a radius must be positive.
  static Range
  above(double lo, double hi)
  {
    return {lo, hi, true};
  }

  bool
  contains(double x) const;

  /// "[1, 100000000]", "(0, 20] amd", "[0, 2] pi" for a key of `type`.
  std::string
  describe(KeyType type) const;
};

/// Where a key or value is given: the text its error messages start with ("FILE:LINE:
/// stage 'fill'", "--set 'fill.degree=3': stage 'fill'", "built-in default") and the
/// same as data (the key left empty: errors name it).
struct Where {
  std::string text;
  ConfigPlace place;

  /// "TEXT: CONTEXT" (TEXT alone for an empty context), in the stage or section `stage`.
  Where
  within(const std::string& context, const std::string& stage) const;

  /// The ConfigError "TEXT: WHAT", naming `key` (empty: none).
  ConfigError
  error(const std::string& what, const std::string& key = std::string()) const;
};

/// A parsed key value. Only the member matching `type` is meaningful.
struct Value {
  KeyType type = KeyType::Number;
  Length length;
  double number = 0.0; // Angle (radians), Number, Integer
  bool boolean = false;
  std::array<int, 2> degree{{2, 2}}; // {0, 0}: auto
  std::string text;                  // Text, Enum
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// Where the value was given, as error messages start ("FILE:LINE: stage 'fill'",
  /// "--set 'fill.degree=3': stage 'fill'", "built-in default").
  Where where;
};

/// One key of a stage (or of a config section): the one place that states its name,
/// type, default, range and documentation. `crass stages`, docs/parameters.md and the
/// validation all read it; the filters' struct defaults are tested against it.
struct KeySpec {
  KeySpec() = default;
  KeySpec(std::string name_, KeyType type_, std::string default_, std::string doc_)
  : name(std::move(name_)), type(type_), default_value(std::move(default_)), doc(std::move(doc_))
  {}

  std::string name;
  KeyType type = KeyType::Number;
  /// The default as it would be written in YAML ("1.5 amd", "0.48 pi", "true").
  std::string default_value;
  /// One line.
  std::string doc;
  /// Numeric types (Length, Angle, Integer, Number, Point) always have one.
  std::optional<Range> range;
  /// The values of an Enum key.
  std::vector<std::string> choices;
  /// The paper's symbol (r_dist, mu_b, ...), if any.
  std::string symbol;
  /// The reference range of the paper or of our measurements, as text.
  std::string reference;
  /// The library struct field the key sets ("PatchParameters::uv_margin"); empty for
  /// keys of the pipeline stage itself.
  std::string field;
  /// The default of the struct member the key is stored in (a library struct, or the
  /// pipeline's own settings), as a Value; empty for keys read from the stage config
  /// directly. Tests compare it with `default_value`.
  std::function<Value()> struct_default;

  KeySpec&
  in(Range r)
  {
    range = r;
    return *this;
  }

  KeySpec&
  oneOf(std::vector<std::string> values)
  {
    choices = std::move(values);
    return *this;
  }

  KeySpec&
  paper(std::string s)
  {
    symbol = std::move(s);
    return *this;
  }

  KeySpec&
  ref(std::string s)
  {
    reference = std::move(s);
    return *this;
  }
};

/// Parses `node` as a value of `spec`, range included (lengths in AMD only; see
/// `checkLength`). Throws ConfigError with `where` ("FILE:LINE: stage 'x'") and the
/// key name in the message when the node does not fit. A null node is empty text for
/// Text keys.
Value
parseValue(const YAML::Node& node, const KeySpec& spec, const Where& where);

/// Checks a length given in cloud units against the spec's range (in AMD) for a scan
/// whose AMD is `amd`. Throws ConfigError naming `value.where`, the key and the range.
void
checkLength(const Value& value, const KeySpec& spec, double amd);

/// Parses the spec's default (it must be valid: a bug otherwise).
Value
defaultValue(const KeySpec& spec);

/// The value as resolved text for reports: lengths in cloud units for `amd`
/// (and the AMD multiple when given so), angles in radians.
std::string
describeValue(const Value& value, double amd);

/// The value as it would be written in YAML ("0.5 amd", "[2, 2]", "true").
std::string
writtenValue(const Value& value);

/// "FILE:LINE" of a node (LINE 1-based; just FILE when the node has no mark).
Where
locationOf(const std::string& file, const YAML::Node& node);

/// "FILE:LINE" of a mark (just FILE for YAML::Mark::null_mark()).
Where
locationOf(const std::string& file, const YAML::Mark& mark);

/// The ConfigError "WHERE: key 'KEY': WHAT" (the key escaped for printing).
ConfigError
keyError(const Where& where, const std::string& key, const std::string& what);

/// Visits the entries of the map `node` in order as visit(key, key_node, value_node,
/// at), `at` being "FILE:LINE: CONTEXT" of the key in the stage or section `stage`
/// (empty at the top level). Throws ConfigError naming the file and line for a key
/// that is not text and for a key given twice (YAML maps have unique keys; yaml-cpp
/// would silently keep one).
void
forEachKey(const YAML::Node& node,
           const std::string& file,
           const std::string& context,
           const std::string& stage,
           const std::function<void(
               const std::string& key, const YAML::Node& key_node, const YAML::Node& value, const Where& at)>& visit);

/// The spec named `name` in `keys`, or null.
const KeySpec*
findKey(const std::vector<KeySpec>& keys, const std::string& name);

/// "a, b, c": the names of `keys`, for "allowed keys" messages.
std::string
keyNames(const std::vector<KeySpec>& keys);

} // namespace crass
