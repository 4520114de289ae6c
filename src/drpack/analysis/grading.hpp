#pragma once
// A grading curve as a lab gives it: (sieve size, percent passing by mass). Sampling draws
// diameters so that the MASS distribution follows the curve: the number density is the mass
// density divided by d^3.
#include <string>
#include <vector>

#include "drpack/core/rng.hpp"

namespace drpack {

enum class GradingInterpolation { log_size, linear };

struct GradingPoint {
  double size;             // m
  double percent_passing;  // 0..100
};

struct GradingStats {
  double d10 = 0, d30 = 0, d50 = 0, d60 = 0;
  double cu = 0;  // d60 / d10
  double cc = 0;  // d30^2 / (d10 d60)
};

class Grading {
 public:
  // Validates: at least two points, sizes positive and increasing, passing non-decreasing from
  // 0 % at the first size to 100 % at the last. Errors name the point and the reason.
  Grading(std::vector<GradingPoint> points, GradingInterpolation interpolation,
          const std::string& field = "grading");

  double min_size() const { return points_.front().size; }
  double max_size() const { return points_.back().size; }
  const std::vector<GradingPoint>& points() const { return points_; }
  GradingInterpolation interpolation() const { return interpolation_; }

  double percent_passing(double size) const;
  double size_at_percent(double percent) const;  // d_x: the inverse of percent_passing
  GradingStats stats() const;

  // One diameter drawn from the number distribution that gives this mass distribution.
  double sample_diameter(Rng& rng) const;

 private:
  double number_weight(std::size_t segment) const;  // relative number of spheres in a segment
  std::vector<GradingPoint> points_;
  GradingInterpolation interpolation_;
  std::vector<double> cumulative_number_;  // normalised, one per segment end
};

// The curve a drawn sample actually has (percent passing by mass at each of its sizes).
struct SampleGrading {
  GradingStats stats;
  double max_gap_percent = 0;  // largest |sample - curve| in percent passing
};
SampleGrading compare_sample(const Grading& curve, std::vector<double> diameters);

// Reads "size_mm,percent_passing" CSV (a header line is allowed).
std::vector<GradingPoint> read_grading_csv(const std::string& path);

}  // namespace drpack
