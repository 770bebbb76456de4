#include <crass/core/degree_selection.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

namespace {

/// A rim of `count` points on the unit circle and a square border around it, with
/// heights z = f(x, y), parameters (x, y) mapped from [-1.2, 1.2]^2 to [0, 1]^2, and
/// folds of 30-degree sectors as the fill uses them.
struct Samples {
  Eigen::Matrix2Xd uv;
  Eigen::Matrix3Xd targets;
  Eigen::VectorXd weights;
  std::vector<int> fold;
};

Samples
make(const std::function<double(double, double)>& f, int count, bool inner_ring = false)
{
  std::vector<Eigen::Vector2d> xy;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * EIGEN_PI * (k + 0.37) / count;
    xy.emplace_back(std::cos(a), std::sin(a));
    if (inner_ring)
      xy.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a));
  }
  for (int k = 0; k < 40; ++k) { // the border of the enlarged rectangle
    const double t = -1.2 + 2.4 * (k % 10 + 0.5) / 10.0;
    const int side = k / 10;
    xy.emplace_back(side == 0   ? t
                    : side == 1 ? 1.2
                    : side == 2 ? -t
                                : -1.2,
                    side == 0   ? -1.2
                    : side == 1 ? t
                    : side == 2 ? 1.2
                                : -t);
  }
  Samples s;
  const auto n = static_cast<Eigen::Index>(xy.size());
  s.uv.resize(2, n);
  s.targets.resize(3, n);
  s.weights = Eigen::VectorXd::Ones(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector2d p = xy[static_cast<std::size_t>(k)];
    s.uv.col(k) = (p + Eigen::Vector2d::Constant(1.2)) / 2.4;
    s.targets.col(k) = Eigen::Vector3d(p.x(), p.y(), f(p.x(), p.y()));
    const double a = std::atan2(p.y(), p.x()) + EIGEN_PI;
    s.fold.push_back(std::min(11, static_cast<int>(a / (EIGEN_PI / 6.0))) % 4);
  }
  return s;
}

crass::DegreeChoice
choose(const Samples& s, int max_degree = 5)
{
  return crass::chooseDegreeByCrossValidation(s.uv, s.targets, s.weights, s.fold, 4, 1, max_degree);
}

} // namespace

TEST_CASE("a plane gets degree 1", "[degree_selection]")
{
  const crass::DegreeChoice c = choose(make([](double x, double y) { return 0.3 * x - 0.1 * y; }, 60));
  CHECK(c.degree == 1);
  CHECK(c.held_out_rms < 1e-9);
  CHECK(c.scores.size() == 5);
}

TEST_CASE("a paraboloid gets degree 2: the lowest that predicts the held-out points", "[degree_selection]")
{
  const crass::DegreeChoice c = choose(make([](double x, double y) { return x * x + 0.5 * y * y; }, 60));
  CHECK(c.degree == 2);
  CHECK(c.held_out_rms < 1e-6);
  CHECK(c.scores[0] > 0.01); // degree 1 cannot bend
}

TEST_CASE("a quartic bump needs degree 4 when points constrain the inside", "[degree_selection]")
{
  const auto f = [](double x, double y) { return std::pow(x * x + y * y, 2.0); };
  const crass::DegreeChoice c = choose(make(f, 80, true));
  CHECK(c.degree == 4);
  CHECK(c.scores[1] > 10.0 * c.held_out_rms);
}

TEST_CASE("on a rim and a border alone degree 4 is rank deficient and not chosen", "[degree_selection]")
{
  // (x^2 + y^2 - 1)(x^2 - 1.44)(y^2 - 1.44) vanishes on every point: degree (4, 4)
  // patches are not determined by such data.
  const auto f = [](double x, double y) { return std::pow(x * x + y * y, 2.0); };
  const crass::DegreeChoice c = choose(make(f, 80));
  CHECK(c.degree >= 1);
  CHECK(c.degree <= 3);
  CHECK(std::isinf(c.scores[3]));
}

TEST_CASE("too few points for any degree give no choice; bad arguments too", "[degree_selection]")
{
  const Samples s = make([](double x, double) { return x; }, 4);
  Samples few = s;
  few.uv = s.uv.leftCols(5);
  few.targets = s.targets.leftCols(5);
  few.weights = s.weights.head(5);
  few.fold.resize(5);
  CHECK(choose(few).degree == 0);
  CHECK(crass::chooseDegreeByCrossValidation(s.uv, s.targets, s.weights, s.fold, 1, 1, 3).degree == 0);
  CHECK(crass::chooseDegreeByCrossValidation(s.uv, s.targets, s.weights, {}, 4, 1, 3).degree == 0);
}
