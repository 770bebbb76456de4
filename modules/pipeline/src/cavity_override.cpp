#include "stages/stages.h"

#include <crass/core/printable.h>
#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/errors.h>

namespace crass {

namespace {

/// The patch keys and `skip`: what a `cavities:` entry may set.
const ParameterTable<PatchParameters>&
overrideTable()
{
  static const ParameterTable<PatchParameters> rows = [] {
    ParameterTable<PatchParameters> t = stages::patchTable();
    t.push_back(
        bindField<PatchParameters>(KeySpec{"skip", KeyType::Boolean, "false", "leave the selected cavities unfilled"},
                                   "PatchParameters::skip", &PatchParameters::skip));
    return t;
  }();
  return rows;
}

} // namespace

bool
CavityOverride::selects(const Cavity& cavity, const Eigen::Vector3d& centroid, double amd) const
{
  switch (selector) {
  case Selector::Id: return cavity.id == id;
  case Selector::Sphere: return (centroid - centre).norm() <= radius.resolve(amd);
  case Selector::Box: return (centroid.array() >= box_min.array()).all() && (centroid.array() <= box_max.array()).all();
  }
  return false;
}

void
CavityOverride::apply(PatchParameters& patch, double amd) const
{
  (void)amd;
  for (const Parameter<PatchParameters>& row : overrideTable()) {
    const auto it = values.find(row.spec.name);
    if (it != values.end())
      row.store(patch, it->second);
  }
}

const std::vector<KeySpec>&
cavityOverrideKeys()
{
  static const std::vector<KeySpec> keys = specsOf(overrideTable());
  return keys;
}

const std::vector<KeySpec>&
cavitySelectorKeys()
{
  static const std::vector<KeySpec> keys{
      KeySpec{"id", KeyType::Integer, "0", "the cavity id of an earlier report"}.in(Range::closed(0, 2147483647)),
      KeySpec{"centre", KeyType::Point, "[0, 0, 0]", "sphere: centre"}.in(Range::closed(-1e12, 1e12)),
      KeySpec{"radius", KeyType::Length, "0", "sphere: radius"}.in(Range::closed(0, 1e12)),
      KeySpec{"min", KeyType::Point, "[0, 0, 0]", "box: a corner"}.in(Range::closed(-1e12, 1e12)),
      KeySpec{"max", KeyType::Point, "[0, 0, 0]", "box: the opposite corner"}.in(Range::closed(-1e12, 1e12))};
  return keys;
}

namespace {

std::string
allowed()
{
  std::string list = "id, sphere {centre, radius}, box {min, max}";
  for (const KeySpec& k : cavityOverrideKeys())
    list += ", " + k.name;
  return list;
}

} // namespace

std::vector<CavityOverride>
parseCavityOverrides(const YAML::Node& node, const std::string& file)
{
  std::vector<CavityOverride> out;
  if (!node || node.IsNull())
    return out;
  if (!node.IsSequence())
    throw locationOf(file, node).within("", "cavities").error("'cavities' must be a list of entries");
  const std::vector<KeySpec>& selectors_keys = cavitySelectorKeys();
  for (const YAML::Node& entry : node) {
    const Where where = locationOf(file, entry).within("cavities entry", "cavities");
    if (!entry.IsMap())
      throw where.error("expected a map with id, sphere or box and the keys to override");
    CavityOverride o;
    o.where = locationOf(file, entry).text;
    int selectors = 0;
    forEachKey(entry, file, "cavities entry", "cavities",
               [&](const std::string& key, const YAML::Node&, const YAML::Node& value, const Where& at) {
                 if (key == "id") {
                   o.selector = CavityOverride::Selector::Id;
                   o.id = static_cast<int>(parseValue(value, *findKey(selectors_keys, "id"), at).number);
                   ++selectors;
                   return;
                 }
                 if (key == "sphere" || key == "box") {
                   if (!value.IsMap())
                     throw keyError(at, key, "expected a map");
                   const bool sphere = key == "sphere";
                   o.selector = sphere ? CavityOverride::Selector::Sphere : CavityOverride::Selector::Box;
                   const KeySpec& a = *findKey(selectors_keys, sphere ? "centre" : "min");
                   const KeySpec& b = *findKey(selectors_keys, sphere ? "radius" : "max");
                   std::optional<Value> va, vb;
                   forEachKey(value, file, "cavities entry " + key, "cavities",
                              [&](const std::string& inner, const YAML::Node&, const YAML::Node& v,
                                  const Where& inner_at) {
                                if (inner == a.name)
                                  va = parseValue(v, a, inner_at);
                                else if (inner == b.name)
                                  vb = parseValue(v, b, inner_at);
                                else
                                  throw keyError(inner_at, inner,
                                                 "unknown (a " + key + " has '" + a.name + "' and '" + b.name + "')");
                              });
                   if (!va || !vb)
                     throw keyError(at, key, "needs exactly '" + a.name + "' and '" + b.name + "'");
                   if (sphere) {
                     o.centre = va->point;
                     o.radius = vb->length;
                   }
                   else {
                     o.box_min = va->point.cwiseMin(vb->point);
                     o.box_max = va->point.cwiseMax(vb->point);
                   }
                   ++selectors;
                   return;
                 }
                 const KeySpec* spec = findKey(cavityOverrideKeys(), key);
                 if (!spec)
                   throw at.error("unknown key '" + printable(key) + "' (allowed keys: " + allowed() + ")", key);
                 o.values[key] = parseValue(value, *spec, at);
               });
    if (selectors != 1)
      throw where.error("needs exactly one of 'id', 'sphere' or 'box'");
    out.push_back(std::move(o));
  }
  return out;
}

} // namespace crass
