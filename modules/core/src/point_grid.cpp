#include <crass/core/point_grid.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

namespace crass {

namespace {

constexpr int kKeyBits = 21;
constexpr std::int64_t kKeyLimit = std::int64_t(1) << kKeyBits; // cells per axis

std::uint64_t
packKey(const Eigen::Array3i& c)
{
  return (std::uint64_t(c.x()) << (2 * kKeyBits)) | (std::uint64_t(c.y()) << kKeyBits) | std::uint64_t(c.z());
}

std::uint64_t
slotOf(std::uint64_t key, std::uint64_t mask)
{
  return (key * 0x9E3779B97F4A7C15ull >> 17) & mask;
}

struct Closer {
  bool
  operator()(const GridNeighbour& a, const GridNeighbour& b) const
  {
    return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance && a.id < b.id);
  }
};
constexpr Closer closer{};

/// Squared distance summed as FLANN's L2 does, x then y then z, in float (Eigen's
/// squaredNorm may pair the terms differently and round otherwise).
inline float
squaredDistance(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  const float dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

/// A key whose unsigned order is the order of (squared distance, id) for squared
/// distances >= 0 (their IEEE bits order like the values) and ids >= 0.
std::uint64_t
sortKey(float squared_distance, std::int32_t id)
{
  std::uint32_t bits;
  std::memcpy(&bits, &squared_distance, sizeof bits);
  return (std::uint64_t(bits) << 32) | std::uint32_t(id);
}

GridNeighbour
fromKey(std::uint64_t key)
{
  const std::uint32_t bits = std::uint32_t(key >> 32);
  float squared_distance;
  std::memcpy(&squared_distance, &bits, sizeof squared_distance);
  return {squared_distance, std::int32_t(std::uint32_t(key))};
}

/// Occupied cells of a cell size over the points of `sample` (a strided subset).
std::size_t
occupiedCells(const std::vector<Eigen::Vector3f>& positions,
              std::size_t stride,
              const Eigen::Vector3f& origin,
              float cell,
              std::vector<std::uint64_t>& keys)
{
  keys.clear();
  for (std::size_t i = 0; i < positions.size(); i += stride) {
    const Eigen::Array3f f = ((positions[i] - origin) / cell).array().floor();
    const Eigen::Array3f capped = f.min(float(kKeyLimit - 1));
    keys.push_back(packKey(capped.cast<int>()));
  }
  std::sort(keys.begin(), keys.end());
  return std::size_t(std::unique(keys.begin(), keys.end()) - keys.begin());
}

/// A cell edge at which an occupied cell holds about `target` points. Assumes the
/// points lie on a surface (occupancy grows with the square of the cell edge), which
/// the build checks afterwards; a strided subset of 1 in `stride` points with cells
/// sqrt(stride) times larger has the same occupancy on a surface.
float
chooseCellSize(const std::vector<Eigen::Vector3f>& positions,
               const Eigen::Vector3f& origin,
               const Eigen::Vector3f& span,
               float target)
{
  const std::size_t n = positions.size();
  const std::size_t stride = std::max<std::size_t>(1, n / 32768);
  const std::size_t sampled = (n + stride - 1) / stride;
  const float widest = std::max(span.maxCoeff(), std::numeric_limits<float>::min());
  // Start from a volume-filling guess; never finer than the extent allows for the keys.
  const double volume = double(std::max(span.x(), widest * 1e-3f)) * double(std::max(span.y(), widest * 1e-3f)) *
                        double(std::max(span.z(), widest * 1e-3f));
  const float floor_cell = widest / float(kKeyLimit - 2);
  float cell = std::max(floor_cell, float(std::cbrt(volume / double(sampled))));
  std::vector<std::uint64_t> keys;
  keys.reserve(sampled);
  for (int step = 0; step < 6; ++step) {
    const std::size_t cells = occupiedCells(positions, stride, origin, cell, keys);
    const float occupancy = float(sampled) / float(std::max<std::size_t>(cells, 1));
    if (occupancy > 0.8f * target && occupancy < 1.25f * target)
      break;
    const float factor = std::sqrt(target / occupancy);
    cell = std::max(floor_cell, cell * std::min(4.0f, std::max(0.25f, factor)));
  }
  return std::max(floor_cell, cell / std::sqrt(float(stride)));
}

} // namespace

Eigen::Array3i
PointGrid::cellOf(const Eigen::Vector3f& p) const
{
  const Eigen::Array3f f = ((p - origin_) / cell_).array().floor();
  // Far queries are clamped to one cell beyond the grid, which keeps the integer
  // arithmetic in range; the ring search treats them like any outside point.
  const Eigen::Array3f lo = Eigen::Array3f::Constant(-1.0f);
  const Eigen::Array3f hi = extent_.cast<float>();
  return f.max(lo).min(hi).cast<int>();
}

std::int64_t
PointGrid::findCell(const Cell& c) const
{
  if ((c < 0).any() || (c >= extent_).any())
    return -1;
  const std::uint64_t key = packKey(c) + 1;
  for (std::uint64_t s = slotOf(key, slot_mask_);; s = (s + 1) & slot_mask_) {
    if (slot_key_[s] == key)
      return std::int64_t(slot_cell_[s]);
    if (slot_key_[s] == 0)
      return -1;
  }
}

void
PointGrid::build(const std::vector<Eigen::Vector3f>& positions, const std::vector<std::int32_t>& ids, float cell_size)
{
  positions_.clear();
  ids_.clear();
  cell_key_.clear();
  cell_start_.clear();
  slot_key_.assign(1, 0);
  slot_cell_.assign(1, 0);
  slot_mask_ = 0;
  extent_ = Cell::Zero();
  efficient_ = true;
  const std::size_t n = positions.size();
  if (n == 0)
    return;
  Eigen::Vector3f lo = positions[0];
  Eigen::Vector3f hi = positions[0];
  for (const Eigen::Vector3f& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3f span = hi - lo;
  origin_ = lo;
  const float widest = std::max(span.maxCoeff(), std::numeric_limits<float>::min());
  cell_ = cell_size > 0.0f ? cell_size : chooseCellSize(positions, lo, span, target_occupancy);
  bool fits = true;
  if (!(widest / cell_ < float(kKeyLimit - 2))) { // also catches a NaN cell
    cell_ = widest / float(kKeyLimit - 2);
    fits = false;
  }
  extent_ = ((span / cell_).array().floor().cast<int>() + 1).min(int(kKeyLimit - 1));

  // Points sorted by cell key: cells in z-fastest lexicographic order, points within a
  // cell by input order.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Array3i c = cellOf(positions[i]).min(extent_ - 1).max(0);
    order[i] = {packKey(c), std::uint32_t(i)};
  }
  std::sort(order.begin(), order.end());
  positions_.resize(n);
  ids_.resize(n);
  std::vector<std::uint64_t>& cell_keys = cell_key_;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == 0 || order[j].first != order[j - 1].first) {
      cell_keys.push_back(order[j].first);
      cell_start_.push_back(std::uint32_t(j));
    }
    positions_[j] = positions[order[j].second];
    ids_[j] = ids[order[j].second];
  }
  cell_start_.push_back(std::uint32_t(n));

  std::size_t capacity = 2;
  while (capacity < 2 * cell_keys.size())
    capacity *= 2;
  slot_mask_ = capacity - 1;
  slot_key_.assign(capacity, 0);
  slot_cell_.assign(capacity, 0);
  for (std::size_t c = 0; c < cell_keys.size(); ++c) {
    const std::uint64_t key = cell_keys[c] + 1;
    std::uint64_t s = slotOf(key, slot_mask_);
    while (slot_key_[s] != 0)
      s = (s + 1) & slot_mask_;
    slot_key_[s] = key;
    slot_cell_[s] = std::uint32_t(c);
  }

  // The mean number of points a point shares its cell with: near the target on an
  // even sampling, far above it where the density varies by orders of magnitude.
  double shared = 0.0;
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) {
    const double count = double(cell_start_[c + 1] - cell_start_[c]);
    shared += count * count;
  }
  efficient_ = fits && shared / double(n) <= 8.0 * double(target_occupancy);
}

