#include "stages/stages.h"

#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/errors.h>

#include <algorithm>

namespace crass {

bool
CavityOverride::selects(const Cavity& cavity, const Eigen::Vector3d& centroid, double amd) const
{
  switch (selector) {
  case Selector::Id: return cavity.id == id;
  case Selector::Sphere: return (centroid - centre).norm() <= radius.resolve(amd);
  case Selector::Box:
    return (centroid.array() >= box_min.array()).all() && (centroid.array() <= box_max.array()).all();
  }
  return false;
}

void
CavityOverride::apply(PatchParameters& patch, double amd) const
{
  (void)amd;
  for (const auto& [key, v] : values) {
    if (key == "degree") {
      patch.degree_u = v.degree[0];
      patch.degree_v = v.degree[1];
    }
    else if (key == "max_degree")
      patch.max_auto_degree = static_cast<int>(v.number);
    else if (key == "boundary_weight")
      patch.boundary_weight = v.number;
    else if (key == "surrounding_weight")
      patch.surrounding_weight = v.number;
    else if (key == "uv_margin")
      patch.uv_margin = v.number;
    else if (key == "sampling_step")
      patch.sampling_step = v.length;
    else if (key == "rim_band")
      patch.rim_band = v.length;
    else if (key == "normal_weight")
      patch.normal_weight = std::max(0.0, v.number);
    else if (key == "robust_iterations")
      patch.robust_iterations = static_cast<int>(std::clamp(v.number, 0.0, 100.0));
    else if (key == "sampling_spacing" && v.number > 0.0)
      patch.sampling_spacing = v.number;
    else if (key == "skip")
      patch.skip = v.boolean;
  }
}

const std::vector<KeySpec>&
cavityOverrideKeys()
{
  static const std::vector<KeySpec> keys = [] {
    std::vector<KeySpec> k = stages::patchKeys();
    k.push_back({"skip", KeyType::Boolean, "false", "leave the selected cavities unfilled"});
    return k;
  }();
  return keys;
}

namespace {

const KeySpec kId{"id", KeyType::Integer, "0", "cavity id from an earlier report"};
const KeySpec kCentre{"centre", KeyType::Point, "[0, 0, 0]", "sphere centre"};
const KeySpec kRadius{"radius", KeyType::Length, "0", "sphere radius"};
const KeySpec kMin{"min", KeyType::Point, "[0, 0, 0]", "box corner"};
const KeySpec kMax{"max", KeyType::Point, "[0, 0, 0]", "box corner"};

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
    throw ConfigError(locationOf(file, node) + ": 'cavities' must be a list of entries");
  for (const YAML::Node& entry : node) {
    const std::string where = locationOf(file, entry) + ": cavities entry";
    if (!entry.IsMap())
      throw ConfigError(where + ": expected a map with id, sphere or box and the keys to override");
    CavityOverride o;
    o.where = locationOf(file, entry);
    int selectors = 0;
    for (const auto& item : entry) {
      const std::string key = item.first.as<std::string>();
      const std::string at = locationOf(file, item.first) + ": cavities entry";
      if (key == "id") {
        o.selector = CavityOverride::Selector::Id;
        o.id = static_cast<int>(parseValue(item.second, kId, at).number);
        ++selectors;
      }
      else if (key == "sphere" || key == "box") {
        if (!item.second.IsMap())
          throw ConfigError(at + ": key '" + key + "': expected a map");
        const bool sphere = key == "sphere";
        o.selector = sphere ? CavityOverride::Selector::Sphere : CavityOverride::Selector::Box;
        const KeySpec& a = sphere ? kCentre : kMin;
        const KeySpec& b = sphere ? kRadius : kMax;
        if (item.second.size() != 2 || !item.second[a.name] || !item.second[b.name])
          throw ConfigError(at + ": key '" + key + "': needs exactly '" + a.name + "' and '" + b.name + "'");
        const Value va = parseValue(item.second[a.name], a, at + " " + key);
        const Value vb = parseValue(item.second[b.name], b, at + " " + key);
        if (sphere) {
          o.centre = va.point;
          o.radius = vb.length;
        }
        else {
          o.box_min = va.point.cwiseMin(vb.point);
          o.box_max = va.point.cwiseMax(vb.point);
        }
        ++selectors;
      }
      else {
        const KeySpec* spec = nullptr;
        for (const KeySpec& k : cavityOverrideKeys())
          if (k.name == key)
            spec = &k;
        if (!spec)
          throw ConfigError(at + ": unknown key '" + key + "' (allowed keys: " + allowed() + ")");
        o.values[key] = parseValue(item.second, *spec, at);
      }
    }
    if (selectors != 1)
      throw ConfigError(where + ": needs exactly one of 'id', 'sphere' or 'box'");
    out.push_back(std::move(o));
  }
  return out;
}

} // namespace crass
