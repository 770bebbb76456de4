#include <crass/assess/cavity_list.h>
#include <crass/io/atomic_file.h>
#include <crass/io/json.h>

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace crass {

namespace {

Json
cavityJson(const ArtificialCavity& c)
{
  Json o = Json::object();
  o.set("id", Json::number(c.id));
  o.set("shape", Json::string(toString(c.shape)));
  o.set("centre", Json::numbers(c.centre));
  o.set("normal", Json::numbers(c.normal));
  o.set("axis", Json::numbers(c.axis));
  o.set("radii", Json::numbers(std::vector<double>{c.radius, c.radius2}));
  if (c.shape == CavityShape::Blob) {
    o.set("harmonics", Json::numbers(c.harmonics));
    o.set("phases", Json::numbers(c.phases));
  }
  o.set("points", Json::number(double(c.points)));
  return o;
}

Eigen::Vector3d
readVec(const YAML::Node& n, const std::string& key, const std::string& path)
{
  if (!n[key] || !n[key].IsSequence() || n[key].size() != 3)
    throw IoError(path, "a cavity needs \"" + key + "\": [x, y, z]");
  return Eigen::Vector3d(n[key][0].as<double>(), n[key][1].as<double>(), n[key][2].as<double>());
}

ArtificialCavity
readCavity(const YAML::Node& n, const std::string& path)
{
  ArtificialCavity c;
  if (!n["id"])
    throw IoError(path, "a cavity has no \"id\"");
  c.id = n["id"].as<int>();
  c.shape = cavityShapeFromString(n["shape"] ? n["shape"].as<std::string>() : "disc");
  c.centre = readVec(n, "centre", path);
  c.normal = readVec(n, "normal", path);
  c.axis = n["axis"] ? readVec(n, "axis", path) : c.normal.unitOrthogonal();
  if (n["radii"] && n["radii"].IsSequence() && n["radii"].size() >= 1) {
    c.radius = n["radii"][0].as<double>();
    c.radius2 = n["radii"].size() > 1 ? n["radii"][1].as<double>() : c.radius;
  }
  if (n["harmonics"])
    c.harmonics = n["harmonics"].as<std::vector<double>>();
  if (n["phases"])
    c.phases = n["phases"].as<std::vector<double>>();
  if (n["points"])
    c.points = n["points"].as<std::size_t>();
  return c;
}

} // namespace

std::string
cavityListJson(const std::vector<ArtificialCavity>& cavities, const std::string& source, double amd)
{
  Json root = Json::object();
  root.set("source", Json::string(source));
  root.set("amd", Json::number(amd));
  Json all = Json::array();
  for (const ArtificialCavity& c : cavities)
    all.push(cavityJson(c));
  root.set("cavities", all);
  return root.dump() + "\n";
}

void
writeCavityList(const std::string& path,
                const std::vector<ArtificialCavity>& cavities,
                const std::string& source,
                double amd)
{
  const std::string text = cavityListJson(cavities, source, amd);
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

std::vector<ArtificialCavity>
readCavityList(const std::string& path)
{
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e) {
    throw IoError(path, std::string("cannot read the cavity list: ") + e.what());
  }
  std::vector<ArtificialCavity> out;
  try {
    // A document that is no map (a bare number, a list) has no "cavities" either.
    const YAML::Node cavities = root.IsMap() ? root["cavities"] : YAML::Node();
    if (!cavities || !cavities.IsSequence())
      throw IoError(path, "no \"cavities\" array");
    for (const YAML::Node& n : cavities)
      out.push_back(readCavity(n, path));
  }
  catch (const YAML::Exception& e) {
    throw IoError(path, std::string("bad cavity list: ") + e.what());
  }
  catch (const std::invalid_argument& e) {
    throw IoError(path, e.what());
  }
  return out;
}

} // namespace crass
