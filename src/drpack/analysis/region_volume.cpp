#include "drpack/analysis/region_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "drpack/core/units.hpp"

namespace drpack {

double Box3::volume() const { return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); }

bool Box3::contains(const Vec3& p) const {
  for (int axis = 0; axis < 3; ++axis)
    if (p[axis] < lo[axis] || !(p[axis] < hi[axis])) return false;
  return true;
}

namespace {

double ball_volume(double r) { return 4.0 / 3.0 * units::pi * r * r * r; }

// Coordinates below are relative to the sphere's centre.

// The part of the ball below the plane u = t: a cap, written with the cap height so it is exact at the poles.
double ball_below(double t, double r) {
  const double h = std::clamp(t + r, 0.0, 2.0 * r);
  return units::pi * h * h * (3.0 * r - h) / 3.0;
}

double ball_slab(double lo, double hi, double r) {
  // A slab that holds a pole is one cap, taken from that pole so that a thin cap keeps its digits.
  if (hi >= r) return ball_below(-lo, r);
  if (lo <= -r) return ball_below(hi, r);
  return ball_below(hi, r) - ball_below(lo, r);
}

struct Rect {
  double x0, x1, y0, y1;
};

// Tanh-sinh nodes on [-1, 1] at the finest step 1/64, kept as distances from the end so that nodes near
// it keep their digits. t <= 3.5 reaches weights below 1e-20.
constexpr int finest = 64;
constexpr int nodes = 224;

struct TanhSinh {
  std::array<double, nodes + 1> gap{}, weight{};
  TanhSinh() {
    for (int k = 0; k <= nodes; ++k) {
      const double t = static_cast<double>(k) / finest;
      const double s = 0.5 * units::pi * std::sinh(t);
      gap[k] = std::exp(-s) / std::cosh(s);
      weight[k] = 0.5 * units::pi * std::cosh(t) / (std::cosh(s) * std::cosh(s));
    }
  }
};

const TanhSinh& tanh_sinh() {
  static const TanhSinh table;
  return table;
}

// The integrand's only non-smooth points are the ends, so the double-exponential rule converges
// quadratically with level; stop once a halving of the step changes the sum by less than tol.
template <class F>
double integrate(const F& f, double a, double b, double tol) {
  const TanhSinh& ts = tanh_sinh();
  const double half = 0.5 * (b - a);
  const auto both_ends = [&](int k) {
    return ts.weight[k] * (f(a + half * ts.gap[k]) + f(b - half * ts.gap[k]));
  };
  double sum = ts.weight[0] * f(a + half);
  for (int k = finest; k <= nodes; k += finest) sum += both_ends(k);
  double estimate = half * sum;
  for (int stride = finest / 2; stride >= 1; stride /= 2) {
    for (int k = stride; k <= nodes; k += 2 * stride) sum += both_ends(k);
    const double next = half * sum * stride / finest;
    const bool done = stride <= finest / 8 && std::abs(next - estimate) <= tol;
    estimate = next;
    if (done) break;
  }
  return estimate;
}

// The part of the ball in the quadrant x >= a, y >= b (both axes across the ball, the third not
// cut), in closed form for a, b >= 0: V = int_a^c [pi/2 (r^2 - x^2) - b sqrt(c^2 - x^2)
// - (r^2 - x^2) asin(b / sqrt(r^2 - x^2))] dx, c^2 = r^2 - b^2. The last term, by parts, leaves
// b int [(x^2 - 2 r^2)/3 + 2 r^4 / (3 (r^2 - x^2))] / sqrt(c^2 - x^2) dx, whose pieces are
// elementary. A negative bound reflects to a positive one: the half-space less the quadrant beyond.
double ball_beyond_corner(double a, double b, double r) {
  if (a < 0.0) return ball_below(-b, r) - ball_beyond_corner(-a, b, r);  // ball_below(-b): y >= b
  if (b < 0.0) return ball_below(-a, r) - ball_beyond_corner(a, -b, r);
  if (a * a + b * b >= r * r) return 0.0;
  const double r2 = r * r, c2 = (r - b) * (r + b), c = std::sqrt(c2);
  const double s = std::sqrt(std::max(0.0, (c - a) * (c + a)));  // sqrt(c^2 - a^2)
  const double asin_a = std::atan2(a, s);                        // asin(a / c)
  const double v_c = r2 * c - c * c2 / 3.0, v_a = r2 * a - a * a * a / 3.0;
  const double slab = 0.5 * units::pi * (v_c - v_a);
  const double sqrt_part = -0.5 * b * (c2 * (0.5 * units::pi - asin_a) - a * s);
  const double u_a = std::atan2(b, s);  // asin(b / sqrt(r^2 - a^2)): sqrt(r^2 - a^2 - b^2) = s
  const double ends = -(v_c * 0.5 * units::pi - v_a * u_a);
  // b x the antiderivative's change from a to c; the atan term's b / (r b) is written out.
  const double x2_part = 0.5 * (c2 * (0.5 * units::pi - asin_a) + a * s);
  const double one_part = 0.5 * units::pi - asin_a;
  const double atan_part = 0.5 * units::pi - std::atan2(a * b, r * s);
  const double parts = b * (x2_part - 2.0 * r2 * one_part) / 3.0 + 2.0 * r2 * r / 3.0 * atan_part;
  return slab + sqrt_part + ends + parts;
}

// A ball cut along two axes only (an edge of the box): the rectangle's four quadrants, added and
// taken away.
double ball_in_rectangle(const Rect& q, double r) {
  return ball_beyond_corner(q.x0, q.y0, r) - ball_beyond_corner(q.x1, q.y0, r) -
         ball_beyond_corner(q.x0, q.y1, r) + ball_beyond_corner(q.x1, q.y1, r);
}

// The integral of sqrt(C^2 - z^2) from 0 to z (|z| <= C), the asin written as an atan2 so that it
// holds at z = C.
double root_integral(double z, double c2) {
  const double s = std::sqrt(std::max(0.0, c2 - z * z));
  return 0.5 * (z * s + c2 * std::atan2(z, s));
}

// An antiderivative of (r^2 - z^2) asin(b / sqrt(r^2 - z^2)) for b >= 0, 0 <= z <= sqrt(r^2 - b^2),
// by parts as in ball_beyond_corner: (r^2 z - z^3/3) asin(.) - b int [(z^2 - 2 r^2)/3
// + 2 r^4 / (3 (r^2 - z^2))] / sqrt(c^2 - z^2) dz with c^2 = r^2 - b^2.
double asin_weight_integral(double z, double b, double r) {
  const double r2 = r * r, c2 = (r - b) * (r + b);
  const double s = std::sqrt(std::max(0.0, c2 - z * z));
  const double v = r2 * z - z * z * z / 3.0;
  const double asin_z = std::atan2(z, s);  // asin(z / c)
  const double z2_part = 0.5 * (c2 * asin_z - z * s);
  return v * std::atan2(b, s) - b * (z2_part - 2.0 * r2 * asin_z) / 3.0 -
         2.0 * r2 * r / 3.0 * std::atan2(z * b, r * s);
}

// The part of the ball in the octant x >= a, y >= b, z >= c: the quadrant x >= a, y >= b of each
// slice's disk, 1/2 rho^2 (pi/2 - asin(b/rho) - asin(a/rho)) - 1/2 (b sqrt(rho^2 - b^2)
// + a sqrt(rho^2 - a^2)) + a b, integrated in closed form from c to where the disk leaves the
// vertex (a, b). A negative bound reflects to a positive one, as in ball_beyond_corner.
double ball_beyond_vertex(double a, double b, double c, double r) {
  if (a < 0.0) return ball_beyond_corner(b, c, r) - ball_beyond_vertex(-a, b, c, r);
  if (b < 0.0) return ball_beyond_corner(a, c, r) - ball_beyond_vertex(a, -b, c, r);
  if (c < 0.0) return ball_beyond_corner(a, b, r) - ball_beyond_vertex(a, b, -c, r);
  if (a * a + b * b + c * c >= r * r) return 0.0;
  const double r2 = r * r, top = std::sqrt(std::max(0.0, r2 - a * a - b * b));
  const auto between = [&](const auto& f) { return f(top) - f(c); };
  const double rect = a * b * (top - c);
  const double walls = 0.5 * b * between([&](double z) { return root_integral(z, (r - b) * (r + b)); }) +
                       0.5 * a * between([&](double z) { return root_integral(z, (r - a) * (r + a)); });
  const double sector = 0.25 * units::pi * between([&](double z) { return r2 * z - z * z * z / 3.0; }) -
                        0.5 * between([&](double z) { return asin_weight_integral(z, b, r); }) -
                        0.5 * between([&](double z) { return asin_weight_integral(z, a, r); });
  return rect - walls + sector;
}

// A ball cut along all three axes: the box's eight vertices, added and taken away.
double ball_in_box(const Vec3& lo, const Vec3& hi, double r) {
  double v = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double x = k & 1 ? hi.x : lo.x, y = k & 2 ? hi.y : lo.y, z = k & 4 ? hi.z : lo.z;
    const bool odd = ((k & 1) + ((k >> 1) & 1) + ((k >> 2) & 1)) % 2 == 1;
    v += odd ? -ball_beyond_vertex(x, y, z, r) : ball_beyond_vertex(x, y, z, r);
  }
  return v;
}

