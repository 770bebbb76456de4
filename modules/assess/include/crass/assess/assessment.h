#pragma once

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/assessment_mesh.h>
#include <crass/core/bezier_patch.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace crass {

/// min, max, mean, median and 95th percentile of a set of values (NaN when the set is
/// empty).
struct Statistics {
  std::size_t count = 0;
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  double mean = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();
  double p95 = std::numeric_limits<double>::quiet_NaN();
};

/// The statistics of `values` (infinite values count in min/max/median/p95, and make
/// the mean infinite). For an even count the median is the mean of the middle two; the
/// 95th percentile interpolates linearly between the sorted values at rank 0.95 (n - 1).
Statistics
summarize(std::vector<double> values);

/// A known true surface, for the shape error of synthetic scans.
struct AnalyticSurface {
  enum class Kind { None, Sphere, Plane, Cylinder };
  Kind kind = Kind::None;
  /// Sphere: centre and radius. Cylinder: a point on the axis, the unit axis and the
  /// radius.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Plane: points x with normal . x = offset.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;

  /// Signed distance of `p` (positive outside the sphere or cylinder, or on the
  /// plane's normal side): |‖p − c‖ − R| for the sphere, the same of the distance to
  /// the axis for the cylinder, exact.
  double
  signedDistance(const Eigen::Vector3d& p) const;
  /// The unit outward normal of the surface nearest `p` (the plane's normal; radial
  /// for sphere and cylinder).
  Eigen::Vector3d
  normalAt(const Eigen::Vector3d& p) const;
  /// "sphere r=100 at (0, 0, 0)" and the like; "" for None.
  std::string
  describe() const;
};

/// Parses an analytic surface (cloud units):
///   sphere:R, sphere:R@x,y,z or sphere:x,y,z,R            centre (default origin)
///   cylinder:R, cylinder:R@x,y,z, cylinder:R@x,y,z,ax,ay,az or cylinder:x,y,z,ax,ay,az,R
///                                                         a point on the axis (default
///                                                         origin), the axis (default z)
///   plane:z=H or plane:nx,ny,nz,d                         normal . x = d
/// Throws std::invalid_argument naming the spec otherwise.
AnalyticSurface
parseAnalyticSurface(const std::string& spec);

/// A triangle mesh of the true surface, for the shape error of scans with faces.
/// Pointers are not owned.
struct SurfaceMesh {
  const pcl::PointCloud<pcl::PointNormal>* vertices = nullptr;
  const std::vector<MeshTriangle>* triangles = nullptr;
};

/// What assessFill measures with; lengths in AMD of the cut cloud.
struct AssessmentParameters {
  /// The AMD in cloud units; 0 estimates it from the cut cloud (crass::estimateAmd,
  /// 5000 points, seed 5489, like `crass fill`).
  double amd = 0.0;
  /// The true surface, when known (else AssessmentInput::surface, a mesh, when given);
  /// else the shape error uses the PCA plane of the `plane_neighbours` nearest removed
  /// originals (for spill, the nearest originals of the complete scan, cut + truth).
  AnalyticSurface analytic;
  int plane_neighbours = 10;
  /// A removed original is covered when a new point lies within this distance.
  double coverage_radius = 1.0;
  /// A new point farther than this from every removed original is spill.
  double spill_radius = 2.0;
  /// Radius of the local density ratio around each removed original.
  double density_radius = 2.0;
  /// An original that moved by more than this counts as changed.
  double moved_tolerance = 1e-6;
  /// A new point farther than this from the true surface (its shape error) is off the
  /// surface: a bulge, a dent or a bridge.
  double off_surface_distance = 1.0;
  /// A new point farther than this from every original of the complete scan (cut +
  /// truth), displaced more along the local tangent plane than along its normal, lies
  /// past an open rim (see NewPointError::past_rim).
  double rim_distance = 2.0;
  /// The kept rim of a cavity: the points of the cut cloud within this distance of one
  /// of its removed originals. A new point within `normal_jump_band` of a rim point
  /// meets the rim: its normal jump is the angle between its normal and that rim
  /// point's (NewPointError::normal_jump).
  double rim_band = 2.0;
  double normal_jump_band = 2.0;
  /// Threads (0: every core); the result does not depend on it.
  unsigned threads = 0;
};

