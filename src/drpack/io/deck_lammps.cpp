// The LAMMPS deck: specimen.data and in.lammps, run as `lmp -in in.lammps` from the folder.
// The law is pair granular's hooke + linear_history with Tsuji damping, which gives drpack's
// damping ratio for every pair (../shared/reference/PEERS.md). The platen is a region plane that
// follows a driver atom: a piston that carries the dead load and is pushed back by the force the
// wall fix reports on the grains, so the specimen stays under the stress it was prepared under.
#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/engine/lammps_law.hpp"
#include "drpack/io/atomic_file.hpp"
#include "drpack/io/deck_writers.hpp"

namespace drpack::deck {

std::string write_lammps(const std::string& dir, const Deck& d) {
  write_specimen(dir + "/specimen.data", d.specimen, ExportFormat::lammps);
  const Container& b = d.specimen.box;
  const std::size_t n = d.specimen.radius.size();
  const std::string wall = lammps_granular_law(d.wall);
  std::string s = header(d, "#", "LAMMPS", "after.dump");
  s += fmt::format(
      "\nunits si\natom_style sphere\natom_modify map array\nboundary {}\nnewton off\ncomm_modify vel "
      "yes\n"
      "read_data specimen.data{}\n"
      "group grains type 1\n",
      b.periodic_cell().active() ? "p p f" : "f f f", d.platen ? " extra/atom/types 1" : "");
  if (d.platen) {
    // The driver atom (type 3, excluded from every pair): a piston as heavy as the specimen.
    const double dia = 0.1 * d_min(d);
    const double volume = units::pi / 6.0 * dia * dia * dia;
    s += fmt::format(
        "create_atoms 3 single {:.9g} {:.9g} {:.17g} units box\n"
        "set type 3 diameter {:.9g}\nset type 3 density {:.9g}\n"
        "group platen type 3\n",
        0.5 * b.lx, 0.5 * b.ly, d.platen->height, dia, grain_mass(d) / volume);
  }
  s += fmt::format(
      "\nneighbor {:.9g} bin\nneigh_modify delay 0{}\n"
      "pair_style granular\npair_coeff * * {}\n"
      "timestep {:.9g}\n\n",
      0.1 * d_min(d), d.platen ? " exclude type 1 3" : "", lammps_pair_coeff(d.particle), d.time_step);
  s += "# the walls: the particle mass is the wall contact's effective mass, as in drpack\n";
  if (!b.has_side_walls()) s += "# no side walls: the cell is periodic in x and y\n";
  for (const SideWall& w : b.side_walls()) {
    if (w.cylinder) {
      s += fmt::format(
          "region {0} cylinder z {2:.17g} {3:.17g} {4:.17g} EDGE EDGE side in units box\n"
          "fix {0} grains wall/gran/region {1} region {0}\n",
          w.name, wall, w.axis.x, w.axis.y, w.radius);
      continue;
    }
    // A plane bounds one side: the other of xplane's lo and hi is NULL.
    const PlaneSide p = plane_side(w);
    const std::string at = fmt::format("{:.17g}", p.position);
    s += fmt::format("fix side_{0}{1} grains wall/gran {2} {0}plane {3} {4}\n", p.axis, p.upper, wall,
                     p.upper ? "NULL" : at, p.upper ? at : "NULL");
  }
  s += fmt::format("fix floor grains wall/gran {} zplane 0.0 NULL\n", wall);
  if (d.platen)
    s += fmt::format(
        "\n# the platen: a plane that follows the driver atom {0}, loaded with {1:.9g} N down and pushed up\n"
        "# by the grains (f_top[4] is the force the platen puts on each grain)\n"
        "variable platen_z0 equal {2:.17g}\n"
        "variable platen_dz equal z[{0}]-v_platen_z0\n"
        "region platen plane {3:.9g} {4:.9g} ${{platen_z0}} 0 0 -1 side in move NULL NULL v_platen_dz units "
        "box\n"
        "fix top grains wall/gran/region {5} region platen contacts\n"
        "compute on_grains grains reduce sum f_top[4]\n"
        "variable platen_force equal -c_on_grains-{1:.9g}\n"
        "variable platen_stress equal -c_on_grains/{6:.9g}\n"
        "fix load platen addforce 0.0 0.0 v_platen_force\n"
        "fix guide platen setforce 0.0 0.0 NULL\n",
        n + 1, platen_load(d), d.platen->height, 0.5 * b.lx, 0.5 * b.ly, wall, b.cross_section());
  s += fmt::format(
      "\nfix weight grains gravity {:.9g} vector 0 0 -1\n"
      "fix move all nve/sphere\n"
      "compute kinetic grains ke\n"
      "thermo_style custom step time c_kinetic{}\n"
      "thermo_modify format float %.10g\n"
      "thermo 100\n\n"
      "variable hold index {}\n"
      "run ${{hold}}\n"
      "write_dump grains custom after.dump id x y z radius modify sort id format float %.17g\n\n"
      "# your next step here\n",
      d.gravity, d.platen ? " v_platen_stress v_platen_dz" : "", d.hold_steps);
  const std::string path = dir + "/in.lammps";
  write_atomically(path, [&](std::ostream& out) { out << s; });
  return path;
}

}  // namespace drpack::deck
