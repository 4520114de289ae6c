#include "drpack/protocol/specimen.hpp"

#include <cstring>

#include <fmt/format.h>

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

void apply_engine_settings(SpecimenState& specimen, const EngineSettings& engine) {
  specimen.limits.max_overlap_fraction = engine.max_overlap_fraction;
  const double skin = engine.skin_dmin * 2.0 * specimen.particles.min_radius();
  if (!(skin > 0.0))
    throw InputError("engine.skin_dmin", fmt::format("must be positive, got {}", engine.skin_dmin));
  specimen.skin = skin;
  const DashpotTiming wall_dashpot = wall_dashpot_timing(engine.backend);
  if (engine.time_step > 0.0)
    set_time_step(specimen, engine.time_step, wall_dashpot);
  else
    set_time_step_from_safety(specimen, engine.time_step_safety, wall_dashpot);
}

SpecimenState make_container_specimen(ParticleStore particles, const Container& box, const Material& material,
                                      const EngineSettings& engine) {
  SpecimenState s;
  s.particles = std::move(particles);
  s.gravity = {0.0, 0.0, -material.gravity};
  s.particle_law = ContactLaw(material.particle_particle);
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
  s.cell = box.periodic_cell();  // a cell without side walls: the layer continues
  s.walls.push_back(plane(floor_wall, {0, 0, 1}, 0.0, pw, floor_area));
  s.walls.push_back(plane(lid_wall, {0, 0, -1}, -box.lz, pw, floor_area));
  apply_engine_settings(s, engine);
  return s;
}

Wall* find_wall(SpecimenState& specimen, const char* name) {
  for (Wall& w : specimen.walls)
    if (w.name == name) return &w;
  return nullptr;
}

}  // namespace drpack
