#pragma once
// The contact law of one contact type, whichever model its parameters name: the paper's linear
// spring-dashpot or Hertz-Mindlin. The engine and the walls hold this and never ask which.
#include <cmath>
#include <variant>

#include "drpack/physics/hertz_mindlin.hpp"
#include "drpack/physics/linear_spring_dashpot.hpp"

namespace drpack {

class ContactLaw {
 public:
  ContactLaw() : ContactLaw(ContactParams{}) {}
  explicit ContactLaw(const ContactParams& p) : law_(make(p)) {}

  const ContactParams& params() const {
    return std::visit([](const auto& l) -> const ContactParams& { return l.params(); }, law_);
  }
  // r_eff: R* of the contact (r_i r_j / (r_i + r_j), or r on a wall); see LinearSpringDashpot.
  ContactResult evaluate(const ContactGeometry& g, const Vec3& v_rel, double sqrt_m_eff, double r_eff,
                         Vec3& spring, double dt) const {
    return std::visit([&](const auto& l) { return l.evaluate(g, v_rel, sqrt_m_eff, r_eff, spring, dt); },
                      law_);
  }
  void evaluate(ContactBatch& b, double dt, double overlap_limit) const {
    std::visit([&](const auto& l) { l.evaluate(b, dt, overlap_limit); }, law_);
  }
  // f(law) with the law as its own type: a loop over many contacts asks which law once, not per
  // contact (the wall loop: its per-contact dispatch was most of its cost).
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), law_);
  }
  // Energy in the normal spring at this overlap, J; its stiffness there (dF/d delta), N/m; and
  // its normal dashpot eta_n for the contact's sqrt(m*), N s/m.
  double elastic_energy(double overlap, double r_eff) const;
  double normal_stiffness(double overlap, double r_eff) const;
  double normal_damping(double overlap, double sqrt_m_eff, double r_eff) const;
  // The overlap at which the normal spring alone carries `force` (a contact at rest), m.
  double static_overlap(double force, double r_eff) const;

 private:
  static std::variant<LinearSpringDashpot, HertzMindlin> make(const ContactParams& p) {
    if (p.model == ContactModel::hertz_mindlin) return HertzMindlin(p);
    return LinearSpringDashpot(p);
  }
  std::variant<LinearSpringDashpot, HertzMindlin> law_;
};

inline double ContactLaw::elastic_energy(double overlap, double r_eff) const {
  if (const auto* h = std::get_if<HertzMindlin>(&law_)) return h->elastic_energy(overlap, r_eff);
  return 0.5 * params().normal_stiffness * overlap * overlap;
}

inline double ContactLaw::normal_stiffness(double overlap, double r_eff) const {
  return std::visit([&](const auto& l) { return l.normal_stiffness(overlap, r_eff); }, law_);
}

inline double ContactLaw::static_overlap(double force, double r_eff) const {
  if (const auto* h = std::get_if<HertzMindlin>(&law_))  // F = 4/3 E* sqrt(R*) delta^(3/2)
    return std::cbrt(std::pow(0.75 * force / (h->params().effective_youngs_modulus * std::sqrt(r_eff)), 2.0));
  return force / params().normal_stiffness;
}

inline double ContactLaw::normal_damping(double overlap, double sqrt_m_eff, double r_eff) const {
  return std::visit([&](const auto& l) { return l.normal_damping(overlap, sqrt_m_eff, r_eff); }, law_);
}

}  // namespace drpack
