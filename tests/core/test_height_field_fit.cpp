#include <crass/core/height_field_fit.h>
#include <crass/core/random.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

namespace {

using Surface = std::function<double(double, double)>;

/// A rim band: lattice points of spacing 1 in the annulus inner <= r <= outer round a
/// hole of radius `inner`, heights z = f(x, y), folds of 30-degree sectors (mod 4) as
/// the fill uses them, and the slopes of f where `slopes` is set.
struct Band {
  crass::HeightFieldData data;
  crass::UvDomain domain;
};

Band
band(const Surface& f, double inner, double outer, bool slopes = false)
{
  std::vector<Eigen::Vector2d> xy;
  const int reach = static_cast<int>(std::ceil(outer));
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) {
      const double r = std::hypot(i + 0.25, j + 0.5);
      if (r >= inner && r <= outer)
        xy.emplace_back(i + 0.25, j + 0.5);
    }
  Band b;
  const auto n = static_cast<Eigen::Index>(xy.size());
  b.data.points.resize(3, n);
  b.data.weights = Eigen::VectorXd::Ones(n);
  b.data.fold.resize(xy.size());
  if (slopes) {
    b.data.slopes.resize(2, n);
    b.data.slope_weights = Eigen::VectorXd::Ones(n);
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector2d p = xy[static_cast<std::size_t>(k)];
    b.data.points.col(k) << p, f(p.x(), p.y());
    const double a = std::atan2(p.y(), p.x()) + EIGEN_PI;
    b.data.fold[static_cast<std::size_t>(k)] = std::min(11, static_cast<int>(a / (EIGEN_PI / 6.0))) % 4;
    if (slopes) {
      const double e = 1e-5;
      b.data.slopes.col(k) << (f(p.x() + e, p.y()) - f(p.x() - e, p.y())) / (2 * e),
          (f(p.x(), p.y() + e) - f(p.x(), p.y() - e)) / (2 * e);
    }
  }
  b.domain.min = Eigen::Vector2d::Constant(-outer - 0.5);
  b.domain.max = Eigen::Vector2d::Constant(outer + 0.5);
  return b;
}

/// Largest and mean |patch - f| over the hole's interior (lattice of spacing 1).
std::pair<double, double>
holeError(const crass::HeightFieldFit& fit, const Surface& f, double inner)
{
  double worst = 0.0;
  double sum = 0.0;
  int count = 0;
  for (double x = -inner; x <= inner; x += 1.0)
    for (double y = -inner; y <= inner; y += 1.0) {
      if (std::hypot(x, y) >= inner)
        continue;
      const Eigen::Vector2d uv = fit.domain.toUv(Eigen::Vector2d(x, y));
      const Eigen::Vector3d p = fit.patch.positionLocal(uv.x(), uv.y());
      REQUIRE(p.x() == Approx(x).margin(1e-9));
      REQUIRE(p.y() == Approx(y).margin(1e-9));
      const double e = std::abs(p.z() - f(x, y));
      worst = std::max(worst, e);
      sum += e;
      ++count;
    }
  return {worst, sum / count};
}

double
sphereCap(double x, double y)
{
  return std::sqrt(100.0 * 100.0 - x * x - y * y) - 100.0;
}

} // namespace

TEST_CASE("bendingEnergyMatrix integrates the thin-plate energy exactly", "[height_field]")
{
  // z = x^2 over [0, 2] x [0, 3]: x = 2u, z = 4u^2, Bernstein heights (0, 0, 4) per row.
  const Eigen::MatrixXd r = crass::bendingEnergyMatrix(2, 2, Eigen::Vector2d(2.0, 3.0));
  Eigen::VectorXd c = Eigen::VectorXd::Zero(9);
  for (int j = 0; j <= 2; ++j)
    c(2 * 3 + j) = 4.0;
  CHECK(c.dot(r * c) == Approx(4.0 * 6.0)); // f_xx = 2 over an area of 6

  // z = x y: f_xy = 1, energy 2 * area; heights of u v * (2 * 3) are 6 * (i/2)(j/2).
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 2; ++j)
      c(i * 3 + j) = 6.0 * (i / 2.0) * (j / 2.0);
  CHECK(c.dot(r * c) == Approx(2.0 * 6.0));

  // A plane bends nowhere.
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 2; ++j)
      c(i * 3 + j) = 1.0 + 0.5 * i - 2.0 * j;
  CHECK(std::abs(c.dot(r * c)) < 1e-9);
}

