#pragma once

#include <string>
#include <utility>
#include <vector>

namespace crass {

/// A small JSON document for run reports: objects keep the insertion order of their
/// keys, numbers print with 10 significant digits, NaN and Inf become null.
class Json {
public:
  enum class Kind { Null, Boolean, Number, String, Array, Object };

  Json() = default;
  static Json
  boolean(bool value);
  static Json
  number(double value);
  static Json
  string(std::string value);
  static Json
  array();
  static Json
  object();
  /// An array of the numbers in `values` (anything with size() and [i]: a
  /// std::vector<double>, an Eigen vector).
  template <typename Values>
  static Json
  numbers(const Values& values)
  {
    Json a = array();
    for (decltype(values.size()) i = 0; i < values.size(); ++i)
      a.push(number(double(values[i])));
    return a;
  }

  /// Adds or replaces `key` of an object; returns the stored value.
  Json&
  set(const std::string& key, Json value);
  /// Appends to an array; returns the stored value.
  Json&
  push(Json value);
  /// The value of `key` (a Null value when absent).
  const Json&
  at(const std::string& key) const;

  Kind
  kind() const
  {
    return kind_;
  }

  const std::vector<Json>&
  items() const
  {
    return items_;
  }

  /// Serialises with two-space indentation.
  std::string
  dump() const;

private:
  void
  write(std::string& out, int indent) const;

  Kind kind_ = Kind::Null;
  bool boolean_ = false;
  double number_ = 0.0;
  std::string text_;
  std::vector<Json> items_;
  std::vector<std::string> keys_; // for objects, parallel to items_
};

} // namespace crass
