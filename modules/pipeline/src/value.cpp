#include <crass/core/length.h>
#include <crass/core/printable.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/value.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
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
  case KeyType::Enum: return "enum";
  }
  return "?";
}

namespace {

/// Whole numbers without exponent or decimals, others with 10 significant digits.
std::string
formatNumber(double x)
{
  std::ostringstream out;
  if (x == std::floor(x) && std::abs(x) < 1e10)
    out << static_cast<long long>(x);
  else {
    out.precision(10);
    out << x;
  }
  return out.str();
}

} // namespace

bool
Range::contains(double x) const
{
  // Angles computed from degrees ("360 deg") may miss a bound by a rounding error.
  const double slack_lo = 1e-12 * std::max(1.0, std::abs(min));
  const double slack_hi = 1e-12 * std::max(1.0, std::abs(max));
  if (!(x <= max + slack_hi))
    return false;
  return min_open ? x > min : x >= min - slack_lo;
}

std::string
Range::describe(KeyType type) const
{
  const double scale = type == KeyType::Angle ? EIGEN_PI : 1.0;
  std::string out = std::string(min_open ? "(" : "[") + formatNumber(min / scale) + ", " + formatNumber(max / scale) +
                    "]";
  if (type == KeyType::Length)
    out += " amd";
  else if (type == KeyType::Angle)
    out += " pi";
  return out;
}

Where
Where::within(const std::string& context, const std::string& stage) const
{
  Where inner = *this;
  if (!context.empty())
    inner.text += ": " + context;
  inner.place.stage = stage;
  return inner;
}

ConfigError
Where::error(const std::string& what, const std::string& key) const
{
  ConfigPlace at = place;
  at.key = key;
  return ConfigError(text + ": " + what, std::move(at));
}

Where
locationOf(const std::string& file, const YAML::Mark& mark)
{
  if (mark.line < 0)
    return Where{printable(file), ConfigPlace{file, 0, "", ""}};
  return Where{printable(file) + ":" + std::to_string(mark.line + 1), ConfigPlace{file, mark.line + 1, "", ""}};
}

Where
locationOf(const std::string& file, const YAML::Node& node)
{
  return locationOf(file, node.Mark());
}

ConfigError
keyError(const Where& where, const std::string& key, const std::string& what)
{
  return where.error("key '" + printable(key) + "': " + what, key);
}

const KeySpec*
findKey(const std::vector<KeySpec>& keys, const std::string& name)
{
  for (const KeySpec& k : keys)
    if (k.name == name)
      return &k;
  return nullptr;
}

std::string
keyNames(const std::vector<KeySpec>& keys)
{
  std::string list;
  for (const KeySpec& k : keys)
    list += (list.empty() ? "" : ", ") + k.name;
  return list.empty() ? "(none)" : list;
}

void
forEachKey(const YAML::Node& node,
           const std::string& file,
           const std::string& context,
           const std::string& stage,
           const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&, const Where&)>& visit)
{
  std::map<std::string, int> seen; // key -> line of its first occurrence
  for (const auto& item : node) {
    const Where at = locationOf(file, item.first).within(context, stage);
    if (!item.first.IsScalar())
      throw at.error(std::string("a key must be a plain name, got a ") +
                     (item.first.IsSequence() ? "list"
                      : item.first.IsMap()    ? "map"
                                              : "null") +
                     (context.empty() ? " as a section name" : ""));
    const std::string key = item.first.Scalar();
    const auto [first, fresh] = seen.emplace(key, item.first.Mark().line + 1);
    if (!fresh)
      throw at.error((context.empty() ? "section '" : "key '") + printable(key) + "' given twice (first on line " +
                         std::to_string(first->second) + ")",
                     key);
    visit(key, item.first, item.second, at);
  }
}

