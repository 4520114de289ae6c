#include "drpack/protocol/specimen_stresses.hpp"

#include <cmath>

#include "drpack/core/units.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

namespace {
void add_outer(SymmetricTensor& t, const Vec3& a, const Vec3& b, double scale) {
  // The symmetric part of a (x) b: a torque-free contact set makes the tensor symmetric anyway.
  t.xx += scale * a.x * b.x;
  t.yy += scale * a.y * b.y;
  t.zz += scale * a.z * b.z;
  t.xy += scale * 0.5 * (a.x * b.y + a.y * b.x);
  t.xz += scale * 0.5 * (a.x * b.z + a.z * b.x);
  t.yz += scale * 0.5 * (a.y * b.z + a.z * b.y);
}
}  // namespace

SpecimenStresses measure_specimen_stresses(const SpecimenState& specimen, const Container& box, double top) {
  SpecimenStresses st;
  const double volume = box.cross_section() * top;
  double side_force = 0.0, side_area = 0.0, vertical = 0.0, floor = 0.0;
  const std::vector<ContactForce> contacts = contact_forces(specimen);
  for (const ContactForce& c : contacts) {
    add_outer(st.stress, c.branch, c.force, -1.0 / volume);
    if (c.wall < 0) {
      add_outer(st.fabric, c.branch, c.branch, 1.0 / norm2(c.branch));
      ++st.particle_contacts;
    }
  }
  if (st.particle_contacts > 0) {
    const double n = static_cast<double>(st.particle_contacts);
    for (double* f :
         {&st.fabric.xx, &st.fabric.yy, &st.fabric.zz, &st.fabric.xy, &st.fabric.xz, &st.fabric.yz})
      *f /= n;
  }
  // Wall stresses from the same contact forces (the particles push the walls by minus them), each
  // along its contact's normal into the wall: the branch's direction, also on a curved wall.
  std::vector<double> push(specimen.walls.size());  // into the wall: > 0
  for (const ContactForce& c : contacts)
    if (c.wall >= 0) push[c.wall] -= dot(c.force, c.branch) / norm(c.branch);
  for (std::size_t w = 0; w < specimen.walls.size(); ++w) {
    const Wall& wall = specimen.walls[w];
    if (wall.name == platen_wall) vertical = push[w] / box.cross_section();
    if (wall.name == floor_wall) floor = push[w] / box.cross_section();
    if (wall.shape == WallShape::cylinder) {
      side_force += push[w];
      side_area += 2.0 * units::pi * wall.radius * top;
    } else if (wall.normal.z == 0.0) {
      side_force += push[w];
      side_area += (wall.normal.x != 0.0 ? box.ly : box.lx) * top;
    }
  }
  st.vertical_wall_stress = vertical > 0.0 ? vertical : floor;
  st.lateral_wall_stress = side_area > 0.0 ? side_force / side_area : 0.0;
  st.k0 = st.vertical_wall_stress > 0.0 ? st.lateral_wall_stress / st.vertical_wall_stress : NAN;
  if (!box.has_side_walls())  // a periodic cell: the mean horizontal stress over the vertical, in the
                              // specimen
    st.k0 = st.stress.zz > 0.0 ? 0.5 * (st.stress.xx + st.stress.yy) / st.stress.zz : NAN;
  return st;
}

}  // namespace drpack
