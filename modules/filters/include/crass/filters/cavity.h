#pragma once

#include <pcl/PointIndices.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace crass {

/// What a loop of boundary points is, as `LoopExtraction` classifies it.
enum class CavityKind {
  Hole,         ///< a closed rim around a void inside the surface: filled
  SamplingGap,  ///< a hole only a few local spacings wide (e.g. a large mesh triangle)
  OuterRim,     ///< the void lies outside the loop (the edge of a partial scan), or the
                ///< rim's normals face away all round an axis (the open end of a tube)
  Opening,      ///< closed, void inside, but the surface curls inward (a mouth, a tube)
  OpenFragment, ///< the rim does not close (an open scan edge, a piece of a rim)
};

/// Stable lower-case name of a kind, as written in reports ("hole", "outer_rim", ...).
const char*
toString(CavityKind kind);

/// One cavity found by `CavityExtraction` or `LoopExtraction`: its ordered boundary polyline and the
/// boundary points used to fit its patch.
struct Cavity {
  /// Sequential id, in the order the cavities were extracted (deterministic).
  int id = 0;
  /// The polyline of the paper's growth (Sec. 3.6), in order along the rim.
  pcl::Indices polyline;
  /// The polyline plus the strip points absorbed into it: the boundary set Q of the
  /// fit (paper eq. 3.13).
  pcl::Indices boundary;
  /// True when the polyline's ends met, i.e. the rim is a loop.
  bool closed = false;
  /// What the loop is (the paper's extraction only tells Hole from OpenFragment).
  CavityKind kind = CavityKind::Hole;
  /// Why it was classified so, for the report (empty for a plain hole).
  std::string reason;
  /// True when `polyline` is an ordered outline that may clip the patch (a closed rim
  /// walk); otherwise the patch is clipped to the convex hull of the boundary.
  bool ordered_outline = false;
};

/// Each cavity's boundary set as `pcl::PointIndices` (the form PCL's cluster
/// extractions return), in the same order.
std::vector<pcl::PointIndices>
toPointIndices(const std::vector<Cavity>& cavities);

/// What happened to a cavity in `CavityFilling`.
enum class CavityStatus {
  Filled,         ///< a patch was fitted and sampled
  Open,           ///< the boundary polyline is not closed
  OuterRim,       ///< the outer edge of a partial scan (void outside) or a tube's open end
  Opening,        ///< an opening where the surface curls inward (filled only on request)
  TooLarge,       ///< diameter above max_cavity_diameter (e.g. the rim of a partial scan)
  NotHeightField, ///< boundary normals too far from the cavity plane's normal
  Covered,        ///< the outline's interior is already sampled: not a hole
  TooFewPoints,   ///< fewer fitting points than control points
  FitFailed,      ///< the least-squares system was rank deficient
  NoSamples,      ///< no patch sample fell inside the outline
  Skipped,        ///< skipped on request (per-cavity override)
  NotAssessed,    ///< not (yet) looked at: a report row's state before CavityFilling decides
};

/// Every status, in the enum's order (for parsing the names back).
inline constexpr CavityStatus kCavityStatuses[] = {
    CavityStatus::Filled,    CavityStatus::Open,           CavityStatus::OuterRim, CavityStatus::Opening,
    CavityStatus::TooLarge,  CavityStatus::NotHeightField, CavityStatus::Covered,  CavityStatus::TooFewPoints,
    CavityStatus::FitFailed, CavityStatus::NoSamples,      CavityStatus::Skipped,  CavityStatus::NotAssessed};

/// Stable lower-case name of a status, as written in reports ("filled", "open", ...).
const char*
toString(CavityStatus status);

/// One row of `CavityFilling::getReport()`.
struct CavityReport {
  int id = 0;
  std::size_t boundary_points = 0;
  bool closed = false;
  CavityKind kind = CavityKind::Hole;
  /// Why the loop is of its kind (empty for a plain hole).
  std::string kind_reason;
  /// Largest distance between two boundary points, cloud units.
  double diameter = 0.0;
  /// Centroid of the boundary points (the origin of the cavity frame).
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int degree_u = 0;
  int degree_v = 0;
  /// RMS distance of the fitting points (boundary and surrounding) to the patch, in AMD.
  double rms_residual_amd = 0.0;
  /// True when the degree was chosen per cavity (cross-validation); then the RMS
  /// distance of held-out fitting points to the patch fitted without them, in AMD.
  bool degree_chosen = false;
  double held_out_residual_amd = 0.0;
  /// Band fit: the smoothing length chosen, in local spacings; the measured points
  /// the patch was fitted to, and how many of them the robust weights discounted.
  double smoothing = 0.0;
  std::size_t fit_points = 0;
  std::size_t downweighted_points = 0;
  /// Median angle between the patch's normal and the rim points' normals at the rim,
  /// degrees (NaN without normals or without a patch).
  double rim_normal_jump_deg = std::numeric_limits<double>::quiet_NaN();
  std::size_t points_added = 0;
  CavityStatus status = CavityStatus::NotAssessed;
  /// Human-readable reason for a skipped cavity; for a filled one, a note on the fit
  /// when it had to fall back (a singular degree), else empty.
  std::string detail;
};

} // namespace crass
