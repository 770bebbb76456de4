#include <crass/core/bernstein.h>
#include <crass/core/height_field_fit.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace crass {

namespace {

/// Gauss-Legendre nodes and weights on [0, 1]; `count` nodes integrate polynomials up
/// to degree 2 count - 1 exactly.
void
gaussLegendre(int count, std::vector<double>& nodes, std::vector<double>& weights)
{
  nodes.assign(static_cast<std::size_t>(count), 0.0);
  weights.assign(static_cast<std::size_t>(count), 0.0);
  for (int i = 0; i < count; ++i) {
    // Newton on P_count from the Chebyshev-like first guess.
    double x = std::cos(EIGEN_PI * (i + 0.75) / (count + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int n = 2; n <= count; ++n) {
        const double p2 = ((2.0 * n - 1.0) * x * p1 - (n - 1.0) * p0) / n;
        p0 = p1;
        p1 = p2;
      }
      derivative = count * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-15)
        break;
    }
    nodes[static_cast<std::size_t>(i)] = 0.5 * (1.0 - x);
    weights[static_cast<std::size_t>(i)] = 1.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

/// Second derivatives d2/dt2 B_i^n(t).
BernsteinValues
bernsteinSecondDerivative(int degree, double t)
{
  BernsteinValues d = BernsteinValues::Zero(degree + 1);
  if (degree < 2)
    return d;
  const BernsteinValues lower = bernsteinBasisDerivative(degree - 1, t);
  for (int i = 0; i <= degree; ++i) {
    const double left = i > 0 ? lower(i - 1) : 0.0;
    const double right = i < degree ? lower(i) : 0.0;
    d(i) = degree * (left - right);
  }
  return d;
}

/// Integrals over [0, 1] of products of the basis' `order`-th derivatives.
Eigen::MatrixXd
basisGram(int degree, int order)
{
  std::vector<double> nodes, weights;
  gaussLegendre(kMaxBezierDegree + 1, nodes, weights);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(degree + 1, degree + 1);
  for (std::size_t q = 0; q < nodes.size(); ++q) {
    const BernsteinValues b = order == 0   ? bernsteinBasis(degree, nodes[q])
                              : order == 1 ? bernsteinBasisDerivative(degree, nodes[q])
                                           : bernsteinSecondDerivative(degree, nodes[q]);
    g.noalias() += weights[q] * b * b.transpose();
  }
  return g;
}

/// a (x) b with index i * b.rows() + j, as the control points are numbered.
Eigen::MatrixXd
kronecker(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  Eigen::MatrixXd k(a.rows() * b.rows(), a.cols() * b.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      k.block(i * b.rows(), j * b.cols(), b.rows(), b.cols()) = a(i, j) * b;
  return k;
}

struct Degrees {
  int u = 1;
  int v = 1;
};

/// The unweighted rows of one degree's least-squares system: a row per point
/// (height) and two per point with slope data (dz/dx, dz/dy).
struct DegreeSystem {
  int degree_u = 0;
  int degree_v = 0;
  Eigen::MatrixXd rows;            // R x unknowns
  Eigen::VectorXd rhs;             // R
  std::vector<Eigen::Index> point; // the point each row belongs to
  std::vector<bool> slope;         // whether the row is a slope row
  Eigen::MatrixXd bending;         // unknowns x unknowns, xy units
};

DegreeSystem
buildSystem(const HeightFieldData& data, const Eigen::Matrix2Xd& uv, const UvDomain& domain, int nu, int nv)
{
  DegreeSystem s;
  s.degree_u = nu;
  s.degree_v = nv;
  const Eigen::Index n = data.points.cols();
  const bool slopes = data.slope_weights.size() == n && data.slopes.cols() == n;
  Eigen::Index count = n;
  if (slopes)
    for (Eigen::Index k = 0; k < n; ++k)
      if (data.slope_weights(k) > 0.0)
        count += 2;
  const int unknowns = (nu + 1) * (nv + 1);
  const Eigen::Vector2d size = domain.max - domain.min;
  s.rows.resize(count, unknowns);
  s.rhs.resize(count);
  s.point.reserve(static_cast<std::size_t>(count));
  s.slope.reserve(static_cast<std::size_t>(count));
  Eigen::Index r = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const BernsteinValues bu = bernsteinBasis(nu, uv(0, k));
    const BernsteinValues bv = bernsteinBasis(nv, uv(1, k));
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j)
        s.rows(r, i * (nv + 1) + j) = bu(i) * bv(j);
    s.rhs(r) = data.points(2, k);
    s.point.push_back(k);
    s.slope.push_back(false);
    ++r;
    if (!slopes || !(data.slope_weights(k) > 0.0))
      continue;
    const BernsteinValues du = bernsteinBasisDerivative(nu, uv(0, k)) / size.x();
    const BernsteinValues dv = bernsteinBasisDerivative(nv, uv(1, k)) / size.y();
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j) {
        s.rows(r, i * (nv + 1) + j) = du(i) * bv(j);
        s.rows(r + 1, i * (nv + 1) + j) = bu(i) * dv(j);
      }
    s.rhs(r) = data.slopes(0, k);
    s.rhs(r + 1) = data.slopes(1, k);
    s.point.insert(s.point.end(), {k, k});
    s.slope.insert(s.slope.end(), {true, true});
    r += 2;
  }
  s.bending = bendingEnergyMatrix(nu, nv, size);
  return s;
}

