#pragma once

// Clouds shared by the assessment tests: a sphere with disc cavities and fills of them
// whose answer is known.

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/assessment.h>
#include <crass/assess/synthetic.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Geometry>

#include <cmath>

namespace crass::test {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

/// A sphere of radius 100 with three disc cavities of radius 8 spacings, cut.
struct CutSphere {
  double radius = 100.0;
  std::size_t points = 60000;
  Cloud complete;
  ArtificialCut cut;
  double spacing = 0.0;
};

inline CutSphere
cutSphere()
{
  CutSphere s;
  s.complete = makeSphere(s.points, s.radius);
  s.spacing = std::sqrt(4.0 * EIGEN_PI * s.radius * s.radius / (double(s.points) * std::sqrt(3.0) / 2.0));
  std::vector<ArtificialCavity> cavities;
  const Eigen::Vector3d at[3] = {{0, 0, 100}, {100, 0, 0}, {0, -70, -70}};
  for (int k = 0; k < 3; ++k) {
    ArtificialCavity c = cavityAt(s.complete, at[k], CavityShape::Disc, 8.0 * s.spacing, 0.0, 1);
    c.id = k;
    cavities.push_back(c);
  }
  s.cut = cutArtificialCavities(s.complete, cavities);
  return s;
}

/// The same sphere sampled afresh (the lattice turned), restricted to the points within
/// 1 spacing of a removed original: the true surface, at other positions.
inline Cloud
oracleFill(const CutSphere& s)
{
  Cloud turned = makeSphere(s.points, s.radius);
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(s.cut.removed.makeShared());
  Cloud out;
  pcl::Indices nn;
  std::vector<float> d2;
  for (pcl::PointNormal p : turned) {
    p.getVector3fMap() = (r * p.getVector3fMap().cast<double>()).cast<float>();
    p.getNormalVector3fMap() = (r * p.getNormalVector3fMap().cast<double>()).cast<float>();
    if (tree.nearestKSearch(p, 1, nn, d2) > 0 && std::sqrt(double(d2[0])) <= s.spacing)
      out.push_back(p);
  }
  return out;
}

/// The cut followed by `extra`, as a fill's output.
inline Cloud
filledWith(const CutSphere& s, const Cloud& extra)
{
  Cloud out = s.cut.kept;
  out += extra;
  return out;
}

/// `filled` (the cut's points, then the new ones) assessed against `cut`'s truth, and
/// against `mesh` as the true surface when it has triangles.
inline Assessment
assessCut(const ArtificialCut& cut,
          const Cloud& filled,
          const AssessmentParameters& p = AssessmentParameters(),
          const SurfaceMesh& mesh = SurfaceMesh())
{
  AssessmentInput in;
  in.cut = &cut.kept;
  in.filled = &filled;
  in.truth = &cut.removed;
  in.truth_cavity = &cut.removed_cavity;
  in.cavities = &cut.cavities;
  in.surface = mesh;
  return assessFill(in, p);
}

inline Assessment
assess(const CutSphere& s, const Cloud& filled, const AssessmentParameters& p = AssessmentParameters())
{
  return assessCut(s.cut, filled, p);
}

} // namespace crass::test