// Area of the disk (radius a) whose centre is d from the centre of a circle of radius c, inside it.
double disk_in_circle_area(double a, double d, double c) {
  if (a <= 0.0 || d >= a + c) return 0.0;
  if (d <= std::fabs(c - a)) return units::pi * std::min(a, c) * std::min(a, c);
  const double alpha = std::acos(std::clamp((d * d + a * a - c * c) / (2.0 * d * a), -1.0, 1.0));
  const double gamma = std::acos(std::clamp((d * d + c * c - a * a) / (2.0 * d * c), -1.0, 1.0));
  const double k = (-d + a + c) * (d + a - c) * (d - a + c) * (d + a + c);
  return a * a * alpha + c * c * gamma - 0.5 * std::sqrt(std::max(0.0, k));
}

}  // namespace

double Cylinder3::volume() const { return units::pi * radius * radius * (z_hi - z_lo); }

double sphere_cylinder_volume(const Vec3& centre, double radius, const Cylinder3& cylinder) {
  const double r = radius, c = cylinder.radius;
  if (!(r > 0.0)) return 0.0;
  const double u_lo = std::max(cylinder.z_lo - centre.z, -r), u_hi = std::min(cylinder.z_hi - centre.z, r);
  if (!(u_hi > u_lo)) return 0.0;
  const double d = std::hypot(centre.x - cylinder.axis.x, centre.y - cylinder.axis.y);
  if (d + r <= c) return ball_slab(u_lo, u_hi, r);
  if (d - r >= c) return 0.0;
  const auto area = [&](double u) {
    return disk_in_circle_area(std::sqrt(std::max(0.0, (r - u) * (r + u))), d, c);
  };
  // The slice's circle touches the cylinder's where its radius is |c - d| or c + d: kinks of A(u).
  std::vector<double> u{u_lo, u_hi};
  for (double a : {std::fabs(c - d), c + d})
    if (a < r)
      for (double v : {-std::sqrt(r * r - a * a), std::sqrt(r * r - a * a)})
        if (v > u_lo && v < u_hi) u.push_back(v);
  std::sort(u.begin(), u.end());
  const double tol = 1e-15 * ball_volume(r);
  double v = 0.0;
  for (std::size_t i = 0; i + 1 < u.size(); ++i) v += integrate(area, u[i], u[i + 1], tol);
  return v;
}