void
PointGrid::gather(const Cell& c, const Eigen::Vector3f& query, float limit, std::vector<GridNeighbour>& out) const
{
  const std::int64_t cell = findCell(c);
  if (cell < 0)
    return;
  const std::uint32_t end = cell_start_[std::size_t(cell) + 1];
  for (std::uint32_t j = cell_start_[std::size_t(cell)]; j < end; ++j) {
    const float d2 = squaredDistance(positions_[j], query);
    if (d2 <= limit)
      out.push_back({d2, ids_[j]});
  }
}

void
PointGrid::gatherRun(
    int x, int y, int z_lo, int z_hi, const Eigen::Vector3f& query, float limit, std::vector<GridNeighbour>& out) const
{
  const std::uint64_t first = packKey(Cell(x, y, z_lo));
  const std::uint64_t last = packKey(Cell(x, y, z_hi));
  auto it = std::lower_bound(cell_key_.begin(), cell_key_.end(), first);
  for (; it != cell_key_.end() && *it <= last; ++it) {
    const std::size_t cell = std::size_t(it - cell_key_.begin());
    const std::uint32_t end = cell_start_[cell + 1];
    for (std::uint32_t j = cell_start_[cell]; j < end; ++j) {
      const float d2 = squaredDistance(positions_[j], query);
      if (d2 <= limit)
        out.push_back({d2, ids_[j]});
    }
  }
}

