#include "crass_quality_cuts.h"

#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <utility>

namespace crass::quality {

void
addPlacedCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                  const std::vector<Eigen::Vector3d>& places,
                  double radius,
                  double gap,
                  std::uint64_t seed,
                  std::vector<ArtificialCavity>& cavities,
                  std::size_t limit)
{
  std::size_t added = 0;
  const CavityShape shapes[] = {CavityShape::Blob, CavityShape::Disc, CavityShape::Ellipse};
  for (std::size_t k = 0; k < places.size() && added < limit; ++k) {
    const CavityShape shape = shapes[k % 3];
    ArtificialCavity c = cavityAt(cloud, places[k], shape, radius, 0.7 * radius, seed + k);
    bool room = true;
    for (const ArtificialCavity& o : cavities)
      room = room && (o.centre - c.centre).norm() >= o.reach() + c.reach() + gap;
    if (!room)
      continue;
    c.id = cavities.empty() ? 0 : cavities.back().id + 1;
    cavities.push_back(c);
    ++added;
  }
}

namespace {

/// `score` (lower first) of 3000 seeded points of `cloud` with a normal, given their
/// neighbours within `radius`; points it gives NaN are left out. Sorted, lowest first.
template <typename Score>
std::vector<std::pair<double, std::size_t>>
scoreSeededPoints(const pcl::PointCloud<pcl::PointNormal>& cloud, double radius, std::uint64_t seed, Score score)
{
  std::vector<std::pair<double, std::size_t>> scored;
  const pcl::Indices all = finiteIndices(cloud);
  if (all.empty())
    return scored;
  const auto search = makeSearch<pcl::PointNormal>(cloud.makeShared(), all);
  std::mt19937_64 random(seed);
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t s = 0; s < 3000; ++s) {
    const std::size_t i = std::size_t(all[random() % all.size()]);
    if (!hasUsableNormal(cloud[i]))
      continue;
    search->radiusSearch(cloud[i], radius, nn, d2);
    const double value = score(i, nn);
    if (!std::isnan(value))
      scored.emplace_back(value, i);
  }
  std::sort(scored.begin(), scored.end());
  return scored;
}

} // namespace

std::vector<Eigen::Vector3d>
foldPlaces(const pcl::PointCloud<pcl::PointNormal>& cloud, double amd, std::size_t count, std::uint64_t seed)
{
  // The least cosine between the point's normal and a neighbour's: strongest fold first.
  const auto scored = scoreSeededPoints(cloud, 6.0 * amd, seed, [&](std::size_t i, const pcl::Indices& nn) {
    double worst = 1.0;
    for (pcl::index_t j : nn)
      if (hasUsableNormal(cloud[std::size_t(j)]))
        worst = std::min(worst, double(normalOf(cloud[i]).dot(normalOf(cloud[std::size_t(j)]))));
    return worst;
  });
  std::vector<Eigen::Vector3d> out;
  for (const auto& [score, i] : scored) {
    if (out.size() == 4 * count)
      break;
    out.push_back(positionOf(cloud[i]));
  }
  return out;
}

std::vector<Eigen::Vector3d>
concavePlaces(const pcl::PointCloud<pcl::PointNormal>& cloud, double radius, std::size_t count, std::uint64_t seed)
{
  std::vector<Eigen::Vector3d> out;
  if (!(radius > 0.0))
    return out;
  // Minus the concavity, kept where positive: most concave first.
  const auto scored = scoreSeededPoints(cloud, radius, seed, [&](std::size_t i, const pcl::Indices& nn) {
    const Eigen::Vector3d p = positionOf(cloud[i]);
    const Eigen::Vector3d n = normalOf(cloud[i]).normalized();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t used = 0;
    for (pcl::index_t j : nn) {
      const pcl::PointNormal& q = cloud[std::size_t(j)];
      if (!hasUsableNormal(q) || normalOf(q).dot(n) <= 0.0)
        continue;
      sum += positionOf(q);
      ++used;
    }
    const double score = used < 3 ? 0.0 : (sum / double(used) - p).dot(n) / radius;
    return score > 0.0 ? -score : std::numeric_limits<double>::quiet_NaN();
  });
  for (const auto& entry : scored) {
    if (out.size() == 4 * count)
      break;
    const Eigen::Vector3d p = positionOf(cloud[entry.second]);
    if (std::all_of(out.begin(), out.end(), [&](const Eigen::Vector3d& q) { return (q - p).norm() >= radius; }))
      out.push_back(p);
  }
  return out;
}