TEST_CASE("fitHeightField reproduces a sphere cap inside the hole", "[height_field]")
{
  const Band b = band(sphereCap, 30.0, 34.0);
  crass::HeightFieldFitOptions options;
  const crass::HeightFieldFit fit = crass::fitHeightField(b.data, b.domain, options);
  REQUIRE(fit.ok);
  const auto [worst, mean] = holeError(fit, sphereCap, 30.0);
  INFO("degree " << fit.degree_u << " smoothing " << fit.smoothing << " mean " << mean << " worst " << worst);
  CHECK(mean <= 0.03);
  CHECK(worst <= 0.1);
  CHECK(fit.degree_u >= 3); // a quadratic cannot hold a sphere to 0.03 over a 68-unit span

  // The paper's default degree (2, 2) without choice is far worse on the same data.
  crass::HeightFieldFitOptions fixed = options;
  fixed.degree_u = fixed.degree_v = 2;
  const crass::HeightFieldFit quadratic = crass::fitHeightField(b.data, b.domain, fixed);
  REQUIRE(quadratic.ok);
  CHECK(holeError(quadratic, sphereCap, 30.0).second > 2.0 * mean);
}

TEST_CASE("fitHeightField follows a saddle and a cylinder across the hole", "[height_field]")
{
  const Surface saddle = [](double x, double y) { return (x * x - y * y) / 80.0; };
  const Surface cylinder = [](double x, double) { return std::sqrt(60.0 * 60.0 - x * x) - 60.0; };
  for (const Surface& f : {saddle, cylinder}) {
    const Band b = band(f, 15.0, 19.0);
    const crass::HeightFieldFit fit = crass::fitHeightField(b.data, b.domain, crass::HeightFieldFitOptions());
    REQUIRE(fit.ok);
    const auto [worst, mean] = holeError(fit, f, 15.0);
    INFO("degree " << fit.degree_u << " mean " << mean << " worst " << worst);
    CHECK(mean <= 0.03);
    CHECK(worst <= 0.1);
  }
}

TEST_CASE("fitHeightField picks a low degree and strong smoothing for a plane", "[height_field]")
{
  const Surface plane = [](double x, double y) { return 0.3 * x - 0.2 * y + 4.0; };
  const Band b = band(plane, 10.0, 14.0);
  const crass::HeightFieldFit fit = crass::fitHeightField(b.data, b.domain, crass::HeightFieldFitOptions());
  REQUIRE(fit.ok);
  CHECK(fit.degree_u == 1);
  CHECK(holeError(fit, plane, 10.0).first < 1e-6);
}

TEST_CASE("Huber reweighting keeps stray rim points from tilting the patch", "[height_field]")
{
  // A flat band with noise of 0.05 and 8 % strays lifted by 3 spacings on one side.
  Band b = band([](double, double) { return 0.0; }, 12.0, 16.0);
  crass::SplitMix64 rng(7);
  for (Eigen::Index k = 0; k < b.data.points.cols(); ++k) {
    // Box-Muller: a normal deviate of standard deviation 0.05.
    const double u1 = std::max(rng.uniform(), 1e-12);
    b.data.points(2, k) = 0.05 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * EIGEN_PI * rng.uniform());
    if (b.data.points(0, k) > 0.0 && rng.uniform() < 0.16)
      b.data.points(2, k) += 3.0;
  }
  const Surface flat = [](double, double) { return 0.0; };
  crass::HeightFieldFitOptions plain;
  plain.robust_iterations = 0;
  const crass::HeightFieldFit ls = crass::fitHeightField(b.data, b.domain, plain);
  const crass::HeightFieldFit irls = crass::fitHeightField(b.data, b.domain, crass::HeightFieldFitOptions());
  REQUIRE(ls.ok);
  REQUIRE(irls.ok);
  const double ls_error = holeError(ls, flat, 12.0).second;
  const double irls_error = holeError(irls, flat, 12.0).second;
  INFO("plain " << ls_error << " robust " << irls_error);
  CHECK(irls_error < 0.5 * ls_error);
  CHECK(irls_error < 0.1);
  CHECK(irls.downweighted > 0);
}