/// Normal equations of the rows selected by `take` (row index -> bool), weighted.
void
normalEquations(const DegreeSystem& s,
                const Eigen::VectorXd& row_weight,
                const std::vector<char>& take,
                Eigen::MatrixXd& gram,
                Eigen::VectorXd& rhs)
{
  const Eigen::Index unknowns = s.rows.cols();
  Eigen::Index count = 0;
  for (char t : take)
    count += t ? 1 : 0;
  if (count == 0) { // Eigen's blocked products divide by the depth
    gram = Eigen::MatrixXd::Zero(unknowns, unknowns);
    rhs = Eigen::VectorXd::Zero(unknowns);
    return;
  }
  Eigen::MatrixXd a(count, unknowns);
  Eigen::VectorXd b(count);
  for (Eigen::Index r = 0, j = 0; r < s.rows.rows(); ++r)
    if (take[static_cast<std::size_t>(r)]) {
      const double w = std::sqrt(row_weight(r));
      a.row(j) = w * s.rows.row(r);
      b(j) = w * s.rhs(r);
      ++j;
    }
  gram = Eigen::MatrixXd::Zero(unknowns, unknowns);
  gram.selfadjointView<Eigen::Lower>().rankUpdate(a.transpose());
  gram = gram.selfadjointView<Eigen::Lower>();
  rhs = a.transpose() * b;
}

/// Brings normal equations built with row weights `from` to the weights `to`: only
/// the rows whose weight changed (the few a reweighting round moves) are added again,
/// each with the difference of its weights.
void
reweightNormalEquations(const DegreeSystem& s,
                        const Eigen::VectorXd& from,
                        const Eigen::VectorXd& to,
                        Eigen::MatrixXd& gram,
                        Eigen::VectorXd& rhs)
{
  const Eigen::Index unknowns = s.rows.cols();
  std::vector<Eigen::Index> up, down;
  for (Eigen::Index r = 0; r < s.rows.rows(); ++r) {
    if (to(r) > from(r))
      up.push_back(r);
    else if (to(r) < from(r))
      down.push_back(r);
  }
  Eigen::MatrixXd lower = gram.triangularView<Eigen::Lower>();
  for (const auto* rows : {&up, &down}) {
    if (rows->empty())
      continue;
    Eigen::MatrixXd a(static_cast<Eigen::Index>(rows->size()), unknowns);
    for (std::size_t j = 0; j < rows->size(); ++j) {
      const Eigen::Index r = (*rows)[j];
      const double delta = to(r) - from(r);
      a.row(static_cast<Eigen::Index>(j)) = std::sqrt(std::abs(delta)) * s.rows.row(r);
      rhs += delta * s.rhs(r) * s.rows.row(r).transpose();
    }
    lower.selfadjointView<Eigen::Lower>().rankUpdate(a.transpose(), rows == &up ? 1.0 : -1.0);
  }
  gram = lower.selfadjointView<Eigen::Lower>();
}