double solid_volume_in_cylinder(std::span<const Vec3> positions, std::span<const double> radii,
                                const Cylinder3& cylinder) {
  double v = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i)
    v += sphere_cylinder_volume(positions[i], radii[i], cylinder);
  return v;
}

double sphere_box_volume(const Vec3& centre, double radius, const Box3& box) {
  const double r = radius;
  if (!(r > 0.0)) return 0.0;
  const Vec3 lo = box.lo - centre, hi = box.hi - centre;
  double gap2 = 0.0;  // squared distance from the centre to the box
  int cut_axes = 0, cut_axis = 0, uncut_axis = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double gap = std::max({lo[axis], -hi[axis], 0.0});
    gap2 += gap * gap;
    if (lo[axis] > -r || hi[axis] < r) {
      ++cut_axes;
      cut_axis = axis;
    } else {
      uncut_axis = axis;
    }
  }
  if (gap2 >= r * r) return 0.0;
  if (cut_axes == 0) return ball_volume(r);
  if (cut_axes == 1) return ball_slab(lo[cut_axis], hi[cut_axis], r);
  const auto clamp = [r](const Vec3& u) {
    return Vec3{std::clamp(u.x, -r, r), std::clamp(u.y, -r, r), std::clamp(u.z, -r, r)};
  };
  const Vec3 l = clamp(lo), h = clamp(hi);
  if (cut_axes == 2) {
    const int p = (uncut_axis + 1) % 3, q = (uncut_axis + 2) % 3;
    return ball_in_rectangle({l[p], h[p], l[q], h[q]}, r);
  }
  return ball_in_box(l, h, r);
}

double solid_volume_in_box(std::span<const Vec3> positions, std::span<const double> radii, const Box3& box) {
  double v = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) v += sphere_box_volume(positions[i], radii[i], box);
  return v;
}

}  // namespace drpack
