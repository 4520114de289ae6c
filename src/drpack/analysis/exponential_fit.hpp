#pragma once
// y = a + b exp(c x) by nonlinear least squares (Eigen's Levenberg-Marquardt). The paper's
// n = a - b exp(-c mu) and CN = a' + b' exp(-c' mu) are this model with signs folded in.
#include <span>

namespace drpack {

struct ExponentialFit {
  double a = 0.0, b = 0.0, c = 0.0;
  double r2 = 0.0;  // coefficient of determination
  double rms = 0.0;
  bool converged = false;

  double operator()(double x) const;
  // The x where the model gives y; throws InputError("porosity") when y is out of its range.
  double inverse(double y) const;
};

// with_offset = false fixes a = 0 (y = b exp(c x)).
ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> y,
                               bool with_offset = true);

}  // namespace drpack
