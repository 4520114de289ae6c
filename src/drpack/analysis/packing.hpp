#pragma once
// Everything drpack reports about one packing, computed from positions and radii alone, so it
// works on a specimen read from a file as well as on a running system.
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "drpack/analysis/coordination.hpp"
#include "drpack/analysis/core_porosity.hpp"
#include "drpack/analysis/measurement_sphere.hpp"
#include "drpack/analysis/packing_sums.hpp"
#include "drpack/analysis/porosity_profile.hpp"

namespace drpack {

struct AnalysisSettings {
  Vec3 sphere_centre{0.05, 0.05, 0.0425};  // m (paper: 5, 5, 4.25 cm)
  double sphere_diameter_dmax = 4.5;       // the stated measurement sphere, x d_max
  std::vector<double> rev_diameters_dmax;  // the REV study, x d_max
  double cn_tolerance_dmin = 0.02;         // contact gap tolerance, x d_min
  double core_margin_dmax = 1.0;           // core inset from walls, floor and top, x d_max
  double block_dmax = 1.5;                 // smallest side of the core's sub-blocks, x d_max
  double profile_layer_dmax = 0.25;        // profile layer thickness, x d_max
  int sphere_positions = 256;              // positions of the sphere for its reading's spread
};

// Where a specimen lies: its box, and the platen's height when one holds it (else the bed has a
// free surface, whose level is taken from the spheres).
struct SpecimenBounds {
  Container box;
  std::optional<double> platen;
};

struct PackingAnalysis {
  SphereMeasurement primary;    // the stated measurement sphere
  double primary_spread = 0.0;  // its reading's spread over positions 1 d_max inside
  CoreMeasurement core;
  std::vector<ProfileLayer> height_profile, wall_profile;
  std::vector<SphereMeasurement> rev;  // one per REV diameter
  CoordinationStats coordination;      // centres inside the stated sphere
  CoordinationStats coordination_all;  // every particle
  CnSizeRelation cn_size;              // centres inside the stated sphere
  double top = 0.0;                    // m: the platen, or the bed's highest point
  bool held_by_platen = false;
  double bulk_porosity = 1.0;     // the container below `top`
  double bulk_porosity_se = NAN;  // its standard error (bulk_standard_error); NaN in a round container
};

// `layout`: the core's sub-blocks; empty chooses them from this specimen (block_dmax). States of
// one loose bed pass the loose state's layout, so that their blocks can be paired.
PackingAnalysis analyze_packing(std::span<const Vec3> positions, std::span<const double> radii,
                                const AnalysisSettings& settings, const SpecimenBounds& bounds,
                                std::optional<BlockLayout> layout = std::nullopt);

// The core region of a specimen under these settings.
Box3 core_of(std::span<const Vec3> positions, std::span<const double> radii, const AnalysisSettings& settings,
             const SpecimenBounds& bounds);

// The core's porosity and its error alone (no contacts, no CN): cheap enough for every check of a
// stop criterion.
CoreMeasurement measure_core_porosity(std::span<const Vec3> positions, std::span<const double> radii,
                                      const AnalysisSettings& settings, const SpecimenBounds& bounds);

// The smallest and largest diameters, on which the settings' lengths are scaled.
struct GrainSizes {
  double d_min = 0.0, d_max = 0.0;
};
GrainSizes grain_sizes(std::span<const double> radii);

// What a sample or a check adds up (packing_sums.hpp): the stated sphere's reading with its CN
// when `sphere`, the core's porosity under a top at `core_top` (a platen's height, or a free
// surface's level) when there is one. A stage's grains do not change, so it takes `sizes` once.
PackingSumsRequest sums_request(const AnalysisSettings& settings, const Container& box, GrainSizes sizes,
                                bool sphere, std::optional<double> core_top);

// Porosity and mean CN in the stated sphere only: the cheap measurement used in time series.
SphereMeasurement measure_primary(std::span<const Vec3> positions, std::span<const double> radii,
                                  const AnalysisSettings& settings, const Container& box);

}  // namespace drpack
