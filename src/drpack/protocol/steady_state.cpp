#include "drpack/protocol/steady_state.hpp"

#include <cmath>

#include <fmt/format.h>

#include "drpack/protocol/specimen.hpp"

namespace drpack {

double porosity_below_platen(const System& system, const Container& box, double solid_volume) {
  double top = box.lz, bottom = 0.0;
  for (const Wall& w : system.walls) {
    if (w.name == platen_wall) top = -w.offset;
    if (w.name == floor_wall) bottom = w.offset;
  }
  return 1.0 - solid_volume / (box.lx * box.ly * (top - bottom));
}

SteadyStateCriterion::SteadyStateCriterion(const SteadyStateSettings& s, const Container& box,
                                           double target_stress, const ParticleStore& particles)
    : s_(s),
      box_(box),
      target_stress_(target_stress),
      solid_volume_(particles.solid_volume()),
      total_mass_(particles.total_mass()) {}

void SteadyStateCriterion::on_step(const System& system) {
  sum_porosity_ += porosity_below_platen(system, box_, solid_volume_);
  for (const Wall& w : system.walls)
    if (w.name == platen_wall) sum_stress_ += w.normal_stress();
  ++count_;
}

bool SteadyStateCriterion::check(const System& system) {
  if (count_ == 0) return false;
  last_porosity_ = sum_porosity_ / count_;
  last_stress_ = sum_stress_ / count_;
  sum_porosity_ = sum_stress_ = 0.0;
  count_ = 0;
  const double t = system.time();
  history_.push_back({t, last_porosity_, last_stress_});
  while (history_.size() > 1 && history_[1].time <= t - s_.window) history_.pop_front();
  if (t - history_.front().time < s_.window - 1e-12) return false;
  double mean_stress = 0.0;
  for (const Point& p : history_) mean_stress += p.stress / history_.size();
  const bool porosity_steady = std::fabs(last_porosity_ - history_.front().porosity) < s_.porosity_tolerance;
  const bool stress_held = std::fabs(mean_stress - target_stress_) <= s_.stress_tolerance * target_stress_;
  const bool quiet = system.translational_kinetic_energy() / total_mass_ <= s_.max_specific_kinetic_energy;
  return porosity_steady && stress_held && quiet;
}

std::vector<double> SteadyStateCriterion::state() const {
  std::vector<double> st{sum_porosity_, sum_stress_, static_cast<double>(count_), last_porosity_,
                         last_stress_};
  for (const Point& p : history_) st.insert(st.end(), {p.time, p.porosity, p.stress});
  return st;
}

void SteadyStateCriterion::restore(std::span<const double> st) {
  sum_porosity_ = st[0];
  sum_stress_ = st[1];
  count_ = static_cast<long>(st[2]);
  last_porosity_ = st[3];
  last_stress_ = st[4];
  history_.clear();
  for (std::size_t k = 5; k + 2 < st.size(); k += 3) history_.push_back({st[k], st[k + 1], st[k + 2]});
}

std::string SteadyStateCriterion::describe() const {
  return fmt::format(
      "bulk porosity changing by < {:g} over {:g} s, mean platen stress within {:g} % "
      "of {:g} kPa, translational kinetic energy < {:g} J/kg",
      s_.porosity_tolerance, s_.window, 100 * s_.stress_tolerance, target_stress_ / 1e3,
      s_.max_specific_kinetic_energy);
}

}  // namespace drpack
