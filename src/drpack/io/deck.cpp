#include "drpack/io/deck.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/io/deck_writers.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

std::optional<DeckFormat> parse_deck_format(const std::string& name) {
  if (name == "lammps-deck") return DeckFormat::lammps;
  if (name == "liggghts-deck") return DeckFormat::liggghts;
  if (name == "yade-script") return DeckFormat::yade;
  if (name == "pfc") return DeckFormat::pfc;
  return std::nullopt;
}

const char* deck_format_name(DeckFormat f) {
  switch (f) {
    case DeckFormat::lammps:
      return "lammps-deck";
    case DeckFormat::liggghts:
      return "liggghts-deck";
    case DeckFormat::yade:
      return "yade-script";
    case DeckFormat::pfc:
      return "pfc";
  }
  return "";
}

Deck deck_of_state(const SpecimenState& state, const Container& box, double density,
                   const std::string& source) {
  Deck d;
  const ParticleStore& p = state.particles;
  d.specimen.position = p.position;
  d.specimen.radius = p.radius;
  d.specimen.velocity = p.velocity;
  d.specimen.angular_velocity = p.angular_velocity;
  d.specimen.density = density;
  d.specimen.box = box;
  d.particle = state.particle_law.params();
  d.gravity = -state.gravity.z;
  // The peers evaluate every dashpot half a step late (velocity Verlet): their stable step is the
  // lagged one, below the step drpack's centred wall dashpots allow.
  d.time_step =
      std::min(state.time_step, default_time_step_safety(DashpotTiming::lagged) * critical_time_step(state));
  d.source = source;
  for (const Wall& w : state.walls)
    if (w.name != platen_wall) d.wall = w.law.params();
  // The stress the platen carries in this state: the forces of the state itself, on a copy so
  // that the springs of the state are left as they are.
  const auto platen = std::find_if(state.walls.begin(), state.walls.end(),
                                   [](const Wall& w) { return w.name == platen_wall; });
  if (platen != state.walls.end()) {
    SpecimenState s = state;
    OwnEngine().compute_forces(s);
    const Wall& w = s.walls[static_cast<std::size_t>(platen - state.walls.begin())];
    d.platen = DeckPlaten{-w.offset, -dot(w.force, w.normal) / box.cross_section()};
    // Room above the platen for it to move: codes with fixed box bounds lose what leaves them.
    const double d_max = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());
    d.specimen.box.lz = std::max(box.lz, d.platen->height + 2.0 * d_max);
  }
  return d;
}

std::string deck_unsupported(const Deck& deck, DeckFormat format) {
  const bool lammps_family = format == DeckFormat::lammps || format == DeckFormat::liggghts;
  if (deck.specimen.box.shape->round() && !lammps_family)
    return "the LAMMPS and LIGGGHTS decks rebuild a cylindrical mould, this one a box only (export the "
           "particles as csv or yade and add the mould in the code's own terms)";
  if (deck.specimen.box.periodic_cell().active() && !lammps_family)
    return "the LAMMPS and LIGGGHTS decks rebuild a periodic cell, this one a walled box only (export the "
           "particles as csv or yade and set the code's periodic cell)";
  for (const ContactParams* p : {&deck.particle, &deck.wall}) {
    if (p->model != ContactModel::linear)
      return "the decks write the linear spring-dashpot law only; this state uses Hertz-Mindlin";
    if (p->rolling_friction > 0.0) return "the decks do not map rolling resistance; this state has it";
  }
  return {};
}

std::string write_deck(const std::string& dir, const Deck& deck, DeckFormat format) {
  if (const std::string why = deck_unsupported(deck, format); !why.empty()) throw InputError("deck", why);
  std::filesystem::create_directories(dir);
  switch (format) {
    case DeckFormat::lammps:
      return deck::write_lammps(dir, deck);
    case DeckFormat::liggghts:
      return deck::write_liggghts(dir, deck);
    case DeckFormat::yade:
      return deck::write_yade(dir, deck);
    case DeckFormat::pfc:
      return deck::write_pfc(dir, deck);
  }
  return {};
}

namespace deck {

double median_radius(const Deck& d) {
  std::vector<double> r = d.specimen.radius;
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return r[r.size() / 2];
}

std::string header(const Deck& d, const char* c, const char* code, const char* after) {
  std::string h = fmt::format(
      "{0} {1} input written by drpack {2} from {3}\n"
      "{0} {4} spheres, SI units (m, kg, s, N, Pa); particle density {5} kg/m3; gravity {6} m/s2 along -z\n"
      "{0} box 0..{7:.9g} x 0..{8:.9g} m, floor at z = 0; time step {9:.6g} s\n"
      "{0} contact law (drpack's linear spring-dashpot, paper Table 1): particles kn {10:.6g} N/m, ks "
      "{11:.6g} N/m,\n"
      "{0}   friction {12}, damping ratios {13} / {14}; walls kn {15:.6g}, ks {16:.6g}, friction {17}, "
      "damping {18} / "
      "{19}\n",
      c, code, DRPACK_VERSION, d.source, d.specimen.radius.size(), d.specimen.density, d.gravity,
      d.specimen.box.lx, d.specimen.box.ly, d.time_step, d.particle.normal_stiffness,
      d.particle.shear_stiffness, d.particle.friction, d.particle.normal_damping_ratio,
      d.particle.shear_damping_ratio, d.wall.normal_stiffness, d.wall.shear_stiffness, d.wall.friction,
      d.wall.normal_damping_ratio, d.wall.shear_damping_ratio);
  if (d.platen)
    h += fmt::format(
        "{0} platen at z = {1:.9g} m carrying {2:.6g} Pa ({3:.6g} N): held at that stress (see the platen "
        "below)\n",
        c, d.platen->height, d.platen->stress, platen_load(d));
  else
    h += fmt::format("{} no platen: the top is open\n", c);
  h += fmt::format(
      "{} it holds the specimen for {} steps, then writes the positions to {}: add your next step there\n", c,
      d.hold_steps, after);
  return h;
}

}  // namespace deck

}  // namespace drpack
