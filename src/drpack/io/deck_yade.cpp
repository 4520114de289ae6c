// The YADE script: specimen.txt and specimen.py, run as `yade -n -x specimen.py` from the folder.
// ViscElMat combines the two bodies' materials in series (k = k1 k2 / (k1 + k2), the same for
// the dashpots); its dashpots are absolute, not per pair. So the grains get 2k and 2c, and the pair
// of two median spheres gets drpack's damping ratio exactly; a wall contact is at most as stiff as
// a grain's own material, so the walls are given a material 1000 times stiffer and their contacts
// are 2 k_particle (not drpack's wall stiffness when that is higher; the script says which). The
// friction of each material pair is set by a MatchMaker: left to ViscElMat, a wall contact takes
// the smaller of the two angles, and a specimen compacted at a low mu_c then slides at its walls.
// NewtonIntegrator's numerical damping is off.
#include <algorithm>

#include <fmt/format.h>

#include "drpack/io/atomic_file.hpp"
#include "drpack/io/deck_writers.hpp"

namespace drpack::deck {

std::string write_yade(const std::string& dir, const Deck& d) {
  write_specimen(dir + "/specimen.txt", d.specimen, ExportFormat::yade);
  const Container& b = d.specimen.box;
  const double m_pair = 0.5 * sphere_mass(d, median_radius(d));
  const auto dashpot = [&](double beta, double k) { return 2.0 * beta * std::sqrt(m_pair * k); };
  const ContactParams& p = d.particle;
  // Stiffness of a wall contact: the series of the grain's 2k and the wall's 1000 x 2k.
  const double wall_kn = 2.0 * p.normal_stiffness * 1000.0 / 1001.0;
  std::string s = header(d, "#", "YADE", "after.txt");
  s += fmt::format(
      "# ViscElMat: series combination, so the grains' material is 2k and 2c (absolute dashpots, exact for "
      "the\n"
      "# pair of two median spheres, m_eff = {:.6g} kg); wall contacts are {:.6g} N/m{}\n"
      "import math\n"
      "from yade import ymport, utils\n\n"
      "O.dt = {:.9g}\n"
      "grain = O.materials.append(ViscElMat(kn={:.9g}, ks={:.9g}, cn={:.9g}, cs={:.9g}, "
      "frictionAngle=math.atan({:.9g}), density={:.9g}))\n"
      "wall = O.materials.append(ViscElMat(kn={:.9g}, ks={:.9g}, cn={:.9g}, cs={:.9g}, "
      "frictionAngle=math.atan({:.9g})))\n"
      "friction = MatchMaker(matches=((grain, grain, math.atan({:.9g})), (grain, wall, math.atan({:.9g}))))\n"
      "grains = O.bodies.append(ymport.text('specimen.txt', material=grain))\n",
      m_pair, wall_kn,
      d.wall.normal_stiffness > wall_kn ? fmt::format(" (drpack's walls: {:.6g})", d.wall.normal_stiffness)
                                        : "",
      d.time_step, 2.0 * p.normal_stiffness, 2.0 * p.shear_stiffness,
      2.0 * dashpot(p.normal_damping_ratio, p.normal_stiffness),
      2.0 * dashpot(p.shear_damping_ratio, p.shear_stiffness), p.friction, d.specimen.density,
      2000.0 * p.normal_stiffness, 2000.0 * p.shear_stiffness,
      2000.0 * dashpot(p.normal_damping_ratio, p.normal_stiffness),
      2000.0 * dashpot(p.shear_damping_ratio, p.shear_stiffness), d.wall.friction, p.friction,
      d.wall.friction);
  s += fmt::format(
      "for position, axis, sense in [(0.0, 0, 1), ({:.17g}, 0, -1), (0.0, 1, 1), ({:.17g}, 1, -1), (0.0, 2, "
      "1)]:\n"
      "    O.bodies.append(utils.wall(position, axis=axis, sense=sense, material=wall))\n",
      b.lx, b.ly);
  if (d.platen) {
    // A piston as heavy as the specimen, free along z only, carrying the dead load.
    s += fmt::format(
        "\n# the platen: a wall free along z, as heavy as the specimen, loaded with {0:.9g} N ({1:.6g} Pa)\n"
        "platen = O.bodies.append(utils.wall({2:.17g}, axis=2, sense=-1, material=wall))\n"
        "O.bodies[platen].dynamic = True\n"
        "O.bodies[platen].state.mass = {3:.9g}\n"
        "O.bodies[platen].state.blockedDOFs = 'xyXYZ'\n"
        "O.forces.setPermF(platen, (0, 0, -{0:.9g} + {3:.9g} * {4:.9g}))  # the load, less its weight\n"
        "def platen_stress():\n"
        "    return sum(abs(i.phys.normalForce[2]) for i in O.bodies[platen].intrs() if i.isReal) / "
        "{5:.9g}\n",
        platen_load(d), d.platen->stress, d.platen->height, grain_mass(d), d.gravity, b.cross_section());
  }
  s += fmt::format(
      "\ndef kinetic():\n"
      "    return sum(0.5 * O.bodies[i].state.mass * O.bodies[i].state.vel.squaredNorm() for i in grains)\n\n"
      "def report():\n"
      "    print('drpack-hold', O.iter, O.time, kinetic(), {})\n\n"
      "O.engines = [\n"
      "    ForceResetter(),\n"
      "    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),\n"
      "    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], "
      "[Ip2_ViscElMat_ViscElMat_ViscElPhys(frictAngle=friction)], [Law2_ScGeom_ViscElPhys_Basic()]),\n"
      "    NewtonIntegrator(damping=0.0, gravity=(0, 0, -{:.9g})),\n"
      "    PyRunner(command='report()', iterPeriod=100),\n"
      "]\n"
      "O.run({}, True)\n"
      "with open('after.txt', 'w') as out:\n"
      "    out.write('# x y z r (m), after the hold\\n')\n"
      "    for i in grains:\n"
      "        b = O.bodies[i]\n"
      "        out.write('%.17g %.17g %.17g %.17g\\n' % (b.state.pos[0], b.state.pos[1], b.state.pos[2], "
      "b.shape.radius))\n\n"
      "# your next step here\n",
      d.platen ? "platen_stress(), O.bodies[platen].state.pos[2]" : "0.0, 0.0", d.gravity, d.hold_steps);
  const std::string path = dir + "/specimen.py";
  write_atomically(path, [&](std::ostream& out) { out << s; });
  return path;
}

}  // namespace drpack::deck
