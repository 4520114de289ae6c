#!/usr/bin/env bash
# The closed form for a sphere cut by a box along all three axes (bac08e8) against the tanh-sinh
# quadrature it replaced (the region_volume.cpp of 5da7034, compiled beside it under another
# namespace): 200 000 random boxes about a unit ball, including boxes with a face through the
# centre or at a pole and boxes 1e-9 thin; prints the largest difference as a fraction of the ball
# (docs/PERFORMANCE.md). Needs the git history.
#   scripts/studies/compare_vertex_closed_form.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git show 5da7034:src/drpack/analysis/region_volume.cpp >"$work/old.cpp"
python3 - "$work/old.cpp" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read().replace("namespace drpack {", "namespace drpack_old {\nusing drpack::Vec3; using drpack::Box3;\n"
                           "namespace units = drpack::units;", 1).replace("}  // namespace drpack\n", "}  // namespace drpack_old\n")
# Keep only sphere_box_volume and what it needs: the box's and the cylinder's own functions stay drpack's.
a, b = s.index("double Box3::volume()"), s.index("namespace {")
s = s[:a] + s[b:]
a, b = s.index("double Cylinder3::volume()"), s.index("double sphere_box_volume(")
s = s[:a] + s[b:]
a, b = s.index("double solid_volume_in_box("), s.index("}  // namespace drpack_old")
open(p, "w").write(s[:a] + s[b:])
PY
cat >"$work/main.cpp" <<'CPP'
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "drpack/analysis/region_volume.hpp"
namespace drpack_old {
double sphere_box_volume(const drpack::Vec3&, double, const drpack::Box3&);
}
int main() {
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> u(-1.3, 1.3), side(0.01, 2.5);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    drpack::Vec3 lo{u(g), u(g), u(g)};
    if (k % 3 == 0 && u(g) > 0) lo.z = 0.0;   // a face through the centre
    if (k % 5 == 0 && u(g) > 0) lo.x = -1.0;  // a face at a pole
    drpack::Vec3 hi{lo.x + side(g), lo.y + side(g), lo.z + side(g)};
    if (k % 7 == 0) hi.y = lo.y + 1e-9;  // a thin slab
    const drpack::Box3 box{lo, hi};
    const double d = std::fabs(drpack::sphere_box_volume({0, 0, 0}, 1.0, box) -
                               drpack_old::sphere_box_volume({0, 0, 0}, 1.0, box));
    worst = std::max(worst, d / (4.0 / 3.0 * M_PI));
  }
  std::printf("200000 boxes: largest difference %.3g of the ball\n", worst);
}
CPP
g++ -O2 -std=c++20 -Isrc "$work/main.cpp" "$work/old.cpp" src/drpack/analysis/region_volume.cpp -o "$work/compare"
"$work/compare"