/// One new point of the filled cloud.
struct NewPointError {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Index into Assessment::cavities of the cavity of the nearest removed original.
  int cavity = -1;
  /// Farther than spill_radius from every removed original.
  bool spill = false;
  /// Distance to the nearest removed original (AMD).
  double nearest_removed = 0.0;
  /// The paper's relative error (Sec. 4.1): distance to the original point found in
  /// this point's tangent frame with the sqrt(5) xy privilege, in AMD.
  double paper_error = 0.0;
  /// Distance to the true surface (AMD); `shape_signed` is positive outside.
  double shape_error = 0.0;
  double shape_signed = 0.0;
  /// shape_error > off_surface_distance.
  bool off_surface = false;
  /// Within normal_jump_band of a kept rim point: the unoriented angle (degrees, 0 to
  /// 90) between this point's normal and the nearest rim point's (its file normal, or
  /// the fill's estimate, else the PCA normal of its 10 nearest originals). NaN when
  /// the point is not near the rim or has no normal.
  double normal_jump = std::numeric_limits<double>::quiet_NaN();
  /// Distance to the nearest original of the complete scan, cut + truth (AMD).
  double nearest_original = 0.0;
  /// Outside the scan's footprint: nearest_original > rim_distance, and the offset to
  /// that original lies more in the tangent plane of the complete scan's nearest
  /// originals (their PCA plane) than along its normal. Such a point extends the
  /// surface sideways where nothing was scanned (over the open rim of a partial scan,
  /// or over a real hole, which the truth does not cover), rather than bulging off it.
  bool past_rim = false;
  /// Coordinates in the cavity's frame (x, y in its tangent plane; AMD-free, cloud
  /// units), as the paper's error maps show them.
  Eigen::Vector2d local = Eigen::Vector2d::Zero();
  /// Coordinates on the unrolled cloud (cylinder around the cloud's main axis, or its
  /// best plane for a flat cloud), for the overall map (cloud units).
  Eigen::Vector2d global = Eigen::Vector2d::Zero();
};

/// The measures over one cavity, or over all of them.
struct CavityAssessment {
  /// The cavity id (-1 for the overall row).
  int id = -1;
  std::string shape;
  /// Its frame: origin at the centre, z along the normal.
  LocalFrame frame;
  /// Removed originals (the truth) and new points assigned to it.
  std::size_t removed = 0;
  std::size_t new_points = 0;

  /// Share of removed originals with a new point within coverage_radius; `gap` is each
  /// removed original's distance to its nearest new point (AMD; infinite with none).
  double coverage = 0.0;
  std::size_t covered = 0;
  Statistics gap;

  /// New points within spill_radius per removed original; `local_density` is, around
  /// each removed original, new points over removed originals within density_radius.
  double density_ratio = 0.0;
  Statistics local_density;
  /// The fill's sampling density against the scan's: new points within spill_radius
  /// per *covered* removed original (the removed originals are the scan's own sampling
  /// of the hole, and the covered ones the part of it the fill reached). 1.0 for a fill
  /// at the scan's own sampling whatever its coverage; above 1 for a denser fill or
  /// points piled up at the seam. 0 when nothing is covered.
  double sampling_density = 0.0;

  /// Kept rim points (within rim_band of a removed original), and the normal jump of
  /// the new points that meet them (degrees; see NewPointError::normal_jump).
  std::size_t rim_points = 0;
  Statistics normal_jump;

  /// New points farther than spill_radius from every removed original (assigned to the
  /// cavity of the nearest one) and their share of the new points; `spill_distance`
  /// is every new point's distance to the nearest removed original (AMD).
  std::size_t spill = 0;
  double spill_share = 0.0;
  Statistics spill_distance;

