#pragma once
// Paper 3.3-3.4: the sweep of compactions over mu_c, the fits n = a - b exp(-c mu_c) and
// CN = a' + b' exp(-c' mu_c), and the closed loop that finds the mu_c giving a requested Dr.
#include <limits>
#include <span>
#include <vector>

#include "drpack/analysis/exponential_fit.hpp"
#include "drpack/analysis/relative_density.hpp"

namespace drpack {

struct CompactionPoint {
  double friction = 0.0;  // mu_c
  double porosity = 0.0;  // the porosity used for Dr
  double cn = 0.0;
  double porosity_standard_error = std::numeric_limits<double>::quiet_NaN();
};

// In the paper's sign convention: n = a - b exp(-c mu), CN = a' + b' exp(-c' mu).
struct PaperFit {
  double a = 0, b = 0, c = 0, r2 = 0;
};
PaperFit porosity_fit_in_paper_form(const ExponentialFit& f);  // a, b, c of n = a - b e^{-c mu}
PaperFit cn_fit_in_paper_form(const ExponentialFit& f);        // a', b', c' of CN = a' + b' e^{-c' mu}

struct CalibrationFits {
  ExponentialFit porosity;  // y = a + b exp(c mu)
  ExponentialFit cn;
};
// The porosity fit is weighted by the points' standard errors when every point has one (the
// coefficients' errors then come from them); the CN fit is unweighted.
CalibrationFits fit_sweep(std::span<const CompactionPoint> sweep);

// The first guess for a target porosity: the fit's inverse, clamped to the swept mu range.
// Throws InputError("target.dr") when the porosity is outside what the calibration covers.
double friction_from_fit(const CalibrationFits& fits, std::span<const CompactionPoint> sweep,
                         double target_porosity);

// The next mu_c of the closed loop from every measured point (sweep and earlier iterations):
// inside the tightest bracket (a point at or below the target porosity at a lower mu_c than one
// at or above it; the data may be non-monotonic), interpolated in the fit's own scale (g = fit
// inverse, which makes n(mu) nearly linear) and kept 10 % of the bracket away from its ends;
// without a bracket, the fit shifted by the last residual.
double next_friction(const CalibrationFits& fits, std::span<const CompactionPoint> measured,
                     double target_porosity);

}  // namespace drpack
