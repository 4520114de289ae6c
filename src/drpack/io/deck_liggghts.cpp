// The LIGGGHTS deck: specimen.data, platen.stl and in.liggghts, run as `liggghts -in in.liggghts`.
// hooke/stiffness keeps drpack's constant stiffnesses, but it damps per unit effective mass
// (absolute_damping off): gamma m_eff v. drpack's damping ratio beta needs gamma = 2 beta
// sqrt(k / m_eff), one value per material pair, so the deck gives it exactly to the pair of two
// median spheres (and a median sphere on a wall); other pairs get beta sqrt(m_eff / m_median).
// The platen is LIGGGHTS's own servo wall (mesh/surface/stress/servo) holding the load.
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

// property/global peratomtypepair 2: values for 1-1, 1-2, 2-1, 2-2 (type 2 is the walls).
std::string per_pair(const char* name, double particle, double wall) {
  return fmt::format("fix {0} all property/global {0} peratomtypepair 2 {1:.9g} {2:.9g} {2:.9g} {2:.9g}\n", name,
                     particle, wall);
}

}  // namespace

std::string write_liggghts(const std::string& dir, const Deck& d) {
  write_specimen(dir + "/specimen.data", d.specimen, ExportFormat::lammps);
  const Container& b = d.specimen.box;
  const double m = sphere_mass(d, median_radius(d));
  const double m_pair = 0.5 * m, m_wall = m;  // the effective masses of the median contacts
  const auto gamma = [](double beta, double k, double m_eff) { return 2.0 * beta * std::sqrt(k / m_eff); };
  const double d_min = 2.0 * *std::min_element(d.specimen.radius.begin(), d.specimen.radius.end());
  std::string s = header(d, "#", "LIGGGHTS", "after.dump");
  s += fmt::format(
      "# hooke/stiffness damps per unit effective mass: gamma = 2 beta sqrt(k / m_eff) for the pair of two\n"
      "# median spheres (m = {:.6g} kg) and a median sphere on a wall; other pairs get beta sqrt(m_eff / m_median)\n"
      "\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\n"
      "units si\nread_data specimen.data\n"
      "neighbor {:.9g} bin\nneigh_modify delay 0\n\n",
      m, 0.1 * d_min);
  s += per_pair("kn", d.particle.normal_stiffness, d.wall.normal_stiffness);
  s += per_pair("kt", d.particle.shear_stiffness, d.wall.shear_stiffness);
  s += per_pair("gamman", gamma(d.particle.normal_damping_ratio, d.particle.normal_stiffness, m_pair),
                gamma(d.wall.normal_damping_ratio, d.wall.normal_stiffness, m_wall));
  s += per_pair("gammat", gamma(d.particle.shear_damping_ratio, d.particle.shear_stiffness, m_pair),
                gamma(d.wall.shear_damping_ratio, d.wall.shear_stiffness, m_wall));
  s += per_pair("coefficientFriction", d.particle.friction, d.wall.friction);
  // Tangential damping is on by default; a keyword after the models would end a wall fix's model.
  const std::string law = "model hooke/stiffness tangential history";
  s += fmt::format(
      "\npair_style gran {0}{4}\npair_coeff * *\ntimestep {1:.9g}\n\n"
      "fix side_x0 all wall/gran {0} primitive type 2 xplane 0.0\n"
      "fix side_x1 all wall/gran {0} primitive type 2 xplane {2:.17g}\n"
      "fix side_y0 all wall/gran {0} primitive type 2 yplane 0.0\n"
      "fix side_y1 all wall/gran {0} primitive type 2 yplane {3:.17g}\n"
      "fix floor all wall/gran {0} primitive type 2 zplane 0.0\n",
      law, d.time_step, b.lx, b.ly, d.particle.no_tension ? " limitForce on" : "");
  std::string platen_columns;
  if (d.platen) {
    write_platen_stl(dir + "/platen.stl", b, d.platen->height);
    // The servo's speed is vel_max x (kp x relative force error + ki x its sum); kp is set so that
    // a full error closes by 0.3 per step on a platen touched by one median sphere per d^2 of its
    // area (7 times that made it stall on the tiny test case; 0.3 held it within 0.5 % there).
    const double vel_max = 0.01;
    const double contacts = b.lx * b.ly / (4.0 * median_radius(d) * median_radius(d));
    const double kp = 0.3 / (vel_max * contacts * d.wall.normal_stiffness * d.time_step / platen_load(d));
    s += fmt::format(
        "\n# the platen: LIGGGHTS's servo wall holding {0:.9g} N ({1:.6g} Pa)\n"
        "fix platen all mesh/surface/stress/servo file platen.stl type 2 com {2:.9g} {3:.9g} {4:.17g} ctrlPV force "
        "axis 0. 0. -1. target_val {0:.9g} vel_max {5:.9g} kp {6:.9g} ki {9:.9g}\n"
        "fix top all wall/gran {7} mesh n_meshes 1 meshes platen\n"
        "variable platen_stress equal f_platen[3]/{8:.9g}\n"
        "variable platen_z equal f_platen[9]\n",
        platen_load(d), d.platen->stress, 0.5 * b.lx, 0.5 * b.ly, d.platen->height, vel_max, kp, law, b.lx * b.ly,
        0.01 * kp);
    platen_columns = " v_platen_stress v_platen_z";
  }
  s += fmt::format(
      "\nfix weight all gravity {:.9g} vector 0 0 -1\n"
      "fix move all nve/sphere\n"
      "compute kinetic all ke\n"
      "thermo_style custom step time c_kinetic{}\n"
      "thermo_modify format float %.10g norm no\n"
      "thermo 100\n\n"
      "variable hold index {}\n"
      "run ${{hold}}\n"
      "write_dump all custom after.dump id x y z radius modify sort id\n\n"
      "# your next step here\n",
      d.gravity, platen_columns, d.hold_steps);
  const std::string path = dir + "/in.liggghts";
  write_atomically(path, [&](std::ostream& out) { out << s; });
  return path;
}

}  // namespace drpack::deck