double
cutLinkDistance(const pcl::PointCloud<pcl::PointNormal>& cloud, double amd)
{
  const pcl::Indices all = finiteIndices(cloud);
  const double floor = 2.5 * amd;
  if (all.size() < 9)
    return floor;
  const auto search = makeSearch<pcl::PointNormal>(cloud.makeShared(), all);
  std::mt19937_64 random(19);
  std::vector<double> eighth;
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t s = 0; s < std::min<std::size_t>(4000, all.size()); ++s) {
    const pcl::index_t i = all.size() <= 4000 ? all[s] : all[random() % all.size()];
    if (search->nearestKSearch(cloud[std::size_t(i)], 9, nn, d2) == 9) // itself and 8 more
      eighth.push_back(std::sqrt(double(d2[8])));
  }
  if (eighth.empty())
    return floor;
  std::nth_element(eighth.begin(), eighth.begin() + std::ptrdiff_t(eighth.size() / 2), eighth.end());
  return std::max(floor, 1.25 * eighth[eighth.size() / 2]);
}

void
keepAwayFrom(const std::vector<Eigen::Vector3d>& rim, double amd, std::vector<ArtificialCavity>& cavities)
{
  std::vector<ArtificialCavity> kept;
  for (const ArtificialCavity& c : cavities) {
    bool clear = true;
    for (const Eigen::Vector3d& p : rim)
      clear = clear && (p - c.centre).norm() > c.reach() + 4.0 * amd;
    if (clear)
      kept.push_back(c);
  }
  for (std::size_t k = 0; k < kept.size(); ++k)
    kept[k].id = static_cast<int>(k);
  cavities = kept;
}

std::vector<int>
thinPartCavities(const ArtificialCut& cut, double amd)
{
  std::vector<int> thin;
  if (cut.kept.empty() || cut.removed.size() != cut.removed_cavity.size())
    return thin;
  const auto kept = cut.kept.makeShared();
  const auto search = makeSearch<pcl::PointNormal>(kept, finiteIndices(cut.kept));
  // One pass over the removed points: per cavity id, those counted and those backed
  // by a far side.
  std::map<int, std::pair<std::size_t, std::size_t>> counts;
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t i = 0; i < cut.removed.size(); ++i) {
    const pcl::PointNormal& p = cut.removed[i];
    if (!pcl::isFinite(p) || !hasUsableNormal(p))
      continue;
    auto& [removed, backed] = counts[cut.removed_cavity[i]];
    ++removed;
    search->radiusSearch(p, 2.0 * amd, nn, d2);
    for (pcl::index_t j : nn) {
      const pcl::PointNormal& q = cut.kept[static_cast<std::size_t>(j)];
      // Facing away and behind it: the far side, not the other face of a crease.
      const double behind = (positionOf(q) - positionOf(p)).dot(normalOf(p));
      if (hasUsableNormal(q) && normalOf(q).dot(normalOf(p)) < 0.0f && behind < -0.5 * amd) {
        ++backed;
        break;
      }
    }
  }
  for (const ArtificialCavity& c : cut.cavities) {
    const auto at = counts.find(c.id);
    if (at != counts.end() && 4 * at->second.second > at->second.first)
      thin.push_back(c.id);
  }
  return thin;
}

} // namespace crass::quality
