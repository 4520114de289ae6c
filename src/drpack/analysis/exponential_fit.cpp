#include "drpack/analysis/exponential_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <fmt/format.h>
#include <unsupported/Eigen/NonLinearOptimization>

#include "drpack/core/error.hpp"

namespace drpack {

double ExponentialFit::operator()(double x) const { return a + b * std::exp(c * x); }

double ExponentialFit::inverse(double y) const {
  const double q = (y - a) / b;
  if (!(q > 0.0) || c == 0.0)
    throw InputError("porosity", fmt::format("{:.4f} is outside the range of the fitted curve "
                                             "y = {:.4f} + {:.4f} exp({:.3f} x)", y, a, b, c));
  return std::log(q) / c;
}

namespace {

struct Residuals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  std::span<const double> x, y;
  bool with_offset;
  int inputs() const { return with_offset ? 3 : 2; }
  int values() const { return static_cast<int>(x.size()); }

  // p = (b, c[, a])
  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    const double a = with_offset ? p[2] : 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) r[i] = a + p[0] * std::exp(p[1] * x[i]) - y[i];
    return 0;
  }
  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& j) const {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double e = std::exp(p[1] * x[i]);
      j(i, 0) = e;
      j(i, 1) = p[0] * x[i] * e;
      if (with_offset) j(i, 2) = 1.0;
    }
    return 0;
  }
};

double sum_sq(const Eigen::VectorXd& r) { return r.squaredNorm(); }

}  // namespace

ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> y,
                               bool with_offset) {
  const std::size_t n = x.size();
  const std::size_t params = with_offset ? 3 : 2;
  if (n != y.size() || n < params)
    throw InputError("fit", fmt::format("needs at least {} points, got {}", params, n));
  Residuals f{x, y, with_offset};
  ExponentialFit best;
  double best_cost = INFINITY;
  // Levenberg-Marquardt needs a start near the basin: try a spread of rates c (both signs) with
  // a and b from the linear least squares at that c, and keep the best converged result.
  for (double c0 : {-20.0, -8.0, -3.0, -1.0, -0.3, 0.3, 1.0, 3.0}) {
    Eigen::MatrixXd design(n, params - 1);
    for (std::size_t i = 0; i < n; ++i) {
      design(i, 0) = std::exp(c0 * x[i]);
      if (with_offset) design(i, 1) = 1.0;
    }
    const Eigen::Map<const Eigen::VectorXd> yv(y.data(), n);
    const Eigen::VectorXd lin = design.colPivHouseholderQr().solve(yv);
    Eigen::VectorXd p(params);
    p[0] = lin[0];
    p[1] = c0;
    if (with_offset) p[2] = lin[1];
    Eigen::LevenbergMarquardt<Residuals> lm(f);
    lm.parameters.maxfev = 2000;
    lm.minimize(p);
    Eigen::VectorXd r(n);
    f(p, r);
    const double cost = sum_sq(r);
    if (std::isfinite(cost) && cost < best_cost) {
      best_cost = cost;
      best.b = p[0];
      best.c = p[1];
      best.a = with_offset ? p[2] : 0.0;
      best.converged = true;
    }
  }
  double mean = 0.0;
  for (double v : y) mean += v / n;
  double total = 0.0;
  for (double v : y) total += (v - mean) * (v - mean);
  best.r2 = total > 0.0 ? 1.0 - best_cost / total : 1.0;
  best.rms = std::sqrt(best_cost / n);
  return best;
}

}  // namespace drpack
