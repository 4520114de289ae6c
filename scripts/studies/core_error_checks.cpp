// The checks of the core porosity's standard error in docs/RESULTS.md ("How good is the error
// estimate?"). scripts/build.sh builds it (scripts/CMakeLists.txt):
//   build/core_error_checks lattice        the estimator on a packing of known variance
//   build/core_error_checks subcores bench/data/u153_full_settled.csv 0.1
//                                          sub-cores of a bed (CSV x,y,z,r; box side m)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "drpack/analysis/core_porosity.hpp"
#include "drpack/core/rng.hpp"

using namespace drpack;

namespace {

// Touching unit spheres on a cubic lattice, each site filled with probability q: the variance of
// the region's porosity is q (1 - q) sum v_i^2 / V^2. Prints estimated / known for block sides.
void lattice() {
  const Box3 region{{0.3, 0.2, 0.1}, {12.3, 12.2, 12.1}};
  std::vector<Vec3> sites;
  std::vector<double> part;
  for (int i = -1; i <= 14; ++i)
    for (int j = -1; j <= 14; ++j)
      for (int k = -1; k <= 14; ++k) {
        const Vec3 c{i + 0.5, j + 0.5, k + 0.5};
        if (const double v = sphere_box_volume(c, 0.5, region); v > 0) sites.push_back(c), part.push_back(v);
      }
  const double q = 0.55;
  double known = 0;
  for (double v : part) known += q * (1 - q) * v * v / (region.volume() * region.volume());
  for (double side : {2.0, 3.0, 4.0, 6.0}) {
    const BlockLayout layout = block_layout(region, side);
    Rng rng(11);
    double se2 = 0;
    const int sets = 300;
    for (int s = 0; s < sets; ++s) {
      std::vector<Vec3> x;
      for (const Vec3& c : sites)
        if (rng.uniform() < q) x.push_back(c);
      const std::vector<double> r(x.size(), 0.5);
      const double se = measure_core(x, r, {}, region, layout).porosity.standard_error;
      se2 += se * se / sets;
    }
    std::printf("blocks %.0f diameters (%d): estimated / known variance %.3f\n", side, layout.count(),
                se2 / known);
  }
}

// The core (margin 1 d_max, free surface) cut into sub-cores: their scatter against their own errors.
void subcores(const char* path, double side) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<Vec3> x;
  std::vector<double> r;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double a, b, c, d;
    if (row >> a >> b >> c >> d) x.push_back({a, b, c}), r.push_back(d);
  }
  double d_max = 0;
  for (double v : r) d_max = std::max(d_max, 2 * v);
  const Box3 core = core_region({side, side, 1.0}, free_surface_level(x, r), d_max);
  for (int split : {2, 3}) {
    std::vector<double> values, errors;
    const Vec3 size{(core.hi.x - core.lo.x) / split, (core.hi.y - core.lo.y) / split,
                    (core.hi.z - core.lo.z) / 2};
    for (int i = 0; i < split; ++i)
      for (int j = 0; j < split; ++j)
        for (int k = 0; k < 2; ++k) {
          const Vec3 lo = core.lo + Vec3{i * size.x, j * size.y, k * size.z};
          const Box3 b{lo, lo + size};
          const CoreMeasurement m = measure_core(x, r, {}, b, block_layout(b, 2 * d_max));
          values.push_back(m.porosity.value);
          errors.push_back(m.porosity.standard_error);
        }
    double mean = 0, ss = 0, e2 = 0;
    for (double v : values) mean += v / values.size();
    for (double v : values) ss += (v - mean) * (v - mean);
    for (double e : errors) e2 += e * e / errors.size();
    const double sd = std::sqrt(ss / (values.size() - 1));
    std::printf("%zu sub-cores: scatter %.5f, their own errors (rms) %.5f, ratio %.2f\n", values.size(), sd,
                std::sqrt(e2), sd / std::sqrt(e2));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "lattice") == 0) return lattice(), 0;
  if (argc == 4 && std::strcmp(argv[1], "subcores") == 0) return subcores(argv[2], std::atof(argv[3])), 0;
  std::fprintf(stderr, "usage: %s lattice | subcores BED.csv BOX_SIDE_M\n", argv[0]);
  return 2;
}
