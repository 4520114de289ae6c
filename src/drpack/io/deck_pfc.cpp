// The PFC3D deck (version 7 command syntax: vectors as three numbers): specimen.p3dat, run with `program call
// 'specimen.p3dat'` from the folder. PFC's linear contact model is drpack's law itself: kn, ks,
// fric and the critical damping ratios dp_nratio, dp_sratio per contact. The spheres are created
// one `ball create` each, the box walls and the platen as walls, and the platen carries its load
// through PFC's wall servo. PFC3D is not available here: the file format is tested, not the run.
#include <fmt/format.h>

#include "drpack/io/atomic_file.hpp"
#include "drpack/io/deck_writers.hpp"

namespace drpack::deck {

namespace {

std::string linear_model(const ContactParams& p) {
  return fmt::format(
      "model linear property kn {:.9g} ks {:.9g} fric {:.9g} dp_nratio {:.9g} dp_sratio {:.9g}{}",
      p.normal_stiffness, p.shear_stiffness, p.friction, p.normal_damping_ratio, p.shear_damping_ratio,
      p.no_tension ? " dp_mode 1" : "");
}

}  // namespace

std::string write_pfc(const std::string& dir, const Deck& d) {
  const Container& b = d.specimen.box;
  const double top = d.platen ? d.platen->height : b.lz;
  std::string s = header(d, ";", "PFC3D", "the log (ball list)");
  s += fmt::format(
      "model new\nmodel large-strain on\nmodel domain extent {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}\n"
      "model gravity 0 0 {:.9g}\n"
      "contact cmat default type ball-ball {}\n"
      "contact cmat default type ball-facet {}\n\n",
      -0.1 * b.lx, 1.1 * b.lx, -0.1 * b.ly, 1.1 * b.ly, -0.1 * b.lz, 1.1 * b.lz, -d.gravity,
      linear_model(d.particle), linear_model(d.wall));
  const auto rectangle = [&](const char* name, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                             const Vec3& p3) {
    // Two triangles, p0 p1 p2 and p0 p2 p3.
    std::string w = fmt::format("wall create name '{}' vertices", name);
    for (const Vec3* v : {&p0, &p1, &p2, &p0, &p2, &p3})
      w += fmt::format(" {:.17g} {:.17g} {:.17g}", v->x, v->y, v->z);
    return w + "\n";
  };
  const double h = b.lz;
  s += rectangle("floor", {0, 0, 0}, {b.lx, 0, 0}, {b.lx, b.ly, 0}, {0, b.ly, 0});
  s += rectangle("side_x0", {0, 0, 0}, {0, b.ly, 0}, {0, b.ly, h}, {0, 0, h});
  s += rectangle("side_x1", {b.lx, 0, 0}, {b.lx, 0, h}, {b.lx, b.ly, h}, {b.lx, b.ly, 0});
  s += rectangle("side_y0", {0, 0, 0}, {0, 0, h}, {b.lx, 0, h}, {b.lx, 0, 0});
  s += rectangle("side_y1", {0, b.ly, 0}, {b.lx, b.ly, 0}, {b.lx, b.ly, h}, {0, b.ly, h});
  if (d.platen) {
    s += fmt::format("; the platen carries {:.9g} N ({:.6g} Pa) through PFC's wall servo\n", platen_load(d),
                     d.platen->stress);
    s += rectangle("platen", {0, 0, top}, {0, b.ly, top}, {b.lx, b.ly, top}, {b.lx, 0, top});
    s += fmt::format("wall servo activate true force 0 0 {:.9g} vmax 0.01 range name 'platen'\n",
                     -platen_load(d));
  }
  s += "\n";
  for (std::size_t i = 0; i < d.specimen.radius.size(); ++i) {
    const Vec3& x = d.specimen.position[i];
    s += fmt::format("ball create id {} radius {:.17g} position {:.17g} {:.17g} {:.17g}\n", i + 1,
                     d.specimen.radius[i], x.x, x.y, x.z);
  }
  s += fmt::format(
      "ball attribute density {:.9g}\n"
      "model mechanical timestep fix {:.9g}\n"
      "model cycle {}\n"
      "; after the hold: the positions, for a check that the specimen stayed put\n"
      "ball list position radius\n\n"
      "; your next step here\n",
      d.specimen.density, d.time_step, d.hold_steps);
  const std::string path = dir + "/specimen.p3dat";
  write_atomically(path, [&](std::ostream& out) { out << s; });
  return path;
}

}  // namespace drpack::deck
