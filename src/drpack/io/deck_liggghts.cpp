// The LIGGGHTS deck: specimen.data, platen.stl and in.liggghts, run as `liggghts -in in.liggghts`.
// hooke/stiffness keeps drpack's constant stiffnesses, but it damps per unit effective mass
// (absolute_damping off): gamma m_eff v. drpack's damping ratio beta needs gamma = 2 beta
// sqrt(k / m_eff), one value per material pair, so the deck gives it exactly to the pair of two
// median spheres (and a median sphere on a wall); other pairs get beta sqrt(m_eff / m_median).
// The platen is a mesh moved at the velocity of a driver atom (type 3, above the platen, touching
// nothing) that carries the dead load and is pushed back by the force on the mesh: a piston as
// heavy as the specimen, as in the LAMMPS deck. LIGGGHTS's own servo wall only pushes (measured
// here): its noise ratchets the platen down and a creeping specimen with it.
#include <algorithm>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "drpack/io/atomic_file.hpp"
#include "drpack/io/deck_writers.hpp"

namespace drpack::deck {

namespace {

// The platen: a square of two triangles facing down, as ASCII STL.
void write_platen_stl(const std::string& path, const Container& b, double z) {
  write_atomically(path, [&](std::ostream& out) {
    const auto facet = [&](double x1, double y1, double x2, double y2, double x3, double y3) {
      fmt::print(out,
                 "facet normal 0 0 -1\nouter loop\nvertex {:.17g} {:.17g} {:.17g}\nvertex {:.17g} {:.17g} "
                 "{:.17g}\nvertex {:.17g} {:.17g} {:.17g}\nendloop\nendfacet\n",
                 x1, y1, z, x2, y2, z, x3, y3, z);
    };
    out << "solid platen\n";
    facet(0.0, 0.0, b.lx, b.ly, b.lx, 0.0);
    facet(0.0, 0.0, 0.0, b.ly, b.lx, b.ly);
    out << "endsolid platen\n";
  });
}

// property/global peratomtypepair: 1-1 the grains, every other pair the walls' (type 2; a driver
// atom, type 3, touches nothing).
std::string per_pair(const char* name, double particle, double wall, int types) {
  std::string s =
      fmt::format("fix {0} all property/global {0} peratomtypepair {1} {2:.9g}", name, types, particle);
  for (int k = 1; k < types * types; ++k) s += fmt::format(" {:.9g}", wall);
  return s + "\n";
}

}  // namespace

std::string write_liggghts(const std::string& dir, const Deck& d) {
  write_lammps_data(dir + "/specimen.data", d.specimen, d.platen ? 3 : 2);
  const Container& b = d.specimen.box;
  const double m = sphere_mass(d, median_radius(d));
  const double m_pair = 0.5 * m, m_wall = m;  // the effective masses of the median contacts
  const auto gamma = [](double beta, double k, double m_eff) { return 2.0 * beta * std::sqrt(k / m_eff); };
  std::string s = header(d, "#", "LIGGGHTS", "after.dump");
  s += fmt::format(
      "# hooke/stiffness damps per unit effective mass: gamma = 2 beta sqrt(k / m_eff) for the pair of two\n"
      "# median spheres (m = {:.6g} kg) and a median sphere on a wall; other pairs get beta sqrt(m_eff / "
      "m_median)\n"
      "\natom_style granular\natom_modify map array\nboundary {}\nnewton off\ncommunicate single vel yes\n"
      "units si\nread_data specimen.data\ngroup grains type 1\n"
      "neighbor {:.9g} bin\nneigh_modify delay 0\n\n",
      m, b.periodic_cell().active() ? "p p f" : "f f f", 0.1 * d_min(d));
  const int types = d.platen ? 3 : 2;
  s += per_pair("kn", d.particle.normal_stiffness, d.wall.normal_stiffness, types);
  s += per_pair("kt", d.particle.shear_stiffness, d.wall.shear_stiffness, types);
  s += per_pair("gamman", gamma(d.particle.normal_damping_ratio, d.particle.normal_stiffness, m_pair),
                gamma(d.wall.normal_damping_ratio, d.wall.normal_stiffness, m_wall), types);
  s += per_pair("gammat", gamma(d.particle.shear_damping_ratio, d.particle.shear_stiffness, m_pair),
                gamma(d.wall.shear_damping_ratio, d.wall.shear_stiffness, m_wall), types);
  s += per_pair("coefficientFriction", d.particle.friction, d.wall.friction, types);
  // Tangential damping is on by default; a keyword after the models would end a wall fix's model.
  const std::string law = "model hooke/stiffness tangential history";
  s += fmt::format("\npair_style gran {}{}\npair_coeff * *\ntimestep {:.9g}\n\n", law,
                   d.particle.no_tension ? " limitForce on" : "", d.time_step);
  if (!b.has_side_walls()) s += "# no side walls: the cell is periodic in x and y\n";
  for (const SideWall& w : b.side_walls()) {
    if (w.cylinder) {
      s += fmt::format("fix {} all wall/gran {} primitive type 2 zcylinder {:.17g} {:.17g} {:.17g}\n", w.name,
                       law, w.radius, w.axis.x, w.axis.y);
      continue;
    }
    const PlaneSide p = plane_side(w);
    s += fmt::format("fix side_{0}{1} all wall/gran {2} primitive type 2 {0}plane {3:.17g}\n", p.axis,
                     p.upper, law, p.position);
  }
  s += fmt::format("fix floor all wall/gran {} primitive type 2 zplane 0.0\n", law);
  std::string platen_columns;
  if (d.platen) {
    write_platen_stl(dir + "/platen.stl", b, d.platen->height);
    const double dia = 0.1 * d_min(d);
    const std::size_t driver = d.specimen.radius.size() + 1;
    s += fmt::format(
        "\n# the platen: a mesh that moves with the driver atom {0}, a piston as heavy as the specimen "
        "loaded with\n"
        "# {1:.9g} N ({2:.6g} Pa) down and pushed up by the grains\n"
        "create_atoms 3 single {3:.9g} {4:.9g} {5:.17g} units box\n"
        "set type 3 diameter {6:.9g}\nset type 3 density {7:.9g}\n"
        "group driver type 3\n"
        "variable zero equal 0.0\n"
        "variable platen_v equal vz[{0}]\n"
        "fix platen all mesh/surface/stress file platen.stl type 2\n"
        "fix drive all move/mesh mesh platen linear/variable v_zero v_zero v_platen_v\n"
        "fix top grains wall/gran {8} mesh n_meshes 1 meshes platen\n"
        "variable platen_force equal f_platen[3]-{1:.9g}\n"
        "fix load driver addforce 0.0 0.0 v_platen_force\n"
        "fix guide driver setforce 0.0 0.0 NULL\n"
        "variable platen_stress equal f_platen[3]/{9:.9g}\n"
        "variable platen_dz equal z[{0}]-{5:.17g}\n",
        driver, platen_load(d), d.platen->stress, 0.5 * b.lx, 0.5 * b.ly, d.platen->height + d_max(d), dia,
        grain_mass(d) / (units::pi / 6.0 * dia * dia * dia), law, b.cross_section());
    platen_columns = " v_platen_stress v_platen_dz";
  }
  s += fmt::format(
      "\nfix weight grains gravity {:.9g} vector 0 0 -1\n"
      "fix move all nve/sphere\n"
      "compute kinetic grains ke\n"
      "thermo_style custom step time c_kinetic{}\n"
      "thermo_modify format float %.10g norm no\n"
      "thermo 100\n\n"
      "variable hold index {}\n"
      "run ${{hold}}\n"
      "write_dump grains custom after.dump id x y z radius modify sort id\n\n"
      "# your next step here\n",
      d.gravity, platen_columns, d.hold_steps);
  const std::string path = dir + "/in.liggghts";
  write_atomically(path, [&](std::ostream& out) { out << s; });
  return path;
}

}  // namespace drpack::deck
