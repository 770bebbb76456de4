#pragma once

// Synthetic clouds with known answers, shared by the filter tests.

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/synthetic.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdio>
#include <string>
#include <unistd.h>
#include <vector>

namespace crass::test {

/// A circular hole of the hexagonal test plane.
struct Hole {
  Eigen::Vector2d centre;
  double radius;
};

/// The points of `cloud` outside every hole (by their x, y).
inline pcl::PointCloud<pcl::PointNormal>::Ptr
withoutHoles(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::vector<Hole>& holes)
{
  auto out = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  for (const auto& p : cloud) {
    bool inside = false;
    for (const Hole& h : holes)
      inside = inside || (Eigen::Vector2d(p.x, p.y) - h.centre).norm() < h.radius;
    if (!inside)
      out->push_back(p);
  }
  return out;
}

/// A hexagonal grid (spacing 1, so AMD 1) of width x height with circular holes.
inline pcl::PointCloud<pcl::PointNormal>::Ptr
planeWithHoles(double width, double height, const std::vector<Hole>& holes)
{
  return withoutHoles(makeHexPlane(width, height, 1.0), holes);
}

/// Distance of a plane point to the nearest hole rim (positive outside the holes).
inline double
rimDistance(const pcl::PointNormal& p, const std::vector<Hole>& holes)
{
  double best = 1e300;
  for (const Hole& h : holes)
    best = std::min(best, (Eigen::Vector2d(p.x, p.y) - h.centre).norm() - h.radius);
  return best;
}

/// Runs `body` with stderr redirected and returns what it printed (PCL's console
/// messages go to stderr).
template <typename F>
std::string
captureStderr(F&& body)
{
  std::fflush(stderr);
  char path[] = "/tmp/crass_test_stderr_XXXXXX";
  const int fd = mkstemp(path);
  const int saved = dup(2);
  dup2(fd, 2);
  body();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::string text;
  if (FILE* f = std::fopen(path, "r")) {
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
      text.append(buffer, n);
    std::fclose(f);
  }
  close(fd);
  std::remove(path);
  return text;
}

} // namespace crass::test
