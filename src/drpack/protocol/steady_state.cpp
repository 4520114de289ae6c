#include "drpack/protocol/steady_state.hpp"

#include <cmath>

#include <fmt/format.h>

#include "drpack/protocol/specimen.hpp"

namespace drpack {

double porosity_below_platen(const SpecimenState& specimen, const Container& box, double solid_volume) {
  double top = box.lz, bottom = 0.0;
  for (const Wall& w : specimen.walls) {
    if (w.name == platen_wall) top = -w.offset;
    if (w.name == floor_wall) bottom = w.offset;
  }
  return 1.0 - solid_volume / (box.cross_section() * (top - bottom));
}

std::optional<double> platen_height(const SpecimenState& specimen) {
  for (const Wall& w : specimen.walls)
    if (w.name == platen_wall) return -w.offset;
  return std::nullopt;
}

StateMeasures measure_stage(const Engine& engine, const SpecimenState& s, const AnalysisSettings& analysis,
                            const Container& box, GrainSizes sizes, bool sphere) {
  std::optional<double> top = platen_height(s);
  if (!top) top = free_surface_level(engine.measure(s, {}).bed_height, sizes.d_max);
  return engine.measure(s, sums_request(analysis, box, sizes, sphere, top));
}

SteadyStateCriterion::SteadyStateCriterion(const SteadyStateSettings& s, const Container& box,
                                           std::optional<double> target_stress,
                                           const ParticleStore& particles, const AnalysisSettings& analysis)
    : s_(s),
      box_(box),
      target_stress_(target_stress),
      total_mass_(particles.total_mass()),
      sizes_(grain_sizes(particles.radius)),
      analysis_(analysis) {}

void SteadyStateCriterion::on_step(const SpecimenState& specimen) {
  if (!target_stress_) return;
  for (const Wall& w : specimen.walls)
    if (w.name == platen_wall) sum_stress_ += w.normal_stress();
  ++count_;
}

bool SteadyStateCriterion::resolved() const {
  // Least-squares slope of the core porosity over the window's checks.
  double mt = 0.0, mp = 0.0;
  for (const Point& p : history_) {
    mt += p.time / history_.size();
    mp += p.porosity / history_.size();
  }
  double sxx = 0.0, sxp = 0.0;
  for (const Point& p : history_) {
    sxx += (p.time - mt) * (p.time - mt);
    sxp += (p.time - mt) * (p.porosity - mp);
  }
  if (!(sxx > 0.0)) return false;
  const Point& now = history_.back();
  return std::fabs(sxp / sxx) * now.time < s_.resolved_fraction * now.standard_error;
}

bool SteadyStateCriterion::check(const SpecimenState& specimen, const Engine& engine) {
  const double t = specimen.time;
  const StateMeasures measures = measure_stage(engine, specimen, analysis_, box_, sizes_, false);
  const CoreMeasurement& core = measures.core;
  const double stress = count_ > 0 ? sum_stress_ / count_ : 0.0;
  sum_stress_ = 0.0;
  count_ = 0;
  history_.push_back({t, core.porosity.value, core.porosity.standard_error, stress});
  while (history_.size() > 1 && history_[1].time <= t - s_.window) history_.pop_front();
  if (t - history_.front().time < s_.window - 1e-12) return false;
  bool stress_held = true;
  if (target_stress_) {
    double mean_stress = 0.0;
    for (const Point& h : history_) mean_stress += h.stress / history_.size();
    stress_held = std::fabs(mean_stress - *target_stress_) <= s_.stress_tolerance * *target_stress_;
  }
  const bool quiet = measures.translational_kinetic_energy / total_mass_ <= s_.max_specific_kinetic_energy;
  return stress_held && quiet && resolved();
}

std::vector<double> SteadyStateCriterion::state() const {
  std::vector<double> st{sum_stress_, static_cast<double>(count_)};
  for (const Point& p : history_) st.insert(st.end(), {p.time, p.porosity, p.standard_error, p.stress});
  return st;
}

void SteadyStateCriterion::restore(std::span<const double> st) {
  sum_stress_ = st[0];
  count_ = static_cast<long>(st[1]);
  history_.clear();
  for (std::size_t k = 2; k + 3 < st.size(); k += 4)
    history_.push_back({st[k], st[k + 1], st[k + 2], st[k + 3]});
}

std::string SteadyStateCriterion::describe() const {
  std::string stress;
  if (target_stress_)
    stress = fmt::format(", mean platen stress within {:g} % of {:g} kPa", 100 * s_.stress_tolerance,
                         *target_stress_ / 1e3);
  return fmt::format(
      "core porosity trend over {:g} s x elapsed time < {:g} x its standard error{}, translational "
      "kinetic energy < {:g} J/kg",
      s_.window, s_.resolved_fraction, stress, s_.max_specific_kinetic_energy);
}

}  // namespace drpack
