#include "drpack/io/checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "drpack/core/error.hpp"
#include "drpack/io/atomic_file.hpp"

namespace drpack {

namespace {

constexpr char magic[8] = {'D', 'R', 'P', 'A', 'C', 'K', 'C', '2'};

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ostream& out_;
};

class Reader {
 public:
  Reader(std::istream& in, const std::string& path) : in_(in), path_(path) {}
  template <class T>
  T pod() {
    T v;
    in_.read(reinterpret_cast<char*>(&v), sizeof(T));
    check();
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > (1ULL << 34) / sizeof(T)) fail("an array length is implausible");
    std::vector<T> v(n);
    in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    check();
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    if (n > (1ULL << 20)) fail("a string length is implausible");
    std::string s(n, '\0');
    in_.read(s.data(), static_cast<std::streamsize>(n));
    check();
    return s;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(path_, "not a readable drpack checkpoint: " + why);
  }

 private:
  void check() const {
    if (!in_) fail("the file ends early");
  }
  std::istream& in_;
  std::string path_;
};

void write_params(Writer& w, const ContactParams& p) { w.pod(p); }

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  write_atomically(path, [&](std::ostream& out) {
    Writer w(out);
    out.write(magic, sizeof magic);
    w.str(c.stage);
    w.str(c.inputs_hash);
    w.pod<std::uint8_t>(c.finished);
    w.pod(c.wall_seconds);
    const System& s = c.system;
    const ParticleStore& p = s.particles;
    w.vec(p.position); w.vec(p.velocity); w.vec(p.angular_velocity);
    w.vec(p.force); w.vec(p.torque); w.vec(p.radius); w.vec(p.mass);
    w.vec(p.inv_mass); w.vec(p.inv_inertia); w.vec(p.id);
    w.pod<std::uint64_t>(s.walls.size());
    for (const Wall& wall : s.walls) {
      w.str(wall.name);
      w.pod(wall.normal); w.pod(wall.offset); w.pod(wall.velocity);
      write_params(w, wall.law.params());
      w.pod(wall.force); w.pod(wall.contacts); w.pod(wall.area);
    }
    write_params(w, s.particle_contact());
    w.pod(s.gravity); w.pod(s.limits); w.pod(s.skin()); w.pod(s.time_step());
    w.pod(s.time()); w.pod(s.steps());
    const System::NeighborState ns = s.neighbor_state();
    w.vec(ns.pairs);
    w.vec(ns.walls);
    w.vec(ns.position_at_build);
    w.vec(ns.wall_offset_at_build);
    w.vec(c.stage_state.criterion);
    w.pod<std::uint64_t>(c.stage_state.series.columns.size());
    for (const auto& col : c.stage_state.series.columns) w.str(col);
    w.pod<std::uint64_t>(c.stage_state.series.rows.size());
    for (const auto& row : c.stage_state.series.rows) w.vec(row);
  }, true);
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the checkpoint file");
  Reader r(in, path);
  char m[sizeof magic];
  in.read(m, sizeof m);
  if (!in || std::memcmp(m, magic, sizeof m) != 0) r.fail("wrong magic (not a drpack file, or another version)");
  Checkpoint c;
  c.stage = r.str();
  c.inputs_hash = r.str();
  c.finished = r.pod<std::uint8_t>() != 0;
  c.wall_seconds = r.pod<double>();
  System& s = c.system;
  ParticleStore& p = s.particles;
  p.position = r.vec<Vec3>(); p.velocity = r.vec<Vec3>(); p.angular_velocity = r.vec<Vec3>();
  p.force = r.vec<Vec3>(); p.torque = r.vec<Vec3>(); p.radius = r.vec<double>();
  p.mass = r.vec<double>(); p.inv_mass = r.vec<double>(); p.inv_inertia = r.vec<double>();
  p.id = r.vec<std::uint32_t>();
  const std::size_t n = p.radius.size();
  for (std::size_t len : {p.position.size(), p.velocity.size(), p.angular_velocity.size(),
                          p.force.size(), p.torque.size(), p.mass.size(), p.inv_mass.size(),
                          p.inv_inertia.size(), p.id.size()})
    if (len != n) r.fail("particle arrays of different lengths");
  const auto walls = r.pod<std::uint64_t>();
  if (walls > 64) r.fail("too many walls");
  for (std::uint64_t k = 0; k < walls; ++k) {
    Wall wall;
    wall.name = r.str();
    wall.normal = r.pod<Vec3>(); wall.offset = r.pod<double>(); wall.velocity = r.pod<double>();
    wall.law = LinearSpringDashpot(r.pod<ContactParams>());
    wall.force = r.pod<Vec3>(); wall.contacts = r.pod<int>(); wall.area = r.pod<double>();
    s.walls.push_back(std::move(wall));
  }
  s.set_particle_contact(r.pod<ContactParams>());
  s.gravity = r.pod<Vec3>();
  s.limits = r.pod<SafetyLimits>();
  s.set_skin(r.pod<double>());
  const double dt = r.pod<double>();
  const double time = r.pod<double>();
  const auto steps = r.pod<std::uint64_t>();
  s.set_clock(time, steps);
  if (n > 0) s.set_time_step(dt);
  System::NeighborState ns;
  ns.pairs = r.vec<System::PairHistory>();
  ns.walls = r.vec<System::WallHistory>();
  ns.position_at_build = r.vec<Vec3>();
  ns.wall_offset_at_build = r.vec<double>();
  if (n > 0 && !ns.position_at_build.empty()) s.restore_neighbor_state(ns);
  c.stage_state.criterion = r.vec<double>();
  const auto cols = r.pod<std::uint64_t>();
  if (cols > 1024) r.fail("too many time-series columns");
  for (std::uint64_t k = 0; k < cols; ++k) c.stage_state.series.columns.push_back(r.str());
  const auto rows = r.pod<std::uint64_t>();
  if (rows > (1ULL << 26)) r.fail("too many time-series rows");
  for (std::uint64_t k = 0; k < rows; ++k) c.stage_state.series.rows.push_back(r.vec<double>());
  return c;
}

}  // namespace drpack