TEST_CASE("fitHeightField stays bounded on a rim with few points", "[height_field]")
{
  // Six points on a circle of radius 10, degree 6 forced: far fewer points than the 49
  // control heights, and the bending term must still give a calm patch.
  crass::HeightFieldData data;
  data.points.resize(3, 6);
  for (int k = 0; k < 6; ++k) {
    const double a = 2.0 * EIGEN_PI * k / 6.0;
    data.points.col(k) << 10.0 * std::cos(a), 10.0 * std::sin(a), (k % 2 ? 0.5 : -0.5);
  }
  data.weights = Eigen::VectorXd::Ones(6);
  crass::UvDomain domain;
  domain.min = Eigen::Vector2d::Constant(-11.0);
  domain.max = Eigen::Vector2d::Constant(11.0);
  crass::HeightFieldFitOptions options;
  options.degree_u = options.degree_v = 6;
  const crass::HeightFieldFit fit = crass::fitHeightField(data, domain, options);
  REQUIRE(fit.ok);
  CHECK(fit.degree_u == 6);
  for (double u = 0.0; u <= 1.0; u += 0.05)
    for (double v = 0.0; v <= 1.0; v += 0.05)
      CHECK(std::abs(fit.patch.positionLocal(u, v).z()) < 2.0);

  // Collinear points determine no surface: a clear error, no patch.
  for (int k = 0; k < 6; ++k)
    data.points.col(k) << k, 0.0, 0.0;
  const crass::HeightFieldFit line = crass::fitHeightField(data, domain, options);
  CHECK_FALSE(line.ok);
  CHECK_FALSE(line.error.empty());
}

TEST_CASE("slope data makes the patch meet the rim with the rim's normal", "[height_field]")
{
  // A narrow band (one spacing wide) round a large hole on a sphere cap: the heights
  // alone leave the slope at the rim loose; the normals pin it.
  const Band b = band(sphereCap, 30.0, 31.0, true);
  crass::HeightFieldFitOptions options;
  options.degree_u = options.degree_v = 2;
  const crass::HeightFieldFit with = crass::fitHeightField(b.data, b.domain, options);
  REQUIRE(with.ok);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < b.data.points.cols(); ++k) {
    const Eigen::Vector2d uv = with.domain.toUv(b.data.points.col(k).head<2>());
    const Eigen::Vector3d n = with.patch.evaluateLocal(uv.x(), uv.y()).normal;
    const Eigen::Vector3d truth = Eigen::Vector3d(-b.data.slopes(0, k), -b.data.slopes(1, k), 1.0).normalized();
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(n.dot(truth)))) * 180.0 / double(EIGEN_PI));
  }
  INFO("largest normal jump " << worst << " degrees");
  CHECK(worst < 2.0);
}

TEST_CASE("fitHeightField refuses bad data with a message", "[height_field]")
{
  crass::HeightFieldData data;
  data.points = Eigen::Matrix3Xd::Zero(3, 2);
  data.weights = Eigen::VectorXd::Ones(2);
  const crass::HeightFieldFit few = crass::fitHeightField(data, crass::UvDomain(), crass::HeightFieldFitOptions());
  CHECK_FALSE(few.ok);
  data.points = Eigen::Matrix3Xd::Random(3, 10);
  data.weights = Eigen::VectorXd::Ones(9);
  CHECK_FALSE(crass::fitHeightField(data, crass::UvDomain(), crass::HeightFieldFitOptions()).ok);
  data.weights = Eigen::VectorXd::Ones(10);
  data.points(2, 3) = std::nan("");
  CHECK_FALSE(crass::fitHeightField(data, crass::UvDomain(), crass::HeightFieldFitOptions()).ok);
}

TEST_CASE("fitHeightField cross-validates with a fold that holds no point or only slopes", "[height_field]")
{
  // Fold 3 empty and a fifth fold label nobody asked for: the whole system is still
  // every row's, and the choice is the same as with the folds relabelled 0-2.
  Band b = band(sphereCap, 30.0, 34.0, true);
  for (int& f : b.data.fold)
    f = f == 3 ? 1 : f;
  crass::HeightFieldFitOptions options;
  const crass::HeightFieldFit fit = crass::fitHeightField(b.data, b.domain, options);
  REQUIRE(fit.ok);
  CHECK(std::isfinite(fit.held_out_rms));
  CHECK(holeError(fit, sphereCap, 30.0).second <= 0.03);
  crass::HeightFieldFitOptions three = options;
  three.folds = 3;
  const crass::HeightFieldFit same = crass::fitHeightField(b.data, b.domain, three);
  REQUIRE(same.ok);
  CHECK(same.degree_u == fit.degree_u);
  CHECK(same.smoothing == fit.smoothing);
  CHECK(std::abs(same.held_out_rms - fit.held_out_rms) <= 1e-9 * fit.held_out_rms);
  // Rows in no fold (label 4 of 4 folds) count in every training set and in no test.
  Band extra = b;
  for (std::size_t k = 0; k < extra.data.fold.size(); k += 7)
    extra.data.fold[k] = 4;
  const crass::HeightFieldFit outside = crass::fitHeightField(extra.data, extra.domain, options);
  REQUIRE(outside.ok);
  CHECK(holeError(outside, sphereCap, 30.0).second <= 0.03);
}
