#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace crass {

/// A disc-shaped artificial cavity (paper Sec. 4.1): the points within `radius` of
/// `centre` on the sheet that faces `normal`.
struct DiscCavity {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double radius = 0.0;
};

/// The result of cutting cavities out of a cloud.
struct CutResult {
  pcl::PointCloud<pcl::PointNormal> kept;
  pcl::PointCloud<pcl::PointNormal> removed;
  /// Cavity index (into the cavity list) of each removed point.
  std::vector<int> removed_cavity;
};

/// Removes from `cloud` the points of every cavity: within the cavity radius of its
/// centre and with a normal less than 90 degrees from the cavity normal (so a cut never
/// goes through to the far side of a thin shell). Kept points stay in input order.
CutResult
cutCavities(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::vector<DiscCavity>& cavities);

/// `count` non-overlapping disc cavities centred on random points of `cloud`, radii
/// uniform in [min_radius, max_radius], with at least `gap` between the rims of any two.
/// Fewer are returned when no room is left after many tries. Deterministic for a seed.
std::vector<DiscCavity>
randomDiscCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                   std::size_t count,
                   double min_radius,
                   double max_radius,
                   double gap,
                   std::uint64_t seed);

/// The outline of an artificial cavity in its tangent plane.
enum class CavityShape { Disc, Ellipse, Blob };

/// "disc", "ellipse", "blob".
const char*
toString(CavityShape shape);
/// The shape named `name`; throws std::invalid_argument for any other name.
CavityShape
cavityShapeFromString(const std::string& name);

/// An artificial cavity (paper Sec. 4.1) as `crass cut` makes it: an outline in the
/// tangent plane at `centre` (x axis `axis`, z axis `normal`), of which the cut removes
/// the sheet of points connected to the centre and facing `normal`.
struct ArtificialCavity {
  int id = 0;
  CavityShape shape = CavityShape::Disc;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// Unit normal of the surface at the centre.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Unit direction of the first radius, orthogonal to `normal`.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  /// Disc: the radius; ellipse: the semi-axis along `axis`; blob: the mean radius
  /// (cloud units).
  double radius = 0.0;
  /// Ellipse: the other semi-axis; disc and blob: equal to `radius`.
  double radius2 = 0.0;
  /// Blob: the relative amplitude and the phase (radians) of the harmonics 2, 3, 4 of
  /// its radius, r(theta) = radius (1 + sum a_k cos(k theta + phi_k)).
  std::vector<double> harmonics;
  std::vector<double> phases;
  /// Points the cut removed (set by cutArtificialCavities).
  std::size_t points = 0;

  /// The largest distance of the outline from the centre.
  double
  reach() const;
  /// True when the local tangent-plane offset (x along `axis`) lies inside the outline.
  bool
  contains(double x, double y) const;
};

/// How cutArtificialCavities follows the surface.
struct CavityCutParameters {
  /// Points closer than this are neighbours on the sheet (cloud units; 0: 1.5 x the
  /// cloud's AMD). A second sheet farther than this is never reached.
  double link_distance = 0.0;
  /// Smallest cosine between the normals of two neighbours that links them, and
  /// between a point's normal and the cavity normal (0.5 and 0: 60 and 90 degrees).
  double neighbour_agreement = 0.5;
  double centre_agreement = 0.0;
};

/// What cutArtificialCavities returns.
struct ArtificialCut {
  /// The cloud without the cavities, in input order.
  pcl::PointCloud<pcl::PointNormal> kept;
  /// The removed points, in input order.
  pcl::PointCloud<pcl::PointNormal> removed;
  /// The `id` of the cavity of each removed point.
  std::vector<int> removed_cavity;
  /// For every input point: the `id` of the cavity that removed it, or -1 when kept.
  std::vector<int> point_cavity;
  /// The cavities, with `points` set and `centre` moved onto the nearest cloud point.
  std::vector<ArtificialCavity> cavities;
};

/// Cuts each cavity by growing from the cloud point nearest its centre over the
/// neighbour graph (links shorter than `link_distance` between points whose normals
/// agree), through points inside the outline whose normal faces the cavity normal. So
/// only the sheet facing the centre is removed, never the far side of a thin shell,
/// and a point belongs to one cavity at most (the first that reaches it).
ArtificialCut
cutArtificialCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                      const std::vector<ArtificialCavity>& cavities,
                      const CavityCutParameters& parameters = CavityCutParameters());

/// What randomArtificialCavities chooses from.
struct RandomCavityOptions {
  std::size_t count = 1;
  /// Range of the mean radius (cloud units).
  double min_radius = 1.0;
  double max_radius = 1.0;
  /// Least distance between the outlines of two cavities (cloud units).
  double gap = 0.0;
  /// Shapes drawn from, in turn.
  std::vector<CavityShape> shapes{CavityShape::Disc, CavityShape::Ellipse, CavityShape::Blob};
  std::uint64_t seed = 1;
};

/// `count` non-overlapping cavities centred on random points of `cloud`: discs,
/// ellipses (axis ratio 0.5-0.9, random orientation) and blobs (three random
/// harmonics, at most 0.3 in total), ids 0, 1, ... Fewer are returned when no room is
/// left after many tries. Deterministic for a seed.
std::vector<ArtificialCavity>
randomArtificialCavities(const pcl::PointCloud<pcl::PointNormal>& cloud, const RandomCavityOptions& options);

/// A cavity of `shape` at the cloud point nearest `at`, its normal and axis taken from
/// that point (the axis is the world x, or y, projected onto the tangent plane). For an
/// ellipse `radius2` is the second semi-axis; a blob draws its harmonics from `seed`.
ArtificialCavity
cavityAt(const pcl::PointCloud<pcl::PointNormal>& cloud,
         const Eigen::Vector3d& at,
         CavityShape shape,
         double radius,
         double radius2,
         std::uint64_t seed);

} // namespace crass
