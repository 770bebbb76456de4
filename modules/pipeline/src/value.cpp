#include <crass/pipeline/errors.h>
#include <crass/pipeline/value.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace crass {

const char*
toString(KeyType type)
{
  switch (type) {
  case KeyType::Length: return "length";
  case KeyType::Angle: return "angle";
  case KeyType::Integer: return "integer";
  case KeyType::Number: return "number";
  case KeyType::Boolean: return "boolean";
  case KeyType::Degree: return "degree";
  case KeyType::Text: return "text";
  case KeyType::Point: return "point";
  }
  return "?";
}

std::string
locationOf(const std::string& file, const YAML::Node& node)
{
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0)
    return file;
  return file + ":" + std::to_string(mark.line + 1);
}

namespace {

[[noreturn]] void
fail(const std::string& where, const KeySpec& spec, const std::string& what)
{
  throw ConfigError(where + ": key '" + spec.name + "': " + what);
}

bool
parseDouble(const std::string& text, double& out)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

/// Splits "1.5 amd" into number and unit (unit empty for a bare number).
bool
splitUnit(const std::string& text, double& number, std::string& unit)
{
  std::istringstream in(text);
  std::string first, rest;
  in >> first;
  in >> unit;
  if (in >> rest)
    return false;
  return parseDouble(first, number);
}

} // namespace

Value
parseValue(const YAML::Node& node, const KeySpec& spec, const std::string& where)
{
  Value v;
  v.type = spec.type;
  const std::string shown = node.IsScalar() ? "'" + node.Scalar() + "'" : "a " + std::string(node.IsSequence() ? "list" : "map");
  switch (spec.type) {
  case KeyType::Length:
  case KeyType::Angle: {
    if (!node.IsScalar())
      fail(where, spec, "expected a " + std::string(toString(spec.type)) + ", got " + shown);
    double x = 0.0;
    std::string unit;
    if (!splitUnit(node.Scalar(), x, unit))
      fail(where, spec, "expected a " + std::string(toString(spec.type)) + ", got " + shown);
    if (spec.type == KeyType::Length) {
      if (unit.empty())
        v.length = Length::cloud(x);
      else if (unit == "amd" || unit == "AMD")
        v.length = Length::amd(x);
      else
        fail(where, spec, "bad unit '" + unit + "' (use a number in cloud units or \"<x> amd\")");
      if (x < 0.0)
        fail(where, spec, "a length cannot be negative, got " + shown);
    }
    else {
      if (unit.empty())
        v.number = x;
      else if (unit == "pi")
        v.number = x * EIGEN_PI;
      else if (unit == "deg")
        v.number = x * EIGEN_PI / 180.0;
      else
        fail(where, spec, "bad unit '" + unit + "' (use radians, \"<x> pi\" or \"<x> deg\")");
    }
    return v;
  }
  case KeyType::Integer:
  case KeyType::Number: {
    double x = 0.0;
    if (!node.IsScalar() || !parseDouble(node.Scalar(), x))
      fail(where, spec, "expected a " + std::string(toString(spec.type)) + ", got " + shown);
    if (spec.type == KeyType::Integer && x != std::floor(x))
      fail(where, spec, "expected a whole number, got " + shown);
    v.number = x;
    return v;
  }
  case KeyType::Boolean: {
    if (!node.IsScalar())
      fail(where, spec, "expected true or false, got " + shown);
    const std::string& s = node.Scalar();
    if (s == "true" || s == "yes" || s == "on")
      v.boolean = true;
    else if (s == "false" || s == "no" || s == "off")
      v.boolean = false;
    else
      fail(where, spec, "expected true or false, got " + shown);
    return v;
  }
  case KeyType::Degree: {
    std::vector<YAML::Node> parts;
    if (node.IsScalar() && node.Scalar() == "auto") { // chosen per cavity: 0
      v.degree = {{0, 0}};
      return v;
    }
    if (node.IsScalar())
      parts = {node, node};
    else if (node.IsSequence() && node.size() == 2)
      parts = {node[0], node[1]};
    else
      fail(where, spec, "expected a degree N, [N, M] or auto, got " + shown);
    for (int k = 0; k < 2; ++k) {
      double x = 0.0;
      if (!parts[static_cast<std::size_t>(k)].IsScalar() ||
          !parseDouble(parts[static_cast<std::size_t>(k)].Scalar(), x) || x != std::floor(x) || x < 1 || x > 6)
        fail(where, spec, "a degree must be a whole number from 1 to 6, got " + shown);
      v.degree[static_cast<std::size_t>(k)] = static_cast<int>(x);
    }
    return v;
  }
  case KeyType::Text:
    if (!node.IsScalar())
      fail(where, spec, "expected text, got " + shown);
    v.text = node.Scalar();
    return v;
  case KeyType::Point:
    if (!node.IsSequence() || node.size() != 3)
      fail(where, spec, "expected a point [x, y, z], got " + shown);
    for (std::size_t k = 0; k < 3; ++k) {
      double x = 0.0;
      if (!node[k].IsScalar() || !parseDouble(node[k].Scalar(), x))
        fail(where, spec, "expected a point [x, y, z] of numbers");
      v.point(static_cast<Eigen::Index>(k)) = x;
    }
    return v;
  }
  fail(where, spec, "unsupported type");
}

Value
defaultValue(const KeySpec& spec)
{
  return parseValue(YAML::Load(spec.default_value), spec, "built-in default");
}

std::string
describeValue(const Value& value, double amd)
{
  std::ostringstream out;
  out.precision(10);
  switch (value.type) {
  case KeyType::Length:
    out << value.length.resolve(amd);
    break;
  case KeyType::Angle:
  case KeyType::Number:
    out << value.number;
    break;
  case KeyType::Integer:
    out << static_cast<long long>(value.number);
    break;
  case KeyType::Boolean:
    out << (value.boolean ? "true" : "false");
    break;
  case KeyType::Degree:
    if (value.degree[0] == 0)
      out << "auto";
    else
      out << "[" << value.degree[0] << ", " << value.degree[1] << "]";
    break;
  case KeyType::Text:
    out << value.text;
    break;
  case KeyType::Point:
    out << "[" << value.point.x() << ", " << value.point.y() << ", " << value.point.z() << "]";
    break;
  }
  return out.str();
}

} // namespace crass