/// Solves (gram + lambda R) c = rhs; false when it is not positive definite.
bool
solvePenalised(const Eigen::MatrixXd& gram,
               const Eigen::VectorXd& rhs,
               const Eigen::MatrixXd& bending,
               double lambda,
               Eigen::VectorXd& heights)
{
  const Eigen::MatrixXd m = gram + lambda * bending;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(m);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive())
    return false;
  // A tiny pivot means the data and the bending term leave a direction free (points
  // on one line, say): refuse rather than return an arbitrary patch.
  const Eigen::VectorXd pivots = ldlt.vectorD();
  if (!(pivots.minCoeff() > 1e-12 * std::max(1e-300, pivots.maxCoeff())))
    return false;
  heights = ldlt.solve(rhs);
  return heights.allFinite();
}

double
median(std::vector<double> values)
{
  if (values.empty())
    return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

/// The height rows of one fold (the held-out part) and the normal equations of all
/// its rows, height and slope.
struct FoldSystem {
  Eigen::MatrixXd gram;
  Eigen::VectorXd rhs;
  Eigen::MatrixXd rows;    // the fold's height rows
  Eigen::VectorXd values;  // their heights
  Eigen::VectorXd weights; // their weights
};

/// One degree's normal equations, whole and per fold, for the weights of the
/// candidates' competition: each candidate smoothing then costs a solve per fold.
struct FoldSystems {
  Degrees degree;
  const DegreeSystem* system = nullptr;
  Eigen::MatrixXd gram;
  Eigen::VectorXd rhs;
  std::vector<FoldSystem> folds; // the non-empty folds
};

/// The fitter of one data set: the rows of each degree, the weights of the rows.
class Fitter {
public:
  Fitter(const HeightFieldData& data, const UvDomain& domain, const HeightFieldFitOptions& options)
  : data_(data), domain_(domain), options_(options)
  {
    const Eigen::Index n = data.points.cols();
    uv_.resize(2, n);
    for (Eigen::Index k = 0; k < n; ++k)
      uv_.col(k) = domain.toUv(data.points.col(k).head<2>());
    robust_ = Eigen::VectorXd::Ones(n);
    mean_weight_ = data.weights.mean();
  }

  const DegreeSystem&
  system(const Degrees& degree)
  {
    for (const DegreeSystem& s : systems_)
      if (s.degree_u == degree.u && s.degree_v == degree.v)
        return s;
    systems_.push_back(buildSystem(data_, uv_, domain_, degree.u, degree.v));
    return systems_.back();
  }

  /// The fold systems of `degree` when they are built for the current weights.
  const FoldSystems*
  cachedFoldSystems(const Degrees& degree) const
  {
    for (const FoldSystems& f : fold_systems_)
      if (f.degree.u == degree.u && f.degree.v == degree.v)
        return &f;
    return nullptr;
  }

  const FoldSystems&
  foldSystems(const Degrees& degree)
  {
    if (const FoldSystems* cached = cachedFoldSystems(degree))
      return *cached;
    const DegreeSystem& s = system(degree);
    FoldSystems out;
    out.degree = degree;
    out.system = &s;
    // A lower degree's basis is the top degree's times an elevation matrix E, so its
    // normal equations are E G E^T and E b, without a pass over the rows.
    const bool elevated = top_.u >= degree.u && top_.v >= degree.v && (top_.u > degree.u || top_.v > degree.v);
    const FoldSystems* top = elevated ? &foldSystems(top_) : nullptr;
    Eigen::MatrixXd e;
    if (top)
      e = kronecker(degreeElevation(degree.u, top_.u), degreeElevation(degree.v, top_.v));
    const Eigen::VectorXd w = rowWeights(s);
    const std::size_t rows = static_cast<std::size_t>(s.rows.rows());
    if (top) {
      out.gram = e * top->gram * e.transpose();
      out.rhs = e * top->rhs;
    }
    else {
      // The whole system is the sum of the folds' (and of the rows in none), so the
      // rows are multiplied out once.
      std::vector<char> rest(rows, 1);
      for (std::size_t r = 0; r < rows; ++r) {
        const int f = data_.fold[static_cast<std::size_t>(s.point[r])];
        if (f >= 0 && f < options_.folds)
          rest[r] = 0;
      }
      normalEquations(s, w, rest, out.gram, out.rhs);
    }
    std::size_t next_top = 0; // the top degree's folds: the same non-empty ones, in order
    for (int f = 0; f < options_.folds; ++f) {
      std::vector<char> held(rows, 0);
      std::vector<Eigen::Index> height_rows;
      for (std::size_t r = 0; r < rows; ++r)
        if (data_.fold[static_cast<std::size_t>(s.point[r])] == f) {
          held[r] = 1;
          if (!s.slope[r])
            height_rows.push_back(static_cast<Eigen::Index>(r));
        }
      FoldSystem fold;
      if (!top) {
        normalEquations(s, w, held, fold.gram, fold.rhs);
        out.gram += fold.gram;
        out.rhs += fold.rhs;
      }
      if (height_rows.empty()) // nothing to predict
        continue;
      if (top) {
        const FoldSystem& t = top->folds[next_top++];
        fold.gram = e * t.gram * e.transpose();
        fold.rhs = e * t.rhs;
      }
      const Eigen::Index count = static_cast<Eigen::Index>(height_rows.size());
      fold.rows.resize(count, s.rows.cols());
      fold.values.resize(count);
      fold.weights.resize(count);
      for (Eigen::Index j = 0; j < count; ++j) {
        const Eigen::Index r = height_rows[static_cast<std::size_t>(j)];
        fold.rows.row(j) = s.rows.row(r);
        fold.values(j) = s.rhs(r);
        fold.weights(j) = w(r);
      }
      out.folds.push_back(std::move(fold));
    }
    fold_systems_.push_back(std::move(out));
    return fold_systems_.back();
  }

  /// The highest degree of the competition: the others' normal equations are
  /// derived from its own.
  void
  setTopDegree(const Degrees& degree)
  {
    top_ = degree;
    fold_systems_.clear();
  }

  double
  lambda(double smoothing) const
  {
    const double h = options_.spacing;
    return mean_weight_ * std::pow(smoothing * h, 4) / (h * h);
  }

  Eigen::VectorXd
  rowWeights(const DegreeSystem& s) const
  {
    Eigen::VectorXd w(s.rows.rows());
    for (Eigen::Index r = 0; r < w.size(); ++r) {
      const Eigen::Index k = s.point[static_cast<std::size_t>(r)];
      w(r) = s.slope[static_cast<std::size_t>(r)] ? data_.slope_weights(k) : data_.weights(k) * robust_(k);
    }
    return w;
  }

  /// The fit on every row at (degree, smoothing), with `iterations` rounds of
  /// reweighting first.
  bool
  fitAll(const Degrees& degree, double smoothing, int iterations, Eigen::VectorXd& heights)
  {
    const DegreeSystem& s = system(degree);
    Eigen::VectorXd weights = rowWeights(s);
    Eigen::MatrixXd gram;
    Eigen::VectorXd rhs;
    if (const FoldSystems* cached = cachedFoldSystems(degree)) {
      // The competition's normal equations, with the same weights.
      gram = cached->gram;
      rhs = cached->rhs;
    }
    else
      normalEquations(s, weights, std::vector<char>(static_cast<std::size_t>(s.rows.rows()), 1), gram, rhs);
    for (int it = 0;; ++it) {
      if (!solvePenalised(gram, rhs, s.bending, lambda(smoothing), heights))
        return false;
      if (it >= iterations)
        return true;
      reweight(s, heights);
      const Eigen::VectorXd next = rowWeights(s);
      reweightNormalEquations(s, weights, next, gram, rhs);
      weights = next;
    }
  }

  /// Huber weights from the height residuals of `heights`.
  void
  reweight(const DegreeSystem& s, const Eigen::VectorXd& heights)
  {
    const Eigen::Index n = data_.points.cols();
    std::vector<double> residual(static_cast<std::size_t>(n), 0.0);
    for (Eigen::Index r = 0; r < s.rows.rows(); ++r)
      if (!s.slope[static_cast<std::size_t>(r)])
        residual[static_cast<std::size_t>(s.point[static_cast<std::size_t>(r)])] = std::abs(s.rows.row(r).dot(heights) -
                                                                                            s.rhs(r));
    scale_ = std::max(1.4826 * median(residual), options_.scale_floor * options_.spacing);
    const double threshold = options_.huber_threshold * scale_;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double r = residual[static_cast<std::size_t>(k)];
      robust_(k) = r <= threshold ? 1.0 : threshold / r;
    }
    fold_systems_.clear();
  }

  /// Held-out RMS of (degree, smoothing), the robust weights held fixed; infinity
  /// when a fold cannot be solved.
  double
  crossValidate(const Degrees& degree, double smoothing)
  {
    const FoldSystems& folds = foldSystems(degree);
    const DegreeSystem& s = *folds.system;
    double sum = 0.0;
    double weight = 0.0;
    for (const FoldSystem& f : folds.folds) {
      Eigen::VectorXd heights;
      if (!solvePenalised(folds.gram - f.gram, folds.rhs - f.rhs, s.bending, lambda(smoothing), heights))
        return std::numeric_limits<double>::infinity();
      const Eigen::VectorXd e = f.rows * heights - f.values;
      sum += f.weights.dot(e.cwiseAbs2());
      weight += f.weights.sum();
    }
    return weight > 0.0 ? std::sqrt(sum / weight) : std::numeric_limits<double>::infinity();
  }

  double
  scale() const
  {
    return scale_;
  }

  const Eigen::VectorXd&
  robustWeights() const
  {
    return robust_;
  }

  const Eigen::Matrix2Xd&
  uv() const
  {
    return uv_;
  }

private:
  const HeightFieldData& data_;
  const UvDomain& domain_;
  const HeightFieldFitOptions& options_;
  Eigen::Matrix2Xd uv_;
  Eigen::VectorXd robust_;
  double mean_weight_ = 1.0;
  double scale_ = 0.0;
  Degrees top_{0, 0};                    // none: every degree's normal equations from its own rows
  std::deque<DegreeSystem> systems_;     // references to its elements stay valid
  std::deque<FoldSystems> fold_systems_; // for the robust weights of the competition
};

} // namespace

