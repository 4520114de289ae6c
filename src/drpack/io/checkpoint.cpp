#include "drpack/io/checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/io/atomic_file.hpp"

namespace drpack {

namespace {

// Version 3 added the checksum and writes structs field by field.
constexpr char magic[8] = {'D', 'R', 'P', 'A', 'C', 'K', 'C', '8'};

// FNV-1a 64 over the whole file before the checksum (magic included): a flipped or lost byte in a
// finished stage's file must not silently change the results that are built on it.
constexpr std::uint64_t fnv_offset = 14695981039346656037ULL, fnv_prime = 1099511628211ULL;

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
  for (unsigned char b : bytes) h = (h ^ b) * fnv_prime;
  return h;
}

// Only types without padding are written as raw bytes, so that the same state always gives the
// same file (padding bytes are uninitialised). Structs with padding are written field by field.
template <class T>
constexpr bool raw_ok =
    std::is_arithmetic_v<T> || std::is_same_v<T, Vec3> || std::is_same_v<T, ContactHistory::Pair> ||
    std::is_same_v<T, ContactHistory::WallContact>;
static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(ContactHistory::Pair) == 2 * sizeof(std::uint32_t) + 2 * sizeof(Vec3));
static_assert(sizeof(ContactHistory::WallContact) == 2 * sizeof(std::uint32_t) + 2 * sizeof(Vec3));

