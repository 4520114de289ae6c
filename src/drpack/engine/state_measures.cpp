#include "drpack/engine/state_measures.hpp"

#include <algorithm>
#include <limits>

#include "drpack/analysis/coordination.hpp"
#include "drpack/engine/specimen_state.hpp"

namespace drpack {

namespace {
enum Sum : std::size_t { translational, rotational, unbalanced, weight, packing };
}

PartSums part_sums(const ParticlePart& p, const PackingSumsRequest& request) {
  PartSums out;
  out.sums.assign(packing, 0.0);
  out.top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.owned; ++i) {
    out.sums[translational] += 0.5 * p.mass[i] * norm2(p.velocity[i]);
    out.sums[rotational] += 0.5 / p.inv_inertia[i] * norm2(p.angular_velocity[i]);
    out.sums[unbalanced] += norm(p.force[i] + p.weight_missing * p.mass[i]);
    out.sums[weight] += p.mass[i] * p.gravity;
    out.top = std::max(out.top, p.position[i].z + p.radius[i]);
  }
  std::vector<int> cn;
  if (request.sphere) {
    cn = contact_counts(p.position, p.radius, request.cn_tolerance, p.contact_cell);
    cn.resize(p.owned);
  }
  const std::vector<double> s = packing_sums(p.position.first(p.owned), p.radius.first(p.owned), cn, request);
  out.sums.insert(out.sums.end(), s.begin(), s.end());
  return out;
}

StateMeasures measures_from_sums(const PartSums& total, const PackingSumsRequest& request) {
  const std::vector<double>& s = total.sums;
  StateMeasures m;
  m.translational_kinetic_energy = s[translational];
  m.kinetic_energy = s[translational] + s[rotational];
  m.unbalanced_force_ratio = s[weight] > 0.0 ? s[unbalanced] / s[weight] : 0.0;
  m.bed_height = total.top;
  const std::span<const double> packed = std::span(s).subspan(packing);
  if (request.sphere) m.sphere = sphere_from_sums(packed, request);
  if (request.core) m.core = core_from_sums(packed, request);
  return m;
}

StateMeasures measure_particles(const SpecimenState& s, const PackingSumsRequest& request) {
  const ParticleStore& p = s.particles;
  const ParticlePart part{.position = p.position,
                          .radius = p.radius,
                          .owned = p.size(),
                          .contact_cell = request.cell,
                          .velocity = p.velocity,
                          .angular_velocity = p.angular_velocity,
                          .force = p.force,
                          .mass = p.mass,
                          .inv_inertia = p.inv_inertia,
                          .weight_missing = s.gravity,
                          .gravity = norm(s.gravity)};
  return measures_from_sums(part_sums(part, request), request);
}

}  // namespace drpack
