#pragma once

#include <crass/core/bezier_patch.h>
#include <crass/core/cylinder_chart.h>
#include <crass/core/dome_chart.h>
#include <crass/core/length.h>
#include <crass/core/patch_sampling.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/boundary_selection.h>
#include <crass/filters/cavity.h>
#include <crass/filters/cavity_extraction.h>
#include <crass/filters/filter_settings.h>
#include <crass/filters/loop_extraction.h>
#include <crass/filters/rim_maps.h>
#include <crass/filters/robust_boundary_selection.h>

#include <pcl/filters/filter.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <functional>
#include <optional>
#include <vector>

namespace crass {

namespace detail {
struct CavityGeometry;
} // namespace detail

/// Parameters of one cavity's patch (paper Sec. 3.7, Table 6). They can differ per
/// cavity (`CavityFilling::setPatchOverride`).
struct PatchParameters {
  /// N: Bezier degree in u, 1-6, or 0 (the default): chosen per cavity, N = M, by
  /// cross-validation on the rim (the band fit chooses among 1..max_auto_degree and
  /// the smoothing; the paper fit uses `chooseDegreeByCrossValidation`). The paper
  /// leaves it to the user (2 or 3).
  int degree_u = 0;
  /// M: Bezier degree in v, 1-6, or 0 with degree_u = 0.
  int degree_v = 0;
  /// The highest degree the per-cavity choice tries (1-6). Default 6.
  int max_auto_degree = 6;
  /// mu_b: weight of the boundary points in the fit. Default 1.5.
  double boundary_weight = 1.5;
  /// mu_r: weight of the surrounding points in the fit (paper fit). Default 1.0.
  double surrounding_weight = 1.0;
  /// Enlargement of the boundary's bounding rectangle that becomes [0,1]^2 in (u,v)
  /// (fraction of each side; paper fit). Default 0.1 (the paper's 10 %).
  double uv_margin = 0.1;
  /// Paper fit: spacing of the patch samples in the cavity plane. Default 1 AMD.
  Length sampling_step = Length::amd(1.0);
  /// Band fit: width of the band of measured points round the rim that the patch is
  /// fitted to (at least 3 local spacings). Default 4 AMD.
  Length rim_band = Length::amd(4.0);
  /// Band fit: spacing of the patch samples in local spacings h of the rim, so the
  /// fill has the density of the scan round it. Default 1.
  double sampling_spacing = 1.0;
  /// Band fit: weight of the band points' normals (slopes) against their positions,
  /// in units of h^2 (0: positions only). Makes the patch meet the rim with the
  /// scan's normal. Default 1.
  double normal_weight = 1.0;
  /// Band fit: rounds of Huber reweighting (0: plain least squares). Default 4.
  int robust_iterations = 4;
  /// Leave this cavity unfilled (reported as skipped).
  bool skip = false;
};

/// How a cavity's patch is fitted.
enum class FitMethod {
  /// A height-field Bezier patch over the cavity plane fitted to the band of measured
  /// points round the rim (positions and normals), penalised by bending energy,
  /// Huber-reweighted, degree and smoothing chosen per cavity by cross-validation
  /// (`fitHeightField`). The default.
  Band,
  /// The paper's fit (Sec. 3.7): boundary points and the surrounding points found on
  /// the enlarged bounding rectangle with the z privilege, plain least squares.
  Paper,
};

/// "band" or "paper".
const char*
toString(FitMethod method);

/// How boundary points are found and grouped into cavities.
enum class BoundaryMethod {
  /// `RobustBoundarySelection` + `LoopExtraction`: k nearest neighbours in the
  /// tangent plane, lengths in local spacing, hysteresis, loops as classified
  /// components. The default: it works on irregular, adaptive, anisotropic and noisy
  /// samplings.
  Robust,
  /// The paper's tests and polyline growth (`BoundarySelection` +
  /// `CavityExtraction`), for reproducing its tables on near-uniform samplings.
  Paper,
};

/// "robust" or "paper".
const char*
toString(BoundaryMethod method);

/// Parameters of `CavityFilling`: the stages it runs and the gate that decides
/// which cavities are filled.
struct CavityFillingParameters {
  BoundaryMethod method = BoundaryMethod::Robust;
  FitMethod fit = FitMethod::Band;
  /// The paper method's selection and extraction.
  BoundarySelectionParameters boundary;
  CavityExtractionParameters extraction;
  /// The robust method's selection and loops.
  RobustBoundaryParameters robust;
  LoopExtractionParameters loops;
  PatchParameters patch;
  /// Fill loops classified as openings (the surface curls inward: a mouth) too.
  /// Default false: they are reported, not filled. Robust method only.
  bool fill_openings = false;
  /// Robust method: patch samples on measured surface are dropped, so patches do not
  /// spill over the rim: those within two local spacings of a measured point with
  /// measured points all around them, and those closer than this many spacings to a
  /// measured point whatever is around. Default 0.5.
  double min_sample_clearance = 0.5;
  /// Robust method: a cavity whose patch misses its own fitting points by more than
  /// this (RMS for the paper fit, the robust scale of the residuals for the band fit)
  /// is not filled (fit_failed): the rim is no height field the patch can follow (a
  /// cavity over a shoulder, say), and its points would leave the surface. Default
  /// 1.5 AMD.
  Length max_fit_residual = Length::amd(1.5);
  /// Cavities whose boundary is wider than this are not filled (the outer rim of a
  /// 2.5D scan is one). Default 150 AMD.
  Length max_cavity_diameter = Length::amd(150.0);
  /// Height-field gate: at least 90 % of the boundary normals must lie within this
  /// angle of the cavity plane's normal (only for point types with normals). Radians;
  /// default 80 degrees.
  double max_boundary_normal_angle = 80.0 / 180.0 * EIGEN_PI;
  /// Band fit gate: a cavity is not filled when the median angle between its rim
  /// normals and the cavity plane's normal exceeds this: the surface curves away
  /// across it (a cavity round a neck or a limb, the base of a bust, a tube's end), and
  /// a height field over one plane would leave it. Radians; default 30 degrees (a
  /// hole of radius r in a sphere of radius R has asin(r / R): 17 degrees for a
  /// 30 mm hole in a 100 mm torso curve).
  double max_rim_tilt = 30.0 / 180.0 * EIGEN_PI;
  /// Band fit, where the rim normals turn more than max_rim_tilt and the band wraps
  /// round no cylinder (a fold, a crease, a cavity across a bend): the patch is still a
  /// height field over the plane the rim normals turn least from, when 90 % of them
  /// lie within this angle of its normal (the narrowest cone round them); else, on a
  /// dome or in a bowl (the top of a shoulder), over the directions from the point
  /// the band's normal lines meet nearest, when 90 % of the rim normals lie within this
  /// angle of those directions. Default 45 degrees (slopes up to 1 at the rim; a steep
  /// plane at 50-57 degrees filled the 56-103 AMD cavities where neck and shoulder
  /// meet off the body); 0 refuses such cavities.
  double max_height_field_tilt = 45.0 / 180.0 * EIGEN_PI;
  /// Band fit, a cavity at most `small_cavity_diameter` across that neither a
  /// cylinder, a steep plane within max_height_field_tilt nor a dome serves (a rim
  /// round a ridge, a fold or a saddle of a detailed scan: an ear, an eyelid, a
  /// bunny's haunch): still a height field over the narrowest cone's plane when 90 %
  /// of its rim normals lie within `max_small_cavity_tilt` of the axis. A steep slope
  /// carries the patch only as far as the cavity is wide; on the wide ones (the dome
  /// closing a neck, 57 AMD; a decimated bust's flat base, 88 AMD) a steep plane left
  /// the surface. Defaults 40 AMD and 65 degrees; a diameter of 0 or a tilt of 0 turns
  /// it off.
  Length small_cavity_diameter = Length::amd(40.0);
  double max_small_cavity_tilt = 65.0 / 180.0 * EIGEN_PI;
  /// Emptiness gate: at least this fraction of the patch samples must lie in a gap of
  /// the scan (no input point within 1 AMD, nor within the nearest point's own
  /// nearest-neighbour distance, so sparsely sampled regions are no gaps), or the
  /// outline encloses measured surface (the rim of a partial scan, two rims merged, a
  /// sparse patch of a mesh) and is not filled. Default 0.1.
  double min_empty_fraction = 0.1;
};

/// Fills the cavities of a point cloud with Bezier patches (the CRASS method).
///
/// Unless given cavities (`setCavities`) or boundary points (`setBoundaryIndices`),
/// it finds them itself on the queried points (`*indices_`, all by default): by
/// default with `RobustBoundarySelection` and `LoopExtraction` (only loops of kind
/// hole or sampling gap are filled), with `method = Paper` by the paper's
/// `BoundarySelection` and `CavityExtraction`.
/// For each cavity that passes the gate (closed, diameter at most
/// max_cavity_diameter, height field over its plane, interior empty) it
/// builds the cavity frame (PCA plane of the boundary, origin at its centroid, z along
/// the boundary normals), picks the surrounding points on the enlarged bounding
/// rectangle with the paper's z privilege, fits the patch by weighted least squares
/// and samples it at `sampling_step` inside the convex hull of the projected boundary,
/// with analytic normals. Cavities are fitted in parallel.
///
/// The output holds every input point unchanged and in input order (non-finite ones
/// included), followed by the patch points cavity by cavity. It is unorganised.
/// `getReport()` has a row per cavity, `getCavityLabels()` a label per output point.
///
/// \code
/// #include <crass/filters/cavity_filling.h>
/// crass::CavityFilling<pcl::PointNormal> f;
/// f.setInputCloud(cloud);
/// f.filter(out);                       // every parameter at its AMD default
/// for (const auto& row : f.getReport()) ...
/// \endcode
template <typename PointT>
class CavityFilling : public pcl::Filter<PointT>, public FilterSettings<PointT, CavityFillingParameters> {
public:
  using Ptr = std::shared_ptr<CavityFilling<PointT>>;
  using ConstPtr = std::shared_ptr<const CavityFilling<PointT>>;
  using Parameters = CavityFillingParameters;
  using PointCloud = pcl::PointCloud<PointT>;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;
  /// Called once per cavity before its fit, with the cavity and its boundary
  /// centroid; may change that cavity's patch parameters (or set `skip`).
  using PatchOverride =
      std::function<void(const Cavity& cavity, const Eigen::Vector3d& centroid, PatchParameters& patch)>;

