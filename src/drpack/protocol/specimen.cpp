#include "drpack/protocol/specimen.hpp"

#include <cstring>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"

namespace drpack {

namespace {
Wall plane(const char* name, Vec3 normal, double offset, const ContactParams& p, double area) {
  Wall w;
  w.name = name;
  w.normal = normal;
  w.offset = offset;
  w.law = ContactLaw(p);
  w.area = area;
  return w;
}
}  // namespace

void apply_engine_settings(System& system, const EngineSettings& engine) {
  system.limits.max_overlap_fraction = engine.max_overlap_fraction;
  system.set_skin(engine.skin_dmin * 2.0 * system.particles.min_radius());
  system.set_wall_dashpot(wall_dashpot_timing(engine.backend));
  if (engine.time_step > 0.0)
    system.set_time_step(engine.time_step);
  else
    system.set_time_step_from_safety(engine.time_step_safety);
}

System make_container_system(ParticleStore particles, const Container& box, const Material& material,
                             const EngineSettings& engine) {
  System s;
  s.particles = std::move(particles);
  s.gravity = {0.0, 0.0, -material.gravity};
  s.set_particle_contact(material.particle_particle);
  const ContactParams& pw = material.particle_wall;
  const double floor_area = box.cross_section();
  for (const SideWall& side : box.side_walls()) {
    if (!side.cylinder) {
      s.walls.push_back(plane(side.name, side.normal, side.offset, pw, side.area));
      continue;
    }
    Wall w;
    w.name = side.name;
    w.shape = WallShape::cylinder;
    w.axis = side.axis;
    w.radius = side.radius;
    w.law = ContactLaw(pw);
    w.area = side.area;
    s.walls.push_back(std::move(w));
  }
  s.set_periodic_cell(box.periodic_cell());  // a cell without side walls: the layer continues
  s.walls.push_back(plane(floor_wall, {0, 0, 1}, 0.0, pw, floor_area));
  s.walls.push_back(plane(lid_wall, {0, 0, -1}, -box.lz, pw, floor_area));
  apply_engine_settings(s, engine);
  return s;
}

Wall* find_wall(System& system, const char* name) {
  for (Wall& w : system.walls)
    if (w.name == name) return &w;
  return nullptr;
}

}  // namespace drpack
