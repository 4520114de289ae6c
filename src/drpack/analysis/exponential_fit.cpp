#include "drpack/analysis/exponential_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Core>
#include <Eigen/LU>
#include <unsupported/Eigen/NonLinearOptimization>

#include "drpack/core/error.hpp"

namespace drpack {

double ExponentialFit::operator()(double x) const { return a + b * std::exp(c * x); }

double ExponentialFit::inverse(double y) const {
  const double q = (y - a) / b;
  if (!(q > 0.0) || c == 0.0)
    throw InputError("porosity", fmt::format("{:.4f} is outside the range of the fitted curve "
                                             "y = {:.4f} + {:.4f} exp({:.3f} x)",
                                             y, a, b, c));
  return std::log(q) / c;
}

namespace {

// sqrt(g^T C g) over (a, b, c); rounding may leave a tiny negative variance where it is zero.
double propagate(const std::array<double, 9>& cov, const std::array<double, 3>& g) {
  double var = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) var += g[i] * cov[3 * i + k] * g[k];
  return std::isnan(var) ? var : std::sqrt(std::max(var, 0.0));
}

}  // namespace

double ExponentialFit::standard_error(double x) const {
  const double e = std::exp(c * x);
  return propagate(covariance, {1.0, e, b * x * e});
}

double ExponentialFit::inverse_standard_error(double y) const {
  const double x = inverse(y);  // throws where y is outside the curve's range
  // x = log((y - a) / b) / c
  return propagate(covariance, {-1.0 / ((y - a) * c), -1.0 / (b * c), -x / c});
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
  std::span<const double> sigma;  // empty: unweighted
  int inputs() const { return with_offset ? 3 : 2; }
  int values() const { return static_cast<int>(x.size()); }

  // p = (b, c[, a])
  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    const double a = with_offset ? p[2] : 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      r[i] = a + p[0] * std::exp(p[1] * x[i]) - y[i];
      if (!sigma.empty()) r[i] /= sigma[i];
    }
    return 0;
  }
  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& j) const {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double e = std::exp(p[1] * x[i]);
      j(i, 0) = e;
      j(i, 1) = p[0] * x[i] * e;
      if (with_offset) j(i, 2) = 1.0;
      if (!sigma.empty()) j.row(i) /= sigma[i];
    }
    return 0;
  }
};

double sum_sq(const Eigen::VectorXd& r) { return r.squaredNorm(); }

}  // namespace

ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> y, bool with_offset) {
  return fit_exponential(x, y, std::span<const double>{}, with_offset);
}

ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> y,
                               std::span<const double> sigma, bool with_offset) {
  const std::size_t n = x.size();
  const std::size_t params = with_offset ? 3 : 2;
  if (n != y.size() || n < params)
    throw InputError("fit", fmt::format("needs at least {} points, got {}", params, n));
  const bool weighted = !sigma.empty();
  if (weighted && sigma.size() != n)
    throw InputError("fit", fmt::format("{} standard errors for {} points", sigma.size(), n));
  for (std::size_t i = 0; i < sigma.size(); ++i)
    if (!(std::isfinite(sigma[i]) && sigma[i] > 0.0))
      throw InputError("fit", fmt::format("standard error {} of point {} is not finite and "
                                          "positive",
                                          sigma[i], i));
  Residuals f{x, y, with_offset, sigma};
  ExponentialFit best;
  double best_cost = INFINITY;
  Eigen::VectorXd best_p;
  // Levenberg-Marquardt needs a start near the basin: try a spread of rates c (both signs) with
  // a and b from the linear least squares at that c, and keep the best converged result.
  for (double c0 : {-20.0, -8.0, -3.0, -1.0, -0.3, 0.3, 1.0, 3.0}) {
    Eigen::MatrixXd design(n, params - 1);
    for (std::size_t i = 0; i < n; ++i) {
      design(i, 0) = std::exp(c0 * x[i]);
      if (with_offset) design(i, 1) = 1.0;
    }
    const Eigen::Map<const Eigen::VectorXd> yv(y.data(), n);
    Eigen::VectorXd lin;
    if (weighted) {
      // The same weights in the linear start, so it lands near the weighted optimum.
      const Eigen::Map<const Eigen::VectorXd> sv(sigma.data(), n);
      const Eigen::MatrixXd wdesign = sv.cwiseInverse().asDiagonal() * design;
      lin = wdesign.colPivHouseholderQr().solve(yv.cwiseQuotient(sv));
    } else {
      lin = design.colPivHouseholderQr().solve(yv);
    }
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
      best_p = p;
      best.b = p[0];
      best.c = p[1];
      best.a = with_offset ? p[2] : 0.0;
      best.converged = true;
    }
  }
  // r2 and rms describe the plain residuals in y units whether or not the fit was weighted.
  double plain_cost = best_cost;
  if (weighted && best.converged) {
    Eigen::VectorXd r(n);
    Residuals{x, y, with_offset, {}}(best_p, r);
    plain_cost = sum_sq(r);
  }
  double mean = 0.0;
  for (double v : y) mean += v / n;
  double total = 0.0;
  for (double v : y) total += (v - mean) * (v - mean);
  best.r2 = total > 0.0 ? 1.0 - plain_cost / total : 1.0;
  best.rms = std::sqrt(plain_cost / n);

  best.chi2 = best_cost;
  best.dof = static_cast<int>(n - params);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  best.covariance.fill(nan);
  if (best.converged) {
    // (J^T W J)^{-1} at the optimum; f's Jacobian already carries the 1/sigma of each row.
    Eigen::MatrixXd j(n, params);
    f.df(best_p, j);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(j.transpose() * j);
    // Weighted: the sigmas set the scale, but when the points scatter more than they claim
    // (chi2/dof > 1) the sigmas are too small and that scatter is the better measure, so the
    // errors are never smaller than the points themselves show. Unweighted: the residual variance
    // chi2/dof is the only estimate of the noise, and with dof == 0 there is none (NaN).
    double scale = 1.0;
    if (best.dof > 0)
      scale = weighted ? std::max(1.0, best.chi2 / best.dof) : best.chi2 / best.dof;
    else if (!weighted)
      scale = nan;
    if (lu.isInvertible()) {  // else some combination of a, b, c is undetermined: NaN
      const Eigen::MatrixXd cov = scale * lu.inverse();
      // cov is over f's order (b, c[, a]); store it over (a, b, c), a fixed at 0 when no offset.
      const int at[3] = {with_offset ? 2 : -1, 0, 1};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          best.covariance[3 * i + k] = at[i] < 0 || at[k] < 0 ? 0.0 : cov(at[i], at[k]);
    }
  }
  best.sa = std::sqrt(best.covariance[0]);
  best.sb = std::sqrt(best.covariance[4]);
  best.sc = std::sqrt(best.covariance[8]);
  return best;
}

}  // namespace drpack