namespace {

[[noreturn]] void
fail(const Where& where, const KeySpec& spec, const std::string& what)
{
  throw keyError(where, spec.name, what);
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

/// "a length", "an integer".
std::string
expected(KeyType type)
{
  const std::string name = toString(type);
  return std::string(name[0] == 'a' || name[0] == 'e' || name[0] == 'i' ? "expected an " : "expected a ") + name;
}

std::string
shownNode(const YAML::Node& node)
{
  if (node.IsScalar())
    return "'" + printable(node.Scalar()) + "'";
  if (node.IsSequence())
    return "a list";
  if (node.IsMap())
    return "a map";
  return "nothing";
}

void
checkRange(double x, const KeySpec& spec, const Where& where, const std::string& shown)
{
  if (spec.range && !spec.range->contains(x))
    fail(where, spec, shown + " is out of range " + spec.range->describe(spec.type));
}

} // namespace

Value
parseValue(const YAML::Node& node, const KeySpec& spec, const Where& where)
{
  Value v;
  v.type = spec.type;
  v.where = where;
  const std::string shown = shownNode(node);
  switch (spec.type) {
  case KeyType::Length:
  case KeyType::Angle: {
    double x = 0.0;
    std::string unit;
    if (!node.IsScalar() || !splitQuantity(node.Scalar(), x, unit))
      fail(where, spec, expected(spec.type) + ", got " + shown);
    if (spec.type == KeyType::Length) {
      const std::optional<Length> length = lengthFromUnit(x, unit);
      if (!length)
        fail(where, spec, "bad unit '" + printable(unit) + "' (use a number in cloud units or \"<x> amd\")");
      v.length = *length;
      if (x < 0.0)
        fail(where, spec, "a length cannot be negative, got " + shown);
      if (v.length.isAmd())
        checkRange(x, spec, where, shown);
      else if (spec.range && spec.range->min_open && !(x > 0.0))
        fail(where, spec, shown + " is out of range " + spec.range->describe(spec.type));
    }
    else {
      if (unit.empty())
        v.number = x;
      else if (unit == "pi")
        v.number = x * EIGEN_PI;
      else if (unit == "deg")
        v.number = x * EIGEN_PI / 180.0;
      else
        fail(where, spec, "bad unit '" + printable(unit) + "' (use radians, \"<x> pi\" or \"<x> deg\")");
      checkRange(v.number, spec, where, shown);
    }
    return v;
  }
  case KeyType::Integer:
  case KeyType::Number: {
    double x = 0.0;
    if (!node.IsScalar() || !parseDouble(node.Scalar(), x))
      fail(where, spec, expected(spec.type) + ", got " + shown);
    if (spec.type == KeyType::Integer && x != std::floor(x))
      fail(where, spec, "expected a whole number, got " + shown);
    checkRange(x, spec, where, shown); // before any conversion to an integer type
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
    for (std::size_t k = 0; k < 2; ++k) {
      double x = 0.0;
      if (!parts[k].IsScalar() || !parseDouble(parts[k].Scalar(), x) || x != std::floor(x) || x < 1 || x > 6)
        fail(where, spec, "a degree must be a whole number from 1 to 6, got " + shown);
      v.degree[k] = static_cast<int>(x);
    }
    return v;
  }
  case KeyType::Text:
    if (node.IsNull())
      return v;
    if (!node.IsScalar())
      fail(where, spec, "expected text, got " + shown);
    v.text = node.Scalar();
    return v;
  case KeyType::Enum: {
    std::string list;
    for (const std::string& c : spec.choices)
      list += (list.empty() ? "" : ", ") + c;
    if (!node.IsScalar())
      fail(where, spec, "expected one of " + list + ", got " + shown);
    for (const std::string& c : spec.choices)
      if (node.Scalar() == c) {
        v.text = c;
        return v;
      }
    fail(where, spec, "expected one of " + list + ", got " + shown);
  }
  case KeyType::Point:
    if (!node.IsSequence() || node.size() != 3)
      fail(where, spec, "expected a point [x, y, z], got " + shown);
    for (std::size_t k = 0; k < 3; ++k) {
      double x = 0.0;
      if (!node[k].IsScalar() || !parseDouble(node[k].Scalar(), x))
        fail(where, spec, "expected a point [x, y, z] of numbers, got " + shownNode(node[k]));
      checkRange(x, spec, where, "coordinate " + shownNode(node[k]));
      v.point(static_cast<Eigen::Index>(k)) = x;
    }
    return v;
  }
  fail(where, spec, "unsupported type");
}

void
checkLength(const Value& value, const KeySpec& spec, double amd)
{
  if (value.type != KeyType::Length || value.length.isAmd() || !spec.range || !(amd > 0.0))
    return;
  const double multiple = value.length.value / amd;
  if (!spec.range->contains(multiple))
    fail(value.where, spec,
         formatNumber(value.length.value) + " (" + formatNumber(multiple) + " amd for this scan's AMD " +
             formatNumber(amd) + ") is out of range " + spec.range->describe(spec.type));
}

Value
defaultValue(const KeySpec& spec)
{
  static const Where builtIn{"built-in default", ConfigPlace{"built-in default", 0, "", ""}};
  if (spec.type == KeyType::Text) { // patterns like {stem}_x.ply are no YAML scalars
    Value v;
    v.type = KeyType::Text;
    v.text = spec.default_value;
    v.where = builtIn;
    return v;
  }
  return parseValue(YAML::Load(spec.default_value), spec, builtIn);
}

std::string
describeValue(const Value& value, double amd)
{
  std::ostringstream out;
  out.precision(10);
  switch (value.type) {
  case KeyType::Length: out << value.length.resolve(amd); break;
  case KeyType::Angle:
  case KeyType::Number: out << value.number; break;
  case KeyType::Integer: out << formatNumber(value.number); break;
  case KeyType::Boolean: out << (value.boolean ? "true" : "false"); break;
  case KeyType::Degree:
    if (value.degree[0] == 0)
      out << "auto";
    else
      out << "[" << value.degree[0] << ", " << value.degree[1] << "]";
    break;
  case KeyType::Text:
  case KeyType::Enum: out << value.text; break;
  case KeyType::Point:
    out << "[" << value.point.x() << ", " << value.point.y() << ", " << value.point.z() << "]";
    break;
  }
  return out.str();
}

std::string
writtenValue(const Value& value)
{
  switch (value.type) {
  case KeyType::Length: return formatNumber(value.length.value) + (value.length.isAmd() ? " amd" : "");
  case KeyType::Angle: return formatNumber(value.number / EIGEN_PI) + " pi";
  default: return describeValue(value, 1.0);
  }
}

} // namespace crass
