#include <crass/io/atomic_file.h>
#include <crass/io/ply_columns.h>
#include <crass/pipeline/maps_file.h>

#include <cmath>
#include <cstddef>
#include <limits>

namespace crass {

namespace {

// --- the schema: every property of a maps file, in the order written -------------

enum class Property {
  X,
  Y,
  Z,
  NormalX,
  NormalY,
  NormalZ,
  AlphaMax,
  CentroidOffset,
  Boundary,
  Cavity,
  EmptyCircle,
  LocalSpacing,
  Strength
};

enum class Group {
  Position,  ///< required
  Normal,    ///< written always, optional when read
  Selection, ///< required
  Robust     ///< the robust test's maps: written and read when there
};

struct PropertyInfo {
  Property property;
  const char* name;
  Group group;
  /// Unit or meaning, named in the file's comment line.
  const char* meaning;
};

constexpr PropertyInfo kSchema[] = {{Property::X, "x", Group::Position, nullptr},
                                    {Property::Y, "y", Group::Position, nullptr},
                                    {Property::Z, "z", Group::Position, nullptr},
                                    {Property::NormalX, "nx", Group::Normal, nullptr},
                                    {Property::NormalY, "ny", Group::Normal, nullptr},
                                    {Property::NormalZ, "nz", Group::Normal, nullptr},
                                    {Property::AlphaMax, "alpha_max", Group::Selection, "radians"},
                                    {Property::CentroidOffset, "centroid_offset", Group::Selection, "cloud units"},
                                    {Property::Boundary, "boundary", Group::Selection, "0/1"},
                                    {Property::Cavity, "cavity", Group::Selection,
                                     "-1 or the cavity id of a boundary point"},
                                    {Property::EmptyCircle, "empty_circle", Group::Robust, "local spacings"},
                                    {Property::LocalSpacing, "local_spacing", Group::Robust, "cloud units"},
                                    {Property::Strength, "strength", Group::Robust, "0 none, 1 weak, 2 strong"}};

constexpr std::size_t kProperties = sizeof(kSchema) / sizeof(kSchema[0]);

/// kSchema[k] describes Property k, so a property indexes the columns read.
constexpr bool
schemaInOrder()
{
  for (std::size_t k = 0; k < kProperties; ++k)
    if (static_cast<std::size_t>(kSchema[k].property) != k)
      return false;
  return true;
}
static_assert(schemaInOrder(), "kSchema must list the properties in enum order");

bool
hasRobust(const MapsValues& values)
{
  return !values.empty_circle.empty() || !values.local_spacing.empty() || !values.strength.empty();
}

// --- writing ---------------------------------------------------------------------

template <typename PointT>
PlyColumn
column(const PropertyInfo& info, const pcl::PointCloud<PointT>& points, const MapsValues& v)
{
  switch (info.property) {
  case Property::X: return plyColumn(info.name, points, &PointT::x);
  case Property::Y: return plyColumn(info.name, points, &PointT::y);
  case Property::Z: return plyColumn(info.name, points, &PointT::z);
  case Property::NormalX: return plyColumn(info.name, points, &PointT::normal_x);
  case Property::NormalY: return plyColumn(info.name, points, &PointT::normal_y);
  case Property::NormalZ: return plyColumn(info.name, points, &PointT::normal_z);
  case Property::AlphaMax: return plyColumn(info.name, v.alpha_max);
  case Property::CentroidOffset: return plyColumn(info.name, v.centroid_offset);
  case Property::Boundary: return plyColumn(info.name, v.boundary);
  case Property::Cavity: return plyColumn(info.name, v.cavity);
  case Property::EmptyCircle: return plyColumn(info.name, v.empty_circle);
  case Property::LocalSpacing: return plyColumn(info.name, v.local_spacing);
  case Property::Strength: return plyColumn(info.name, v.strength);
  }
  return {};
}

/// The number of values of a non-point property.
std::size_t
valueCount(Property property, const MapsValues& v)
{
  switch (property) {
  case Property::AlphaMax: return v.alpha_max.size();
  case Property::CentroidOffset: return v.centroid_offset.size();
  case Property::Boundary: return v.boundary.size();
  case Property::Cavity: return v.cavity.size();
  case Property::EmptyCircle: return v.empty_circle.size();
  case Property::LocalSpacing: return v.local_spacing.size();
  case Property::Strength: return v.strength.size();
  default: return 0;
  }
}

// --- reading ---------------------------------------------------------------------

/// Stores vertex i of the columns read into `maps`.
class MapsRow {
public:
  explicit MapsRow(const PlyColumns& columns) : columns_(columns) {}

