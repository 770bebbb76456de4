#include <crass/io/json.h>

#include <cmath>
#include <cstdio>

namespace crass {

Json
Json::boolean(bool value)
{
  Json j;
  j.kind_ = Kind::Boolean;
  j.boolean_ = value;
  return j;
}

Json
Json::number(double value)
{
  Json j;
  j.kind_ = Kind::Number;
  j.number_ = value;
  return j;
}

Json
Json::string(std::string value)
{
  Json j;
  j.kind_ = Kind::String;
  j.text_ = std::move(value);
  return j;
}

Json
Json::array()
{
  Json j;
  j.kind_ = Kind::Array;
  return j;
}

Json
Json::object()
{
  Json j;
  j.kind_ = Kind::Object;
  return j;
}

Json&
Json::set(const std::string& key, Json value)
{
  kind_ = Kind::Object;
  for (std::size_t k = 0; k < keys_.size(); ++k)
    if (keys_[k] == key)
      return items_[k] = std::move(value);
  keys_.push_back(key);
  items_.push_back(std::move(value));
  return items_.back();
}

Json&
Json::push(Json value)
{
  kind_ = Kind::Array;
  items_.push_back(std::move(value));
  return items_.back();
}

const Json&
Json::at(const std::string& key) const
{
  static const Json null;
  for (std::size_t k = 0; k < keys_.size(); ++k)
    if (keys_[k] == key)
      return items_[k];
  return null;
}

namespace {
void
quote(std::string& out, const std::string& text)
{
  out += '"';
  for (const char c : text) {
    switch (c) {
    case '"': out += "\\\""; break;
    case '\\': out += "\\\\"; break;
    case '\n': out += "\\n"; break;
    case '\t': out += "\\t"; break;
    case '\r': out += "\\r"; break;
    default:
      if (static_cast<unsigned char>(c) < 0x20) {
        char buffer[8];
        std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
        out += buffer;
      }
      else
        out += c;
    }
  }
  out += '"';
}
} // namespace

void
Json::write(std::string& out, int indent) const
{
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string close(static_cast<std::size_t>(indent), ' ');
  switch (kind_) {
  case Kind::Null: out += "null"; return;
  case Kind::Boolean: out += boolean_ ? "true" : "false"; return;
  case Kind::Number: {
    if (!std::isfinite(number_)) {
      out += "null";
      return;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", number_);
    out += buffer;
    return;
  }
  case Kind::String: quote(out, text_); return;
  case Kind::Array:
  case Kind::Object: {
    const bool object = kind_ == Kind::Object;
    if (items_.empty()) {
      out += object ? "{}" : "[]";
      return;
    }
    // Short arrays of numbers stay on one line ([x, y, z], degrees).
    bool flat = !object && items_.size() <= 4;
    for (const Json& item : items_)
      flat = flat && item.kind_ == Kind::Number;
    out += object ? "{" : "[";
    for (std::size_t k = 0; k < items_.size(); ++k) {
      out += k ? (flat ? ", " : ",\n") : (flat ? "" : "\n");
      if (!flat)
        out += pad;
      if (object) {
        quote(out, keys_[k]);
        out += ": ";
      }
      items_[k].write(out, indent + 2);
    }
    if (!flat)
      out += "\n" + close;
    out += object ? "}" : "]";
    return;
  }
  }
}

std::string
Json::dump() const
{
  std::string out;
  write(out, 0);
  out += '\n';
  return out;
}

} // namespace crass
