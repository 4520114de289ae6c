#pragma once
// y = a + b exp(c x) by nonlinear least squares (Eigen's Levenberg-Marquardt). The paper's
// n = a - b exp(-c mu) and CN = a' + b' exp(-c' mu) are this model with signs folded in.
#include <array>
#include <span>

namespace drpack {

struct ExponentialFit {
  double a = 0.0, b = 0.0, c = 0.0;
  double r2 = 0.0;   // coefficient of determination (of the plain residuals, even when weighted)
  double rms = 0.0;  // root mean square of the plain residuals, in y units
  bool converged = false;
  // Uncertainties, appended so that ExponentialFit{a, b, c} still works. fit_exponential fills
  // them; a curve built from its coefficients alone is taken as exact (all zero).
  double sa = 0.0, sb = 0.0, sc = 0.0;  // standard errors of a, b, c
  std::array<double, 9> covariance{};   // row-major 3x3 over (a, b, c)
  double chi2 = 0.0;                    // sum of squared residuals over sigma^2 (plain sum when unweighted)
  int dof = 0;                          // points - fitted parameters

  double operator()(double x) const;
  // The x where the model gives y; throws InputError("porosity") when y is out of its range.
  double inverse(double y) const;
  // Standard error of operator()(x), propagated from the covariance (delta method).
  double standard_error(double x) const;
  // Standard error of inverse(y), propagated from the covariance (delta method); throws as
  // inverse does.
  double inverse_standard_error(double y) const;
};

// with_offset = false fixes a = 0 (y = b exp(c x)); a then has zero variance.
ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> y, bool with_offset = true);

// Weighted by sigma, the standard error of each y: minimises chi2 = sum ((model - y) / sigma)^2.
// An empty sigma is the unweighted fit above, bit for bit. Throws InputError("fit") unless
// sigma has one finite, positive value per point. (Pass a named empty span, not a bare {}:
// fit_exponential(x, y, {}) picks the overload above with with_offset = false.)
ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> y,
                               std::span<const double> sigma, bool with_offset = true);

}  // namespace drpack
