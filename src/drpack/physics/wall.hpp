#pragma once
// Walls. A plane wall is the half-space boundary {x : normal . x = offset} with the normal
// pointing into the domain; it moves only along its normal. A cylindrical wall is the inside of a
// vertical cylinder (a mould), fixed; its `normal` and `offset` are unused. How a wall moves is a WallMotion:
// fixed, constant velocity, a prescribed function of time, or a controller (the servo platen)
// that reads the force the particles put on the wall. All go through the same contact law.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "drpack/core/vec3.hpp"
#include "drpack/physics/contact_geometry.hpp"
#include "drpack/physics/contact_law.hpp"

namespace drpack {

struct Wall;

class WallMotion {
 public:
  virtual ~WallMotion() = default;
  // Moves the wall to time t_new (one step of size dt after its current time); sets offset and
  // velocity. Controllers read wall.force, wall.contacts and wall.velocity_response from the last
  // force evaluation.
  virtual void advance(Wall& wall, double t_new, double dt) const = 0;
  // The normal force this motion presses the wall on the bed with (a servo's target stress over
  // the wall's area, a dead load's weight), N; 0 for a motion that is prescribed (a vibrating floor).
  virtual double held_load(const Wall&) const { return 0.0; }
};

enum class WallShape : std::uint8_t { plane, cylinder };

struct Wall {
  std::string name;
  WallShape shape = WallShape::plane;
  Vec3 normal{0, 0, 1};   // unit, into the domain
  double offset = 0.0;    // plane position along the normal, m
  Vec3 axis{};            // a cylinder's axis passes through (axis.x, axis.y), m
  double radius = 0.0;    // a cylinder's, m
  double velocity = 0.0;  // along the normal, m/s
  ContactLaw law;
  std::shared_ptr<const WallMotion> motion;  // null: fixed
  Vec3 force{};                              // total force of the particles on the wall, last step
  int contacts = 0;                          // particles touching it, last step
  // How much the normal force of its contacts changes in one step per unit normal speed of the
  // wall: the sum over them of (dF_n/d delta dt + eta_n), N s/m, last step. A controller that
  // divides by it cannot overshoot in one step whatever the grains under it weigh.
  double velocity_response = 0.0;
  double area = 0.0;  // loaded area, m2, for stresses (0 when not needed)

  // Normal stress the particles put on a plane wall (compression positive).
  double normal_stress() const { return area > 0.0 ? -dot(force, normal) / area : 0.0; }
  // Distance from x to the wall's surface, positive on the domain's side.
  double gap(const Vec3& x) const {
    if (shape == WallShape::cylinder) return radius - std::hypot(x.x - axis.x, x.y - axis.y);
    return dot(normal, x) - offset;
  }
  ContactGeometry contact(const Vec3& x, double r) const {
    if (shape == WallShape::cylinder) return sphere_in_cylinder(x, r, axis, radius);
    return sphere_plane(x, r, normal, offset);
  }
};

// Moves at a constant velocity along the normal.
class ConstantVelocityMotion final : public WallMotion {
 public:
  explicit ConstantVelocityMotion(double velocity) : velocity_(velocity) {}
  void advance(Wall& wall, double t_new, double dt) const override;

 private:
  double velocity_;
};

// offset(t) = base + amplitude sin(2 pi frequency (t - t0)): the vibration table.
class SinusoidalMotion final : public WallMotion {
 public:
  SinusoidalMotion(double base_offset, double amplitude, double frequency, double start_time);
  void advance(Wall& wall, double t_new, double dt) const override;

 private:
  double base_, amplitude_, omega_, t0_;
};

}  // namespace drpack
