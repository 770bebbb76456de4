#pragma once

// A stage's parameter table: its keys (KeySpec: name, type, default, range, doc) and,
// for each key that sets a field of the library's parameter struct P, how. The stage
// builds P from the table, `crass stages` and docs/parameters.md print it, and a test
// compares every default with the field's default in P{}.
//
// Adding a key: one `bindField(...)` row in the stage's table (plus a line in
// config/default.yaml when the stage is in the default pipeline), then
// `crass stages --markdown > docs/parameters.md`.

#include <crass/pipeline/stage.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace crass {

template <typename P>
struct Parameter {
  KeySpec spec;
  /// Writes the key's value into P; empty for keys of the stage itself.
  std::function<void(P&, const Value&)> store;
};

template <typename P>
using ParameterTable = std::vector<Parameter<P>>;

namespace table {

/// The field reached from `x` through the member pointers `path` (outer first).
template <typename T>
T&
follow(T& x)
{
  return x;
}

template <typename T, typename C, typename M, typename... Rest>
auto&
follow(T& x, M C::*member, Rest... rest)
{
  return follow(x.*member, rest...);
}

template <typename T>
Value
toValue(KeyType type, const T& x)
{
  Value v;
  v.type = type;
  if constexpr (std::is_same_v<T, Length>)
    v.length = x;
  else if constexpr (std::is_same_v<T, bool>)
    v.boolean = x;
  else if constexpr (std::is_same_v<T, std::string>)
    v.text = x;
  else if constexpr (std::is_same_v<T, Eigen::Vector3d>)
    v.point = x;
  else {
    static_assert(std::is_arithmetic_v<T>, "no conversion for this field type");
    v.number = static_cast<double>(x);
  }
  return v;
}

template <typename T>
T
fromValue(const Value& v)
{
  if constexpr (std::is_same_v<T, Length>)
    return v.length;
  else if constexpr (std::is_same_v<T, bool>)
    return v.boolean;
  else if constexpr (std::is_same_v<T, std::string>)
    return v.text;
  else if constexpr (std::is_same_v<T, Eigen::Vector3d>)
    return v.point;
  else
    return static_cast<T>(v.number); // in range: parseValue checked the key's range
}

/// An integer field must hold every value of the key's range.
template <typename T>
void
requireRepresentable(const KeySpec& spec)
{
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (spec.type != KeyType::Integer || !spec.range ||
        spec.range->min < static_cast<double>(std::numeric_limits<T>::lowest()) ||
        spec.range->max > static_cast<double>(std::numeric_limits<T>::max()))
      throw std::logic_error("key '" + spec.name + "': its range does not fit its field");
  }
}

} // namespace table

/// A key that sets the field `path` of P (member pointers, outer first), documented as
/// `field` ("PatchParameters::uv_margin").
template <typename P, typename... Path>
Parameter<P>
bindField(KeySpec spec, std::string field, Path... path)
{
  using Field = std::decay_t<decltype(table::follow(std::declval<P&>(), path...))>;
  table::requireRepresentable<Field>(spec);
  spec.field = std::move(field);
  const KeyType type = spec.type;
  spec.struct_default = [type, path...] {
    const P defaults{};
    return table::toValue(type, table::follow(defaults, path...));
  };
  return {std::move(spec), [path...](P& p, const Value& v) { table::follow(p, path...) = table::fromValue<Field>(v); }};
}

/// An Enum key that sets the enum field `path` of P; `names` pairs each choice with its
/// enumerator.
template <typename P, typename E, typename... Path>
Parameter<P>
bindEnum(KeySpec spec, std::string field, std::vector<std::pair<std::string, E>> names, Path... path)
{
  for (const auto& [name, e] : names)
    spec.choices.push_back(name);
  spec.field = std::move(field);
  spec.struct_default = [names, path...] {
    const P defaults{};
    Value v;
    v.type = KeyType::Enum;
    for (const auto& [name, e] : names)
      if (table::follow(defaults, path...) == e)
        v.text = name;
    return v;
  };
  return {std::move(spec), [names, path...](P& p, const Value& v) {
            for (const auto& [name, e] : names)
              if (v.text == name)
                table::follow(p, path...) = e;
          }};
}

/// A key that sets fields of P in its own way: `store` writes them, `read` gives their
/// value in a struct (for the defaults test).
template <typename P>
Parameter<P>
custom(KeySpec spec,
       std::string field,
       std::function<void(P&, const Value&)> store,
       std::function<Value(const P&)> read)
{
  spec.field = std::move(field);
  spec.struct_default = [read = std::move(read)] {
    const P defaults{};
    return read(defaults);
  };
  return {std::move(spec), std::move(store)};
}

/// A key of the stage itself (no struct field).
template <typename P>
Parameter<P>
own(KeySpec spec)
{
  return {std::move(spec), {}};
}

/// The rows of `inner` (a table of the struct Q, the field `member` of P) as rows of P.
template <typename P, typename Q>
ParameterTable<P>
nested(const ParameterTable<Q>& inner, Q P::*member)
{
  ParameterTable<P> out;
  for (const Parameter<Q>& row : inner) {
    Parameter<P> lifted{row.spec, {}};
    if (row.store)
      lifted.store = [store = row.store, member](P& p, const Value& v) { store(p.*member, v); };
    out.push_back(std::move(lifted));
  }
  return out;
}

/// The keys of a table, for StageInfo::keys.
template <typename P>
std::vector<KeySpec>
specsOf(const ParameterTable<P>& rows)
{
  std::vector<KeySpec> out;
  for (const Parameter<P>& row : rows)
    out.push_back(row.spec);
  return out;
}

/// P with every bound key of `config` stored into its defaults.
template <typename P>
P
build(const ParameterTable<P>& rows, const StageConfig& config)
{
  P p{};
  for (const Parameter<P>& row : rows)
    if (row.store)
      row.store(p, config.get(row.spec.name));
  return p;
}

} // namespace crass