  CavityFilling() : pcl::Filter<PointT>(false) { this->filter_name_ = "CavityFilling"; }

  /// Use these cavities instead of running boundary selection and extraction.
  void
  setCavities(const std::vector<Cavity>& cavities)
  {
    given_cavities_ = cavities;
  }

  /// Use these boundary points (of the configured method's selection over the same
  /// cloud) instead of running the selection; the robust method also needs the maps
  /// of that selection.
  void
  setBoundaryIndices(const pcl::Indices& boundary, std::shared_ptr<const RimMaps> maps = nullptr)
  {
    given_boundary_ = boundary;
    given_maps_ = std::move(maps);
  }

  void
  setPatchOverride(PatchOverride override_function)
  {
    patch_override_ = std::move(override_function);
  }

  /// Called after each cavity is fitted, with the number done and the total (from
  /// one thread at a time, in no particular cavity order).
  void
  setProgressCallback(std::function<void(std::size_t done, std::size_t total)> callback)
  {
    progress_ = std::move(callback);
  }

  /// Per cavity of the last run: counts, gate result, degree, residual, points added.
  const std::vector<CavityReport>&
  getReport() const
  {
    return report_;
  }

  /// The cavities of the last run (extracted or given).
  const std::vector<Cavity>&
  getCavities() const
  {
    return cavities_;
  }

