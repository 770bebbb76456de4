#include "crass_quality_cuts.h"

#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/common/point_tests.h>

#include <map>
#include <utility>

namespace crass::quality {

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
