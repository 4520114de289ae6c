#pragma once
// Everything drpack reports about one packing, computed from positions and radii alone, so it
// works on a specimen read from a file as well as on a running system.
#include <span>
#include <vector>

#include "drpack/analysis/coordination.hpp"
#include "drpack/analysis/measurement_sphere.hpp"

namespace drpack {

struct AnalysisSettings {
  Vec3 sphere_centre{0.05, 0.05, 0.0425};      // m (paper: 5, 5, 4.25 cm)
  double sphere_diameter_dmax = 4.5;           // the stated measurement sphere, x d_max
  std::vector<double> rev_diameters_dmax;      // the REV study, x d_max
  double cn_tolerance_dmin = 0.02;             // contact gap tolerance, x d_min
};

struct PackingAnalysis {
  SphereMeasurement primary;                   // the stated measurement sphere
  std::vector<SphereMeasurement> rev;          // one per REV diameter
  CoordinationStats coordination;              // centres inside the stated sphere
  CoordinationStats coordination_all;          // every particle
  CnSizeRelation cn_size;                      // centres inside the stated sphere
};

PackingAnalysis analyze_packing(std::span<const Vec3> positions, std::span<const double> radii,
                                const AnalysisSettings& settings);

// Porosity and mean CN in the stated sphere only: the cheap measurement used in time series.
SphereMeasurement measure_primary(std::span<const Vec3> positions, std::span<const double> radii,
                                  const AnalysisSettings& settings);

}  // namespace drpack