  /// Boundary points found by the last run's selection (empty when cavities were given).
  const pcl::Indices&
  getBoundaryIndices() const
  {
    return boundary_indices_;
  }

  /// Output indices of the patch points.
  const pcl::Indices&
  getAddedIndices() const
  {
    return added_indices_;
  }

  /// Per output point: -1 for input points, the cavity id for patch points.
  const std::vector<int>&
  getCavityLabels() const
  {
    return labels_;
  }

  /// The robust selection's maps of the last run (null for the paper method or when
  /// cavities were given).
  std::shared_ptr<const RimMaps>
  getRimMaps() const
  {
    return rim_maps_;
  }

  /// alpha_max per input point from the selection (NaN where not computed).
  const std::vector<float>&
  getWedgeAngles() const
  {
    return wedge_angles_;
  }

  /// Centroid offset per input point from the selection (NaN where not computed).
  const std::vector<float>&
  getCentroidOffsets() const
  {
    return centroid_offsets_;
  }

protected:
  using pcl::Filter<PointT>::applyFilter;
  void
  applyFilter(PointCloud& output) override;

private:
  struct Sample {
    Eigen::Vector3f position;
    Eigen::Vector3f normal;
  };
  struct Fill {
    CavityReport report;
    std::vector<Sample> samples;
    Eigen::Vector3f colour = Eigen::Vector3f::Zero();
  };

  /// One cavity, in named phases: geometry, gate, surrounding points, fit, sampling
  /// inside the outline, sifting the samples.
  Fill
  fillCavity(const Cavity& cavity, const pcl::search::Search<PointT>& search, double amd) const;

  /// The gate: false (and the report's status and detail set) when the cavity is not
  /// filled.
  bool
  passesGate(const Cavity& cavity,
             const PatchParameters& patch,
             const detail::CavityGeometry& geometry,
             std::size_t hull_size,
             double amd,
             CavityReport& report) const;

  /// A fitted patch, its (u,v) domain and the spacing to sample it at. The patch
  /// lives in the cavity frame (`frame`), or, for a cavity round a neck or a limb, in
  /// the unrolled chart of a cylinder (`cylinder`), or, on a dome or in a bowl, in the
  /// chart of directions from a centre (`dome`).
  struct FittedPatch {
    BezierPatch patch;
    UvDomain domain;
    double step = 0.0;
    LocalFrame frame;
    std::optional<CylinderChart> cylinder;
    std::optional<DomeChart> dome;
    /// The side the scan's normals face: along frame z, or (cylinder) +1 outward
    /// from the axis, -1 inward; (dome) always chart +z, 1.
    double side = 1.0;