class StateWriter {
 public:
  explicit StateWriter(std::ostream& out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    static_assert(raw_ok<T>, "write this struct field by field");
    bytes(&v, sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(raw_ok<T>, "write this struct field by field");
    pod<std::uint64_t>(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  // The same calls as StateReader's, so that a record's fields are listed once for both
  // (params_fields, wall_fields).
  static constexpr bool reading = false;
  template <class... T>
  void field(const T&... v) {
    (pod(v), ...);
  }
  void flag(bool v) { pod<std::uint8_t>(v); }
  template <class E>
  void enumeration(E v, E, const char*) {
    pod(static_cast<std::uint8_t>(v));
  }
  void bytes(const void* p, std::size_t n) {
    const std::string_view b(static_cast<const char*>(p), n);
    hash_ = fnv1a(hash_, b);
    out_.write(b.data(), static_cast<std::streamsize>(n));
  }
  // Ends the file with the checksum of everything written before it.
  void finish() {
    const std::uint64_t h = hash_;
    out_.write(reinterpret_cast<const char*>(&h), sizeof h);
  }

 private:
  std::ostream& out_;
  std::uint64_t hash_ = fnv_offset;
};

// Reads the payload of a file already in memory, checking every length against what is left, so a
// damaged length is an error and never a huge allocation.
class StateReader {
 public:
  StateReader(std::string_view payload, const std::string& path) : data_(payload), path_(path) {}
  template <class T>
  T pod() {
    static_assert(raw_ok<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    static_assert(raw_ok<T>);
    const auto n = pod<std::uint64_t>();
    if (n > left() / sizeof(T)) fail(fmt::format("damaged file: array length {} exceeds the file", n));
    std::vector<T> v(n);
    const char* bytes = take(n * sizeof(T));
    if (n > 0) std::memcpy(v.data(), bytes, n * sizeof(T));  // an empty vector's data() may be null
    return v;
  }
  static constexpr bool reading = true;
  template <class... T>
  void field(T&... v) {
    ((v = pod<T>()), ...);  // a fold over the comma operator runs left to right: the file's order
  }
  void flag(bool& v) { v = pod<std::uint8_t>() != 0; }
  // An enum stored as a byte, refused beyond its last value `last`.
  template <class E>
  void enumeration(E& v, E last, const char* what) {
    const auto b = pod<std::uint8_t>();
    if (b > static_cast<std::uint8_t>(last)) fail(fmt::format("damaged file: unknown {}", what));
    v = static_cast<E>(b);
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    if (n > left() || n > (1ULL << 20)) fail(fmt::format("damaged file: string length {} is implausible", n));
    return std::string(take(n), n);
  }
  std::size_t left() const { return data_.size() - at_; }
  [[noreturn]] void fail(const std::string& why) const { throw InputError(path_, why); }

 private:
  const char* take(std::size_t n) {
    if (n > left()) fail("damaged file: it ends early");
    const char* p = data_.data() + at_;
    at_ += n;
    return p;
  }
  std::string_view data_;
  std::size_t at_ = 0;
  std::string path_;
};

// A contact law's parameters in the state file, in their order, for both directions: `io` is a
// StateWriter (p const) or a StateReader.
template <class Io, class Params>
void params_fields(Io& io, Params& p) {
  io.field(p.normal_stiffness, p.shear_stiffness, p.friction, p.normal_damping_ratio, p.shear_damping_ratio);
  io.flag(p.no_tension);
  io.enumeration(p.model, ContactModel::hertz_mindlin, "contact model");
  io.field(p.effective_youngs_modulus, p.effective_shear_modulus, p.restitution, p.rolling_friction,
           p.rolling_damping);
}
void write_params(StateWriter& w, const ContactParams& p) { params_fields(w, p); }
ContactParams read_params(StateReader& r) {
  ContactParams p;
  params_fields(r, p);
  return p;
}

// A wall's fields, the same way; its law through its parameters.
template <class Io, class W>
void wall_fields(Io& io, W& wall) {
  if constexpr (Io::reading)
    wall.name = io.str();
  else
    io.str(wall.name);
  io.enumeration(wall.shape, WallShape::cylinder, "wall shape");
  io.field(wall.normal, wall.offset, wall.axis, wall.radius, wall.velocity);
  if constexpr (Io::reading)
    wall.law = ContactLaw(read_params(io));
  else
    write_params(io, wall.law.params());
  io.field(wall.force, wall.contacts, wall.velocity_response, wall.area);
}

// The whole file, its magic and checksum checked; returns the payload between them.
std::string_view checked_payload(const std::string& bytes, const std::string& path) {
  if (bytes.size() < sizeof magic || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    throw InputError(path, "not a drpack state file, or one from another drpack version (wrong magic)");
  if (bytes.size() < sizeof magic + sizeof(std::uint64_t))
    throw InputError(path, "damaged file: it ends early");
  const std::size_t end = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + end, sizeof stored);
  if (fnv1a(fnv_offset, std::string_view(bytes).substr(0, end)) != stored)
    throw InputError(path, "damaged file: its checksum does not match (bytes changed or lost)");
  return std::string_view(bytes).substr(sizeof magic, end - sizeof magic);
}

// The whole file, as write_checkpoint writes it.
void write_state(std::ostream& out, const CheckpointView& c) {
  StateWriter w(out);
  w.bytes(magic, sizeof magic);
  w.str(c.stage);
  w.str(c.inputs_hash);
  w.pod<std::uint8_t>(c.finished);
  w.pod(c.wall_seconds);
  const SpecimenState& s = c.specimen;
  s.particles.for_each_field([&](const auto& field) { w.vec(field); });
  w.pod<std::uint64_t>(s.walls.size());
  for (const Wall& wall : s.walls) wall_fields(w, wall);
  write_params(w, s.particle_law.params());
  w.pod(s.gravity);
  w.pod(s.cell.lx);
  w.pod(s.cell.ly);
  w.pod(s.limits.max_overlap_fraction);
  w.pod(s.skin);
  w.pod(s.time_step);
  w.pod(s.time);
  w.pod(s.steps);
  const ContactHistory& ns = s.contacts;
  w.vec(ns.pairs);
  w.vec(ns.walls);
  w.vec(ns.position_at_build);
  w.vec(ns.wall_offset_at_build);
  w.vec(c.stage_state.criterion);
  w.pod<std::uint64_t>(c.stage_state.series.columns.size());
  for (const auto& col : c.stage_state.series.columns) w.str(col);
  w.pod<std::uint64_t>(c.stage_state.series.rows.size());
  for (const auto& row : c.stage_state.series.rows) w.vec(row);
  w.finish();
}

CheckpointView view_of(const Checkpoint& c) {
  return {c.stage, c.inputs_hash, c.finished, c.wall_seconds, c.specimen, c.stage_state};
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointView& c) {
  write_atomically(
      path, [&](std::ostream& out) { write_state(out, c); }, true);
}

void write_checkpoint(const std::string& path, const Checkpoint& c) { write_checkpoint(path, view_of(c)); }

std::string checkpoint_bytes(const Checkpoint& c) {
  std::ostringstream out(std::ios::binary);
  write_state(out, view_of(c));
  return out.str();
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the checkpoint file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (in.bad()) throw InputError(path, "cannot read the checkpoint file");
  return checkpoint_of_bytes(bytes, path);
}

Checkpoint checkpoint_of_bytes(const std::string& bytes, const std::string& path) {
  StateReader r(checked_payload(bytes, path), path);
  Checkpoint c;
  c.stage = r.str();
  c.inputs_hash = r.str();
  c.finished = r.pod<std::uint8_t>() != 0;
  c.wall_seconds = r.pod<double>();
  SpecimenState& s = c.specimen;
  ParticleStore& p = s.particles;
  p.for_each_field([&](auto& field) { field = r.vec<typename std::decay_t<decltype(field)>::value_type>(); });
  const std::size_t n = p.radius.size();
  bool same_lengths = true;
  p.for_each_field([&](const auto& field) { same_lengths = same_lengths && field.size() == n; });
  if (!same_lengths) r.fail("damaged file: particle arrays of different lengths");
  const auto walls = r.pod<std::uint64_t>();
  if (walls > 64) r.fail("damaged file: too many walls");
  for (std::uint64_t k = 0; k < walls; ++k) {
    Wall wall;
    wall_fields(r, wall);
    s.walls.push_back(std::move(wall));
  }
  s.particle_law = ContactLaw(read_params(r));
  s.gravity = r.pod<Vec3>();
  PeriodicCell cell;
  cell.lx = r.pod<double>();
  cell.ly = r.pod<double>();
  if (!(cell.lx >= 0.0 && cell.ly >= 0.0)) r.fail("damaged file: a negative period");
  s.cell = cell;
  s.limits.max_overlap_fraction = r.pod<double>();
  s.skin = r.pod<double>();
  if (!(s.skin > 0.0)) r.fail("damaged file: a neighbour skin that is not positive");
  const double dt = r.pod<double>();
  const double time = r.pod<double>();
  const auto steps = r.pod<std::uint64_t>();
  s.time = time;
  s.steps = steps;
  if (n > 0) set_time_step(s, dt, DashpotTiming::centred);
  ContactHistory& ns = s.contacts;
  ns.pairs = r.vec<ContactHistory::Pair>();
  ns.walls = r.vec<ContactHistory::WallContact>();
  ns.position_at_build = r.vec<Vec3>();
  ns.wall_offset_at_build = r.vec<double>();
  if (!ns.position_at_build.empty() &&
      (ns.position_at_build.size() != n || ns.wall_offset_at_build.size() != s.walls.size()))
    r.fail("damaged file: the contact history does not match the particles and walls");
  c.stage_state.criterion = r.vec<double>();
  const auto cols = r.pod<std::uint64_t>();
  if (cols > 1024) r.fail("damaged file: too many time-series columns");
  for (std::uint64_t k = 0; k < cols; ++k) c.stage_state.series.columns.push_back(r.str());
  const auto rows = r.pod<std::uint64_t>();
  if (rows > r.left() / sizeof(std::uint64_t))  // each row holds at least its length
    r.fail(fmt::format("damaged file: array length {} exceeds the file", rows));
  for (std::uint64_t k = 0; k < rows; ++k) c.stage_state.series.rows.push_back(r.vec<double>());
  if (r.left() != 0) r.fail(fmt::format("damaged file: {} bytes after the end of the state", r.left()));
  return c;
}

}  // namespace drpack
