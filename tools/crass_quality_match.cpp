#include "crass_quality_match.h"

#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace crass::quality {

MatchResult
matchLoops(const pcl::PointCloud<pcl::PointNormal>& kept,
           const pcl::PointCloud<pcl::PointNormal>& truth,
           const std::vector<int>& truth_cavity,
           const std::vector<int>& cavity_ids,
           const pcl::PointCloud<pcl::PointNormal>& scan,
           const std::vector<Cavity>& sets,
           const std::vector<CavityReport>& reports,
           double amd,
           const MatchParameters& parameters)
{
  MatchResult r;
  const std::size_t n = cavity_ids.size();
  r.cut = n;
  r.loops_of.assign(n, {});
  r.found.assign(n, false);
  r.rim_reached.assign(n, std::numeric_limits<double>::quiet_NaN());
  r.filled.assign(n, false);
  std::map<int, std::size_t> slot;
  for (std::size_t k = 0; k < n; ++k)
    slot[cavity_ids[k]] = k;
  std::map<int, const CavityReport*> report_of;
  for (const CavityReport& c : reports)
    report_of[c.id] = &c;

  const auto truth_ptr = truth.makeShared();
  const pcl::Indices truth_finite = finiteIndices(truth);
  const auto truth_search = truth_finite.empty() ? nullptr : makeSearch<pcl::PointNormal>(truth_ptr, truth_finite);
  const double near = parameters.rim_distance * amd;
  pcl::Indices nn;
  std::vector<float> d2;

  // Which cavity's rim each loop lies on (-1: none).
  std::vector<int> on(sets.size(), -1);
  for (std::size_t l = 0; l < sets.size(); ++l) {
    std::vector<std::size_t> votes(n, 0);
    for (pcl::index_t b : sets[l].boundary)
      if (truth_search && truth_search->nearestKSearch(scan[std::size_t(b)], 1, nn, d2) > 0 &&
          std::sqrt(double(d2[0])) <= near) {
        const auto it = slot.find(truth_cavity[std::size_t(nn[0])]);
        if (it != slot.end())
          ++votes[it->second];
      }
    const auto best = std::max_element(votes.begin(), votes.end());
    if (best != votes.end() && !sets[l].boundary.empty() &&
        double(*best) >= parameters.loop_share * double(sets[l].boundary.size()))
      on[l] = static_cast<int>(best - votes.begin());
  }

  // Each cavity's rim points, to test whether a loop follows all of it.
  std::vector<std::vector<std::size_t>> rim(n);
  {
    const auto kept_ptr = kept.makeShared();
    const pcl::Indices kept_finite = finiteIndices(kept);
    const auto kept_search = makeSearch<pcl::PointNormal>(kept_ptr, kept_finite);
    std::vector<int> rim_of(kept.size(), -1);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const auto it = slot.find(truth_cavity[i]);
      if (it == slot.end() || !pcl::isFinite(truth[i]))
        continue;
      kept_search->radiusSearch(truth[i], parameters.rim_band * amd, nn, d2);
      for (pcl::index_t j : nn)
        if (rim_of[std::size_t(j)] != int(it->second)) {
          rim_of[std::size_t(j)] = int(it->second);
          rim[it->second].push_back(std::size_t(j));
        }
    }
  }

  for (std::size_t l = 0; l < sets.size(); ++l) {
    const auto rep = report_of.find(sets[l].id);
    const bool closed = rep != report_of.end() ? rep->second->closed : sets[l].closed;
    const bool filled = rep != report_of.end() && rep->second->status == CavityStatus::Filled;
    ++r.loops;
    r.closed += closed;
    if (on[l] < 0) {
      r.false_fills += filled;
      if (filled)
        r.unmatched_filled.push_back(sets[l].id);
      continue;
    }
    r.loops_of[std::size_t(on[l])].push_back(static_cast<int>(l));
    if (filled)
      r.filled[std::size_t(on[l])] = true;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (r.loops_of[k].size() == 1) {
      const std::size_t l = std::size_t(r.loops_of[k][0]);
      const auto rep = report_of.find(sets[l].id);
      const bool closed = rep != report_of.end() ? rep->second->closed : sets[l].closed;
      // The loop must follow the rim, not one side of it.
      pcl::PointCloud<pcl::PointNormal>::Ptr outline(new pcl::PointCloud<pcl::PointNormal>);
      for (pcl::index_t b : sets[l].boundary)
        outline->push_back(scan[std::size_t(b)]);
      const auto outline_search = makeSearch<pcl::PointNormal>(outline, finiteIndices(*outline));
      std::size_t reached = 0;
      for (std::size_t i : rim[k])
        if (outline_search->nearestKSearch(kept[i], 1, nn, d2) > 0 && std::sqrt(double(d2[0])) <= near)
          ++reached;
      r.rim_reached[k] = rim[k].empty() ? 0.0 : double(reached) / double(rim[k].size());
      r.found[k] = closed && !rim[k].empty() && double(reached) >= parameters.rim_share * double(rim[k].size());
    }
    r.found_count += r.found[k];
    r.filled_count += r.filled[k];
  }
  return r;
}

} // namespace crass::quality
