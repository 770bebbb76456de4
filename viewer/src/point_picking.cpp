#include <crass/viewer/point_picking.h>

#include <crass/viewer/cavity_labels.h>
#include <crass/viewer/palette.h>

#include <crass/filters/point_access.h>

#include <cmath>
#include <cstdio>

namespace crass {

PointLocator::PointLocator(const ViewerData& data) : data_(data), cloud_tree_(true), patch_tree_(true)
{
  if (data.cloud && !data.cloud->empty()) {
    const pcl::Indices finite = finiteIndices(*data.cloud);
    if (!finite.empty()) {
      cloud_tree_.setInputCloud(data.cloud, std::make_shared<const pcl::Indices>(finite));
      have_cloud_ = true;
    }
  }
  if (data.patches && !data.patches->empty()) {
    const pcl::Indices finite = finiteIndices(*data.patches);
    if (!finite.empty()) {
      patch_tree_.setInputCloud(data.patches, std::make_shared<const pcl::Indices>(finite));
      have_patches_ = true;
    }
  }
}

PickResult
PointLocator::nearest(const Eigen::Vector3d& location, bool with_patches) const
{
  PickResult best;
  if (!location.allFinite())
    return best;
  pcl::PointNormal query;
  query.x = float(location.x());
  query.y = float(location.y());
  query.z = float(location.z());
  pcl::Indices index(1);
  std::vector<float> sqr(1);
  const auto search = [&](const pcl::search::KdTree<pcl::PointNormal>& tree,
                          const pcl::PointCloud<pcl::PointNormal>& cloud, bool patch) {
    if (tree.nearestKSearch(query, 1, index, sqr) < 1)
      return;
    const double d = std::sqrt(double(sqr[0]));
    if (best.found && d >= best.distance)
      return;
    best.found = true;
    best.patch = patch;
    best.index = static_cast<std::size_t>(index[0]);
    best.position = cloud[best.index].getVector3fMap();
    best.distance = d;
  };
  if (have_cloud_)
    search(cloud_tree_, *data_.cloud, false);
  if (with_patches && have_patches_)
    search(patch_tree_, *data_.patches, true);
  return best;
}

namespace {

std::string
format(const char* pattern, double a, double b = 0.0, double c = 0.0)
{
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

std::string
cavityText(const ViewerData& data, int id)
{
  std::string out = "cavity " + std::to_string(id);
  if (const ViewerCavity* c = data.findCavity(id)) {
    const std::string status = cavityStatusText(*c, data.has_status);
    if (!status.empty())
      out += " (" + status + ")";
  }
  return out;
}

/// ", NAME VALUE UNIT" of an optional map, ", NAME not computed" for NaN, nothing
/// when the map is absent.
std::string
optionalMapText(const std::vector<float>& values, std::size_t index, const char* name, const char* pattern, double amd)
{
  if (index >= values.size())
    return {};
  const float value = values[index];
  if (!std::isfinite(value))
    return std::string(", ") + name + " not computed";
  return std::string(", ") + name + " " + format(pattern, value, amd > 0.0 ? value / amd : 0.0);
}

} // namespace

std::string
describePick(const PickResult& pick, const ViewerData& data)
{
  if (!pick.found)
    return "nothing picked";
  const std::string where = format("(%.6g, %.6g, %.6g)", pick.position.x(), pick.position.y(), pick.position.z());
  if (pick.patch) {
    const int id = pick.index < data.patch_cavity.size() ? data.patch_cavity[pick.index] : -1;
    return "patch point " + std::to_string(pick.index) + " " + where + ", " + cavityText(data, id);
  }
  std::string out = "point " + std::to_string(pick.index) + " " + where;
  if (!data.hasMaps())
    return out + ", no maps";
  const float alpha = data.alpha_max[pick.index];
  out += std::isfinite(alpha) ? format(", alpha_max %.4f rad (%.3f pi)", alpha, alpha / EIGEN_PI)
                              : std::string(", alpha_max not computed");
  const float offset = data.centroid_offset[pick.index];
  if (!std::isfinite(offset))
    out += ", centroid offset not computed";
  else if (data.amd > 0.0)
    out += format(", centroid offset %.4g (%.3f amd)", offset, offset / data.amd);
  else
    out += format(", centroid offset %.4g", offset);
  out += optionalMapText(data.empty_circle, pick.index, "empty circle", "%.3g h", 0.0);
  out += optionalMapText(data.local_spacing, pick.index, "local spacing", data.amd > 0.0 ? "%.4g (%.3f amd)" : "%.4g",
                         data.amd);
  out += data.boundary[pick.index] ? ", boundary" : ", not boundary";
  if (pick.index < data.strength.size()) {
    const std::uint8_t s = data.strength[pick.index];
    const char* name = strengthName(s);
    out += name ? std::string(", strength ") + name : ", strength " + std::to_string(int(s)) + " (unknown)";
  }
  const int id = data.cavity[pick.index];
  out += id >= 0 ? ", " + cavityText(data, id) : std::string(", cavity -1");
  return out;
}

} // namespace crass