PointGrid::QueryGroups
PointGrid::group(const std::vector<Eigen::Vector3f>& queries) const
{
  QueryGroups out;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  keyed.reserve(queries.size());
  for (std::size_t q = 0; q < queries.size(); ++q) {
    if (!queries[q].allFinite())
      continue;
    // Shifted by one so that the clamped cells just outside the grid get keys too.
    const Cell c = cellOf(queries[q]) + 1;
    keyed.emplace_back(packKey(c), std::uint32_t(q));
  }
  std::sort(keyed.begin(), keyed.end());
  out.order.reserve(keyed.size());
  for (std::size_t j = 0; j < keyed.size(); ++j) {
    if (j == 0 || keyed[j].first != keyed[j - 1].first) {
      out.start.push_back(std::uint32_t(j));
      out.cell.push_back(cellOf(queries[keyed[j].second]));
    }
    out.order.push_back(keyed[j].second);
  }
  out.start.push_back(std::uint32_t(keyed.size()));
  return out;
}

void
PointGrid::nearestInGroup(const QueryGroups& groups,
                          std::size_t g,
                          const std::vector<Eigen::Vector3f>& queries,
                          std::size_t k,
                          std::int32_t* ids,
                          std::uint32_t* counts,
                          Scratch& scratch,
                          float* squared_distances) const
{
  const std::size_t want = std::min(k, positions_.size());
  if (want == 0) {
    for (std::uint32_t j = groups.start[g]; j < groups.start[g + 1]; ++j) {
      std::fill(ids + std::size_t(groups.order[j]) * k, ids + std::size_t(groups.order[j] + 1) * k, -1);
      counts[groups.order[j]] = 0;
    }
    return;
  }
  const Cell centre = groups.cell[g];
  // The points of the 27 cells around the group's cell, once for all its queries.
  scratch.x.clear();
  scratch.y.clear();
  scratch.z.clear();
  scratch.ids.clear();
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) {
      const Cell lo = centre + Cell(dx, dy, -1);
      if ((lo < 0).head<2>().any() || (lo >= extent_).head<2>().any() || lo.z() + 2 < 0 || lo.z() >= extent_.z())
        continue;
      const std::uint64_t first = packKey(Cell(lo.x(), lo.y(), std::max(lo.z(), 0)));
      const std::uint64_t last = packKey(Cell(lo.x(), lo.y(), std::min(lo.z() + 2, extent_.z() - 1)));
      auto it = std::lower_bound(cell_key_.begin(), cell_key_.end(), first);
      for (; it != cell_key_.end() && *it <= last; ++it) {
        const std::size_t cell = std::size_t(it - cell_key_.begin());
        for (std::uint32_t j = cell_start_[cell]; j < cell_start_[cell + 1]; ++j) {
          scratch.x.push_back(positions_[j].x());
          scratch.y.push_back(positions_[j].y());
          scratch.z.push_back(positions_[j].z());
          scratch.ids.push_back(ids_[j]);
        }
      }
    }
  const std::size_t candidates = scratch.x.size();
  scratch.d2.resize(candidates);
  for (std::uint32_t j = groups.start[g]; j < groups.start[g + 1]; ++j) {
    const std::uint32_t q = groups.order[j];
    const Eigen::Vector3f& p = queries[q];
    // Every point outside the block is at least `free` away: the points strictly
    // closer than that, when there are k of them, hold the k nearest.
    const float free = clearance(p, centre, 1);
    const float bound = free * free;
    const float px = p.x(), py = p.y(), pz = p.z();
    float* d2 = scratch.d2.data();
    for (std::size_t c = 0; c < candidates; ++c) {
      const float ex = scratch.x[c] - px, ey = scratch.y[c] - py, ez = scratch.z[c] - pz;
      d2[c] = ex * ex + ey * ey + ez * ez; // as squaredDistance
    }
    // Branch-free compaction of the points inside the bound.
    std::vector<std::uint64_t>& keys = scratch.keys;
    keys.resize(candidates);
    std::size_t inside = 0;
    for (std::size_t c = 0; c < candidates; ++c) {
      keys[inside] = sortKey(d2[c], scratch.ids[c]);
      inside += d2[c] < bound ? 1 : 0;
    }
    keys.resize(inside);
    std::vector<GridNeighbour>& found = scratch.found;
    if (keys.size() >= want) {
      if (keys.size() > want) {
        std::nth_element(keys.begin(), keys.begin() + std::ptrdiff_t(want - 1), keys.end());
        keys.resize(want);
      }
      std::sort(keys.begin(), keys.end());
      found.resize(want);
      for (std::size_t m = 0; m < want; ++m)
        found[m] = fromKey(keys[m]);
    }
    else
      nearest(p, k, found);
    std::int32_t* row = ids + std::size_t(q) * k;
    for (std::size_t m = 0; m < k; ++m)
      row[m] = m < found.size() ? found[m].id : -1;
    if (squared_distances)
      for (std::size_t m = 0; m < found.size(); ++m)
        squared_distances[std::size_t(q) * k + m] = found[m].squared_distance;
    counts[q] = std::uint32_t(found.size());
  }
}

