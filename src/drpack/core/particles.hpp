#pragma once
// Particle storage, one array per field (structure of arrays): kernels stream only the fields
// they use. Contact laws, walls and integrators never own particle data; they receive this store.
#include <cstdint>
#include <vector>

#include "drpack/core/vec3.hpp"

namespace drpack {

struct ParticleStore {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;  // solid sphere: I = 2/5 m r^2
  std::vector<std::uint32_t> id;    // stable identity across reorderings and files

  // Every per-particle field, in the order state files store them. Reordering, reserving and the
  // state files visit this list, so a new field is added here and nowhere else.
  template <class Visit>
  void for_each_field(Visit&& visit) {
    visit_fields(*this, visit);
  }
  template <class Visit>
  void for_each_field(Visit&& visit) const {
    visit_fields(*this, visit);
  }

  std::size_t size() const { return radius.size(); }
  // Appends a solid sphere of the given density (kg/m3); returns its index.
  std::size_t add(const Vec3& pos, double sphere_radius, double density, const Vec3& vel = {});
  void reserve(std::size_t n);
  double total_mass() const;
  double solid_volume() const;
  double min_radius() const;
  double max_radius() const;

 private:
  template <class Store, class Visit>
  static void visit_fields(Store& s, Visit& visit) {
    visit(s.position), visit(s.velocity), visit(s.angular_velocity), visit(s.force), visit(s.torque);
    visit(s.radius), visit(s.mass), visit(s.inv_mass), visit(s.inv_inertia), visit(s.id);
  }
};

}  // namespace drpack