  bool
  has(Property p) const
  {
    return columns_.values[static_cast<std::size_t>(p)].has_value();
  }

  double
  at(Property p, std::size_t i) const
  {
    return (*columns_.values[static_cast<std::size_t>(p)])[i];
  }

  void
  store(std::size_t i, bool has_normals, PointMaps& maps) const
  {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    pcl::PointNormal& p = maps.points[i];
    p.x = float(at(Property::X, i));
    p.y = float(at(Property::Y, i));
    p.z = float(at(Property::Z, i));
    p.normal_x = has_normals ? float(at(Property::NormalX, i)) : nan;
    p.normal_y = has_normals ? float(at(Property::NormalY, i)) : nan;
    p.normal_z = has_normals ? float(at(Property::NormalZ, i)) : nan;
    p.curvature = 0.0f;
    maps.alpha_max[i] = float(at(Property::AlphaMax, i));
    maps.centroid_offset[i] = float(at(Property::CentroidOffset, i));
    maps.boundary[i] = at(Property::Boundary, i) != 0.0 ? 1 : 0;
    const double cavity = at(Property::Cavity, i);
    maps.cavity[i] = std::isfinite(cavity) && cavity >= 0.0 ? static_cast<int>(cavity) : -1;
    if (has(Property::EmptyCircle))
      maps.empty_circle[i] = float(at(Property::EmptyCircle, i));
    if (has(Property::LocalSpacing))
      maps.local_spacing[i] = float(at(Property::LocalSpacing, i));
    if (has(Property::Strength)) {
      const double strength = at(Property::Strength, i);
      maps.strength[i] = strength >= 0.0 && strength <= 255.0 ? static_cast<std::uint8_t>(strength) : std::uint8_t(255);
    }
  }

private:
  const PlyColumns& columns_;
};

} // namespace

template <typename PointT>
void
saveMaps(const std::string& path, const pcl::PointCloud<PointT>& points, const MapsValues& values, bool binary)
{
  const bool robust = hasRobust(values);
  std::vector<PlyColumn> columns;
  PlyWriteOptions options;
  options.binary = binary;
  options.comment = "crass maps: ";
  bool first = true;
  for (const PropertyInfo& info : kSchema) {
    if (info.group == Group::Robust && !robust)
      continue;
    if (info.group == Group::Selection || info.group == Group::Robust) {
      if (valueCount(info.property, values) != points.size())
        throw IoError(path, std::to_string(valueCount(info.property, values)) + " values of " + info.name + " for " +
                                std::to_string(points.size()) + " points");
      options.comment += std::string(first ? "" : ", ") + info.name + " (" + info.meaning + ")";
      first = false;
    }
    columns.push_back(column(info, points, values));
  }
  writePlyColumns(path, points.size(), columns, options);
}

template void
saveMaps(const std::string&, const pcl::PointCloud<pcl::PointNormal>&, const MapsValues&, bool);
template void
saveMaps(const std::string&, const pcl::PointCloud<pcl::PointXYZRGBNormal>&, const MapsValues&, bool);

PointMaps
loadMaps(const std::string& path)
{
  std::vector<std::string> names;
  for (const PropertyInfo& info : kSchema)
    names.emplace_back(info.name);
  const PlyColumns columns = readPlyColumns(path, names);
  const MapsRow row(columns);

  std::string missing;
  for (std::size_t k = 0; k < kProperties; ++k) {
    const PropertyInfo& info = kSchema[k];
    const bool required = info.group == Group::Position || info.group == Group::Selection;
    if (required && !row.has(info.property))
      missing += std::string(missing.empty() ? "" : ", ") + info.name;
  }
  if (!missing.empty())
    throw IoError(path, "not a maps file: no vertex field " + missing +
                            " (maps come from `crass fill --set outputs.maps=FILE`)");

  PointMaps maps;
  maps.has_normals = row.has(Property::NormalX) && row.has(Property::NormalY) && row.has(Property::NormalZ);
  const std::size_t n = columns.count;
  maps.points.resize(n);
  maps.alpha_max.resize(n);
  maps.centroid_offset.resize(n);
  maps.boundary.resize(n);
  maps.cavity.resize(n);
  maps.empty_circle.resize(row.has(Property::EmptyCircle) ? n : 0);
  maps.local_spacing.resize(row.has(Property::LocalSpacing) ? n : 0);
  maps.strength.resize(row.has(Property::Strength) ? n : 0);
  for (std::size_t i = 0; i < n; ++i)
    row.store(i, maps.has_normals, maps);
  maps.points.width = static_cast<std::uint32_t>(n);
  maps.points.height = 1;
  maps.points.is_dense = false;
  return maps;
}

} // namespace crass