float
PointGrid::clearance(const Eigen::Vector3f& query, const Cell& centre, int ring) const
{
  const Eigen::Array3f lo = origin_.array() + (centre - ring).cast<float>() * cell_;
  const Eigen::Array3f hi = origin_.array() + (centre + ring + 1).cast<float>() * cell_;
  return std::max(0.0f, (query.array() - lo).min(hi - query.array()).minCoeff());
}

bool
PointGrid::nearestNear(const Eigen::Vector3f& query, std::size_t k, std::vector<GridNeighbour>& out, int max_ring) const
{
  out.clear();
  if (k == 0 || positions_.empty() || !query.allFinite())
    return true;
  k = std::min(k, positions_.size());
  const Cell centre = cellOf(query);
  // Rings past this one hold no cell of the grid.
  const int last = centre.max(extent_ - 1 - centre).maxCoeff();
  float limit = std::numeric_limits<float>::infinity();
  bool done = false;
  for (int r = 0; r <= last && r <= max_ring && !done; ++r) {
    for (int dz = -r; dz <= r; ++dz)
      for (int dy = -r; dy <= r; ++dy) {
        const bool face = std::abs(dz) == r || std::abs(dy) == r;
        const int step = face ? 1 : 2 * std::max(r, 1);
        for (int dx = -r; dx <= r; dx += step)
          gather(centre + Cell(dx, dy, dz), query, limit, out);
      }
    if (r == last)
      done = true; // every cell visited
    if (out.size() >= k) {
      std::nth_element(out.begin(), out.begin() + std::ptrdiff_t(k - 1), out.end(), closer);
      out.resize(k);
      limit = out[k - 1].squared_distance;
      const float free = clearance(query, centre, r);
      done = done || limit <= free * free;
    }
  }
  if (!done)
    return false;
  std::sort(out.begin(), out.end(), closer);
  return true;
}

bool
PointGrid::ringSearchFails(const Eigen::Vector3f& query, int ring, double at_least) const
{
  if (positions_.empty() || !query.allFinite() || ring < 0)
    return false;
  // nearestNear stops at ring r only when it has visited every cell or its k-th
  // nearest lies within the clearance of the rings searched.
  const Cell centre = cellOf(query);
  if (centre.max(extent_ - 1 - centre).maxCoeff() <= ring)
    return false;
  for (int r = 0; r <= ring; ++r)
    if (!(at_least > (1.0 + 1e-5) * double(clearance(query, centre, r)))) // float distances
      return false;
  return true;
}

std::size_t
PointGrid::nearest(const Eigen::Vector3f& query, std::size_t k, std::vector<GridNeighbour>& out) const
{
  nearestNear(query, k, out, std::numeric_limits<int>::max());
  return out.size();
}

std::size_t
PointGrid::within(const Eigen::Vector3f& query,
                  double radius,
                  std::vector<GridNeighbour>& out,
                  std::size_t max_count) const
{
  out.clear();
  if (positions_.empty() || !query.allFinite() || !(radius >= 0.0f))
    return 0;
  // Strictly inside the radius, as FLANN's radius searches count (gather keeps <=).
  const float squared = static_cast<float>(radius * radius);
  const float limit = std::nextafter(squared, 0.0f);
  const Eigen::Vector3f reach = Eigen::Vector3f::Constant(static_cast<float>(radius));
  const Cell lo = cellOf(query - reach).max(0);
  const Cell hi = cellOf(query + reach).min(extent_ - 1);
  if ((lo > hi).any())
    return 0;
  const double rows = double(hi.x() - lo.x() + 1) * double(hi.y() - lo.y() + 1);
  if (rows > double(cellCount())) {
    // A ball wider than the occupied cells: test every point.
    for (std::size_t j = 0; j < positions_.size(); ++j) {
      const float d2 = squaredDistance(positions_[j], query);
      if (d2 <= limit)
        out.push_back({d2, ids_[j]});
    }
  }
  else {
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        gatherRun(x, y, lo.z(), hi.z(), query, limit, out);
  }
  if (max_count > 0 && out.size() > max_count) {
    std::nth_element(out.begin(), out.begin() + std::ptrdiff_t(max_count - 1), out.end(), closer);
    out.resize(max_count);
  }
  std::sort(out.begin(), out.end(), closer);
  return out.size();
}

} // namespace crass
