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
  if (box.is_cylinder()) {
    Wall mould;
    mould.name = mould_wall;
    mould.shape = WallShape::cylinder;
    mould.axis = box.axis();
    mould.radius = box.radius();
    mould.law = ContactLaw(pw);
    mould.area = 2.0 * units::pi * box.radius() * box.lz;
    s.walls.push_back(std::move(mould));
  } else if (box.is_periodic()) {
    s.set_periodic_cell(box.periodic_cell());  // no side walls: the layer continues
  } else {
    s.walls.push_back(plane("x-", {1, 0, 0}, 0.0, pw, box.ly * box.lz));
    s.walls.push_back(plane("x+", {-1, 0, 0}, -box.lx, pw, box.ly * box.lz));
    s.walls.push_back(plane("y-", {0, 1, 0}, 0.0, pw, box.lx * box.lz));
    s.walls.push_back(plane("y+", {0, -1, 0}, -box.ly, pw, box.lx * box.lz));
  }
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