Eigen::MatrixXd
bendingEnergyMatrix(int degree_u, int degree_v, const Eigen::Vector2d& size)
{
  // x = sx u, y = sy v: f_xx = f_uu / sx^2, dx dy = sx sy du dv.
  const double sx = size.x();
  const double sy = size.y();
  return (sy / (sx * sx * sx)) * kronecker(basisGram(degree_u, 2), basisGram(degree_v, 0)) +
         (2.0 / (sx * sy)) * kronecker(basisGram(degree_u, 1), basisGram(degree_v, 1)) +
         (sx / (sy * sy * sy)) * kronecker(basisGram(degree_u, 0), basisGram(degree_v, 2));
}

HeightFieldFit
fitHeightField(const HeightFieldData& data,
               const UvDomain& domain,
               const HeightFieldFitOptions& options,
               const LocalFrame& frame)
{
  HeightFieldFit result;
  result.domain = domain;
  const Eigen::Index n = data.points.cols();
  const int min_degree = std::max(1, options.min_degree);
  const int max_degree = std::min(kMaxBezierDegree, options.max_degree);
  const Eigen::Vector2d size = domain.max - domain.min;
  if (min_degree > max_degree || options.smoothing.empty()) {
    result.error = "no degree or smoothing to try";
    return result;
  }
  if (data.weights.size() != n || (!data.fold.empty() && static_cast<Eigen::Index>(data.fold.size()) != n)) {
    result.error = "points, weights and folds differ in size";
    return result;
  }
  if (n < 3 || !(size.minCoeff() > 0.0) || !(options.spacing > 0.0) || !data.points.allFinite() ||
      !(data.weights.minCoeff() > 0.0)) {
    result.error = "fewer than 3 points, an empty domain or invalid data";
    return result;
  }

  Fitter fitter(data, domain, options);
  Eigen::VectorXd heights;
  const bool fixed = options.degree_u > 0 && options.degree_v > 0;
  std::vector<Degrees> degrees;
  if (fixed)
    degrees.push_back({std::min(options.degree_u, kMaxBezierDegree), std::min(options.degree_v, kMaxBezierDegree)});
  else
    for (int d = min_degree; d <= max_degree; ++d)
      degrees.push_back({d, d});
  // Robust weights from a moderate fit, held fixed while the candidates compete.
  const int start = std::clamp(3, degrees.front().u, degrees.back().u);
  const double start_smoothing = options.smoothing[options.smoothing.size() / 2];
  if (options.robust_iterations > 0)
    fitter.fitAll(fixed ? degrees.front() : Degrees{start, start}, start_smoothing, options.robust_iterations, heights);

  Degrees degree = degrees.front();
  double smoothing = options.smoothing.front();
  result.held_out_rms = std::numeric_limits<double>::quiet_NaN();
  const bool choose = !data.fold.empty() && options.folds >= 2 && (degrees.size() > 1 || options.smoothing.size() > 1);
  if (choose) {
    // The simplest candidate first: low degree, strong smoothing.
    std::vector<double> order = options.smoothing;
    std::sort(order.begin(), order.end(), std::greater<double>());
    struct Candidate {
      Degrees degree;
      double smoothing;
      double score;
    };
    std::vector<Candidate> candidates;
    fitter.setTopDegree(degrees.back());
    double best = std::numeric_limits<double>::infinity();
    for (const Degrees& d : degrees)
      for (double beta : order) {
        const double score = fitter.crossValidate(d, beta);
        candidates.push_back({d, beta, score});
        best = std::min(best, score);
      }
    if (!std::isfinite(best)) {
      result.error = "no candidate degree could be fitted on the folds";
      return result;
    }
    const Eigen::Vector3d mean = data.points.rowwise().mean();
    const double spread = std::sqrt((data.points.colwise() - mean).squaredNorm() / double(n));
    const double threshold = best * (1.0 + options.tolerance) + 1e-9 * spread;
    for (const Candidate& c : candidates)
      if (c.score <= threshold) {
        degree = c.degree;
        smoothing = c.smoothing;
        result.held_out_rms = c.score;
        break;
      }
  }

  // The final fit, falling back to lower degrees when a system is singular.
  bool solved = false;
  while (!solved) {
    solved = fitter.fitAll(degree, smoothing, options.robust_iterations > 0 ? 2 : 0, heights);
    if (solved)
      break;
    result.note += "degree (" + std::to_string(degree.u) + ", " + std::to_string(degree.v) + ") singular; ";
    if (degree.u == 1 && degree.v == 1)
      break;
    degree = {std::max(1, degree.u - 1), std::max(1, degree.v - 1)};
  }
  if (!solved) {
    result.error = "the points do not determine a height field (collinear?)";
    return result;
  }
  if (!result.note.empty())
    result.note += "fell back to (" + std::to_string(degree.u) + ", " + std::to_string(degree.v) + ")";

  const int nu = degree.u;
  const int nv = degree.v;
  Eigen::Matrix3Xd control(3, (nu + 1) * (nv + 1));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Eigen::Vector2d xy = domain.toXy(Eigen::Vector2d(double(i) / nu, double(j) / nv));
      control.col(i * (nv + 1) + j) << xy, heights(i * (nv + 1) + j);
    }
  result.patch = BezierPatch(nu, nv, control, frame);
  result.degree_u = nu;
  result.degree_v = nv;
  result.smoothing = smoothing;
  result.robust_scale = fitter.scale();
  double sum = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double e = result.patch.positionLocal(fitter.uv()(0, k), fitter.uv()(1, k)).z() - data.points(2, k);
    sum += e * e;
  }
  result.rms_residual = std::sqrt(sum / double(n));
  for (Eigen::Index k = 0; k < n; ++k)
    if (fitter.robustWeights()(k) < 0.5)
      ++result.downweighted;
  result.ok = true;
  return result;
}

} // namespace crass