    /// Patch coordinates (local frame or chart) of a world point.
    Eigen::Vector3d
    toPatch(const Eigen::Vector3d& world) const;

    /// World position and unit normal (facing the scan's side) of the patch point
    /// with patch coordinates `local` and patch normal `local_normal`.
    void
    toWorld(const Eigen::Vector3d& local,
            const Eigen::Vector3d& local_normal,
            Eigen::Vector3d& position,
            Eigen::Vector3d& normal) const;
  };

  /// The band fit (`FitMethod::Band`); false (report set) when it fails.
  bool
  fitBand(const detail::CavityGeometry& geometry,
          const PatchParameters& patch,
          const pcl::search::Search<PointT>& search,
          double amd,
          FittedPatch& fitted,
          CavityReport& report) const;

  /// Band fit, rim normals past max_rim_tilt: sets `fitted`'s cylinder chart when the
  /// band (`band`, with `normals`, zero where unknown) wraps round a cylinder and the
  /// rim faces out of it; else false with the reason in `why`.
  bool
  wrapCylinder(const pcl::Indices& band,
               const std::vector<Eigen::Vector3d>& normals,
               const detail::CavityGeometry& geometry,
               FittedPatch& fitted,
               std::string& why) const;

  /// Band fit, no cylinder: sets `fitted`'s frame to the plane that the rim normals
  /// turn least from (the narrowest cone round them) when 90 % of them lie within
  /// `limit` of its normal (`half_angle`: their largest angle to it); else false, `why`
  /// extended (naming the parameter `limit` comes from).
  bool
  steepPlane(const detail::CavityGeometry& geometry,
             const std::vector<Eigen::Vector3d>& rim_normals,
             FittedPatch& fitted,
             std::string& why,
             double& half_angle,
             double limit,
             const char* limit_name) const;

  /// Band fit, neither a cylinder nor a steep plane: sets `fitted`'s dome chart when
  /// the band's normal lines meet near one centre (`band`, `normals` as for
  /// wrapCylinder, unoriented ones turned to the cavity plane's side) and 90 % of the
  /// rim normals lie within max_height_field_tilt of the direction from it
  /// (`half_angle`: their largest angle to it); else false, `why` extended.
  bool
  wrapDome(const pcl::Indices& band,
           const std::vector<Eigen::Vector3d>& normals,
           const detail::CavityGeometry& geometry,
           FittedPatch& fitted,
           std::string& why,
           double& half_angle) const;

  /// The paper's fit (`FitMethod::Paper`); false (report set) when it fails.
  bool
  fitPaper(const detail::CavityGeometry& geometry,
           PatchParameters& patch,
           const pcl::search::Search<PointT>& search,
           double amd,
           FittedPatch& fitted,
           CavityReport& report) const;

  /// Median angle between the patch normal and the rim points' normals, degrees.
  double
  rimNormalJump(const detail::CavityGeometry& geometry, const FittedPatch& fitted) const;

  /// The paper's surrounding points (local frame), one per border sample of `domain`.
  std::vector<Eigen::Vector3d>
  surroundingPoints(const detail::CavityGeometry& geometry,
                    const UvDomain& domain,
                    int count,
                    const pcl::search::Search<PointT>& search,
                    double amd) const;

  /// The polygon (patch xy) the samples must fall in, and the tolerance around it.
  Eigen::Matrix2Xd
  clipOutline(const Cavity& cavity,
              const detail::CavityGeometry& geometry,
              const FittedPatch& fitted,
              double amd,
              double& tolerance) const;

  /// The patch samples (patch coordinates) that lie in the hole, in world
  /// coordinates, into `kept`; returns the share of samples in a gap of the scan.
  double
  siftSamples(const PatchSamples& samples,
              const FittedPatch& fitted,
              const pcl::search::Search<PointT>& search,
              double amd,
              std::vector<Sample>& kept) const;

  /// Runs the configured selection (unless boundary points were given) and extraction.
  void
  findCavities(const SearchPtr& search);

  std::optional<std::vector<Cavity>> given_cavities_;
  std::optional<pcl::Indices> given_boundary_;
  std::shared_ptr<const RimMaps> given_maps_;
  std::shared_ptr<const RimMaps> rim_maps_;
  PatchOverride patch_override_;
  std::function<void(std::size_t, std::size_t)> progress_;

  std::vector<CavityReport> report_;
  std::vector<Cavity> cavities_;
  pcl::Indices boundary_indices_;
  pcl::Indices added_indices_;
  std::vector<int> labels_;
  std::vector<float> wedge_angles_;
  std::vector<float> centroid_offsets_;
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/cavity_filling.hpp>
#endif
