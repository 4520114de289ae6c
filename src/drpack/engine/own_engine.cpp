#include "drpack/engine/own_engine.hpp"

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

void OwnEngine::bind(SpecimenState& specimen) {
  particle_rolling_ = RollingResistance(specimen.particle_law.params());  // QVC may have changed it
  if (&specimen == s_) return;
  s_ = &specimen;
  restore(specimen.contacts);
}

void OwnEngine::load(const SpecimenState& specimen) {
  // Loading and the reports only read the specimen; advance() binds it for writing.
  s_ = const_cast<SpecimenState*>(&specimen);
  particle_rolling_ = RollingResistance(specimen.particle_law.params());
  ContactHistory history = specimen.contacts;
  if (history.position_at_build.empty()) {  // no lists yet: built where the particles stand
    history = {};
    history.position_at_build = specimen.particles.position;
    for (const Wall& w : specimen.walls) history.wall_offset_at_build.push_back(w.offset);
  }
  restore(history);
}

void OwnEngine::require_bound(const SpecimenState& specimen) const {
  if (&specimen != s_ || pairs_.rows() != specimen.particles.size() ||
      wall_contacts_.size() != specimen.walls.size())
    throw SimulationError("this engine's lists are not for that specimen: advance, compute or load it first");
}

void OwnEngine::advance(SpecimenState& specimen, std::uint64_t steps) {
  bind(specimen);
  for (std::uint64_t k = 0; k < steps; ++k) step();
}

void OwnEngine::step() {
  kick_and_drift();
  for (Wall& w : s_->walls)
    if (w.motion) w.motion->advance(w, s_->time + s_->time_step, s_->time_step);
  if (needs_rebuild()) rebuild();
  forces(/*then_kick=*/true);
  s_->time += s_->time_step;
  ++s_->steps;
}

void OwnEngine::compute_forces(SpecimenState& specimen) {
  bind(specimen);
  if (needs_rebuild()) rebuild();
  forces(/*then_kick=*/false);
}

void OwnEngine::rebuild_neighbors(SpecimenState& specimen) {
  bind(specimen);
  rebuild();
}

void OwnEngine::store_history(SpecimenState& specimen) const {
  if (&specimen != s_) return;  // never advanced here: its history is still the one it holds
  specimen.contacts = history();
}

std::vector<ContactForce> contact_forces(const SpecimenState& specimen) {
  OwnEngine reader;
  reader.load(specimen);
  return reader.contact_forces(specimen);
}

double elastic_energy(const SpecimenState& specimen) {
  OwnEngine reader;
  reader.load(specimen);
  return reader.elastic_energy(specimen);
}

}  // namespace drpack