  /// Points of the cut cloud missing from, or moved in, the filled cloud (assigned to
  /// the cavity of the nearest removed original); `displacement` is over the moved ones
  /// (AMD).
  std::size_t originals_changed = 0;
  std::size_t originals_moved = 0;
  std::size_t originals_missing = 0;
  Statistics displacement;

  /// New points off the true surface (NewPointError::off_surface) and their share of
  /// the new points (spill included); new points past an open rim.
  std::size_t off_surface = 0;
  double off_surface_share = 0.0;
  std::size_t past_rim = 0;

  /// Over the new points (AMD), spill included.
  Statistics paper_error;
  Statistics shape_error;
  /// Mean signed shape error (AMD): negative when the fill lies inside the surface.
  double shape_bias = 0.0;
};

/// The whole assessment of one fill.
struct Assessment {
  double amd = 0.0;
  std::size_t cut_points = 0;
  std::size_t filled_points = 0;
  std::size_t truth_points = 0;
  /// "analytic sphere r=100 at (0, 0, 0)" or "pca plane of the 10 nearest removed originals".
  std::string shape_reference;
  /// How the new points were told from the originals: "cavity labels" or "order".
  std::string new_points_from;
  CavityAssessment overall;
  std::vector<CavityAssessment> cavities;
  std::vector<NewPointError> points;
  /// The median over the cavities with new points of each one's mean shape error
  /// (AMD), and how many such cavities there are; the median over the cavities with a
  /// normal jump of each one's median jump (degrees). NaN when there is none.
  double shape_error_cavity_median = std::numeric_limits<double>::quiet_NaN();
  std::size_t shape_cavities = 0;
  double normal_jump_cavity_median = std::numeric_limits<double>::quiet_NaN();
};

/// The clouds assessFill compares. Pointers are not owned.
struct AssessmentInput {
  /// The cloud with the cavities cut out (the fill's input).
  const pcl::PointCloud<pcl::PointNormal>* cut = nullptr;
  /// The fill's output: the cut points in order, then the new points.
  const pcl::PointCloud<pcl::PointNormal>* filled = nullptr;
  /// Its per-point `cavity` labels (-1 for originals), when the file had them; else
  /// the new points are those beyond the cut's count.
  const std::vector<int>* filled_labels = nullptr;
  /// The removed originals and the id of the cavity of each.
  const pcl::PointCloud<pcl::PointNormal>* truth = nullptr;
  const std::vector<int>* truth_cavity = nullptr;
  /// The cavity list, when known (frames, shapes, and cavities that lost no point);
  /// else the cavities are the groups of `truth_cavity`.
  const std::vector<ArtificialCavity>* cavities = nullptr;
  /// The complete scan's mesh, when it has one: the true surface of the shape error
  /// (point-to-triangle distance, crass::pointTriangleDistance) unless
  /// AssessmentParameters::analytic is set.
  SurfaceMesh surface;
};

/// Measures a fill against the truth of its artificial cavities (paper Sec. 4.1, and
/// the shape error, coverage, density, spill and changed originals of DESIGN.md,
/// "Assessment"). Throws std::invalid_argument when an input is missing or the
/// labels' sizes do not match their clouds, std::runtime_error when no AMD can be had.
///
/// \code
/// crass::AssessmentInput in{&cut, &filled, &labels, &truth, &truth_ids, nullptr};
/// crass::AssessmentParameters p;
/// p.analytic = crass::parseAnalyticSurface("sphere:100");
/// crass::Assessment a = crass::assessFill(in, p);
/// std::printf("mean paper error %.3f AMD, coverage %.1f %%\n", a.overall.paper_error.mean,
///             100.0 * a.overall.coverage);
/// \endcode
Assessment
assessFill(const AssessmentInput& input, const AssessmentParameters& parameters = AssessmentParameters());

/// The paper's Table 2 for `a`: one row per cavity and an overall row, with points,
/// coverage, density ratio, spill, off-surface share, points past open rims and the
/// min / max / mean / median of both errors.
std::string
formatAssessmentTable(const Assessment& a);

} // namespace crass
