#include "drpack/engine/lammps_engine.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/engine/lammps_law.hpp"
#include "drpack/engine/own_engine.hpp"

namespace drpack {

namespace {

constexpr const char* field = "engine.backend";
// A moving wall's block and the window of its mean force (lammps_engine.hpp).
constexpr std::uint64_t servo_block = 64;
// The share of a moving wall's held load one new contact may reach within a block.
constexpr double new_contact_share = 0.1;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool any_wall_moves(const SpecimenState& s) {
  return std::any_of(s.walls.begin(), s.walls.end(), [](const Wall& w) { return w.motion != nullptr; });
}

// The domain LAMMPS starts from: the periodic axes exactly, the others around every sphere and
// wall.
struct Extent {
  double lo = std::numeric_limits<double>::max(), hi = -std::numeric_limits<double>::max();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

std::array<Extent, 3> domain_of(const SpecimenState& s) {
  std::array<Extent, 3> e;
  const ParticleStore& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      e[a].add(p.position[i][a] - p.radius[i]);
      e[a].add(p.position[i][a] + p.radius[i]);
    }
  for (const Wall& w : s.walls) {
    if (w.shape == WallShape::cylinder) {
      e[0].add(w.axis.x - w.radius), e[0].add(w.axis.x + w.radius);
      e[1].add(w.axis.y - w.radius), e[1].add(w.axis.y + w.radius);
      continue;
    }
    for (int a = 0; a < 3; ++a)
      if (std::abs(w.normal[a]) > 0.999) e[a].add(w.offset * w.normal[a]);
  }
  for (int a = 0; a < 3; ++a) {
    if (s.cell.periodic(a)) {
      e[a] = {0.0, s.cell.period(a)};
      continue;
    }
    // Room for walls that move (the platen rises a little, the vibration table's floor sinks).
    const double margin = 0.05 * (e[a].hi - e[a].lo) + 4.0 * p.max_radius();
    e[a].lo -= margin, e[a].hi += margin;
  }
  return e;
}

std::string region_of(const Wall& w, int k, const std::array<Extent, 3>& domain) {
  if (w.shape == WallShape::cylinder) {
    if (w.motion) throw InputError(field, "the LAMMPS engine cannot move a cylindrical wall");
    return fmt::format("region w{} cylinder z {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} side in units box", k,
                       w.axis.x, w.axis.y, w.radius, domain[2].lo, domain[2].hi);
  }
  const Vec3 point = w.normal * w.offset;
  std::string move;
  if (w.motion) {
    move = " move";
    for (int a = 0; a < 3; ++a) move += w.normal[a] != 0.0 ? fmt::format(" v_w{}_d{}", k, "xyz"[a]) : " NULL";
  }
  return fmt::format("region w{} plane {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} side in{} units box",
                     k, point.x, point.y, point.z, w.normal.x, w.normal.y, w.normal.z, move);
}

}  // namespace

LammpsEngine::LammpsEngine(std::string log_path, std::size_t atoms_per_chunk)
    : log_path_(std::move(log_path)), atoms_per_chunk_(std::max<std::size_t>(1, atoms_per_chunk)) {}

std::string LammpsEngine::name() const {
  if (ranks_ == 0) return "lammps";
  return fmt::format("lammps, {} MPI rank{}", ranks_, ranks_ == 1 ? "" : "s");
}

std::uint64_t LammpsEngine::max_steps_per_advance(const SpecimenState& specimen) const {
  return any_wall_moves(specimen) ? servo_block : 256;
}

// Particle i is atom id[i] + 1 in LAMMPS: drpack's engine reorders its particles, their ids stay.
std::vector<std::size_t> slots_of(const ParticleStore& p) {
  std::vector<std::size_t> slot(p.size());
  std::vector<char> seen(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    slot[i] = p.id[i];
    if (slot[i] >= p.size() || seen[slot[i]]++)
      throw SimulationError("the LAMMPS engine needs the particles' ids to be 0 to n-1, each once");
  }
  return slot;
}

// The spheres go to LAMMPS in chunks: every rank receives each chunk and keeps the atoms in its
// sub-domain, so that no rank, rank 0 included, holds more than one chunk's lists at a time (the
// whole list on every rank was about 100 bytes per sphere of the bed on each: 1 GB at 10^7).
void LammpsEngine::create_atoms(const SpecimenState& s) {
  const ParticleStore& p = s.particles;
  for (std::size_t first = 0; first < p.size(); first += atoms_per_chunk_) {
    const std::size_t n = std::min(atoms_per_chunk_, p.size() - first);
    std::vector<int> id(n), type(n, 1);
    std::vector<double> x(3 * n), v(3 * n), w(3 * n), radius(n), mass(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = first + k;
      id[k] = static_cast<int>(slot_[i] + 1);
      const Vec3 xi = s.cell.wrap(p.position[i]);
      for (int a = 0; a < 3; ++a) {
        x[3 * k + a] = xi[a];
        v[3 * k + a] = p.velocity[i][a];
        w[3 * k + a] = p.angular_velocity[i][a];
      }
      radius[k] = p.radius[i];
      mass[k] = p.mass[i];
    }
    const double held = lammps_->create_atoms(id, type, x, v);
    if (held != static_cast<double>(first + n))
      throw SimulationError(
          fmt::format("LAMMPS holds {} of the first {} spheres after create_atoms", held, first + n));
    lammps_->scatter("radius", 1, id, radius);
    lammps_->scatter("rmass", 1, id, mass);
    lammps_->scatter("omega", 3, id, w);
  }
}

void LammpsEngine::start(SpecimenState& s) {
  check_engine_runs(EngineKind::lammps, s.particle_law.params(), "material.particle");
  for (const Wall& w : s.walls) check_engine_runs(EngineKind::lammps, w.law.params(), "material.wall");
  slot_ = slots_of(s.particles);
  lammps_ = std::make_unique<LammpsLink>(log_path_);
  ranks_ = lammps_->ranks();
  runs_ = step_ = 0;  // a new instance (after finish(), the bench starts one)
  const auto command = [&](const std::string& line) { lammps_->command(line); };
  const auto domain = domain_of(s);
  const PeriodicCell& cell = s.cell;
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  // Shrink-wrapped (m) where not periodic: the box follows a sphere that leaves the walls' reach
  // (on an open side) instead of losing it; the region is its least extent.
  command(fmt::format("boundary {} {} m", cell.periodic(0) ? "p" : "m", cell.periodic(1) ? "p" : "m"));
  command("newton off");
  command("comm_modify vel yes");
  command(fmt::format("region domain block {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} units box",
                      domain[0].lo, domain[0].hi, domain[1].lo, domain[1].hi, domain[2].lo, domain[2].hi));
  command("create_box 1 domain");
  create_atoms(s);
  release(s);  // before LAMMPS's first run builds its lists: rank 0 never holds both
  command(fmt::format("neighbor {:.17g} bin", s.skin));
  command("neigh_modify delay 0");
  command("pair_style granular");
  command("pair_coeff * * " + lammps_pair_coeff(s.particle_law.params(), field));
  command(fmt::format("timestep {:.17g}", s.time_step));
  start_offset_.clear();
  // The radii as a per-atom vector that variables may read between runs (they cannot name the
  // radius, and a compute of it is current only within a run); they never change.
  command("fix radius all store/state 0 radius");
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const Wall& wall = s.walls[k];
    start_offset_.push_back(wall.offset);
    if (wall.motion) {
      command(fmt::format("variable w{}_d equal 0", k));
      for (int a = 0; a < 3; ++a)
        if (wall.normal[a] != 0.0)
          command(fmt::format("variable w{0}_d{1} equal {2:.17g}*v_w{0}_d", k, "xyz"[a], wall.normal[a]));
    }
    command(region_of(wall, static_cast<int>(k), domain));
    command(fmt::format("fix w{0} all wall/gran/region {1} region w{0} contacts", k,
                        lammps_granular_law(wall.law.params(), field)));
    // Its loads as sums over every rank, read at a block's end (read_wall_loads): the contacts
    // (column 1 of the fix's per-atom array: 1 in contact) and their force on the spheres
    // (columns 2-4); for a moving wall's controller also sqrt(m) over the spheres in contact, for
    // the dashpots' share of the response (an atom-style variable: slow, so only where needed).
    if (!wall.motion) {
      command(fmt::format("compute w{0}_load all reduce sum f_w{0}[1] f_w{0}[2] f_w{0}[3] f_w{0}[4]", k));
      continue;
    }
    command(fmt::format("variable w{0}_sqrt_m atom f_w{0}[1]*sqrt(mass)", k));
    command(fmt::format(
        "compute w{0}_load all reduce sum f_w{0}[1] f_w{0}[2] f_w{0}[3] f_w{0}[4] v_w{0}_sqrt_m", k));
    // The force alone, every step, averaged over each 64 steps.
    command(fmt::format("compute w{0}_force all reduce sum f_w{0}[2] f_w{0}[3] f_w{0}[4]", k));
    command(
        fmt::format("fix w{0}_mean all ave/time 1 {1} {1} c_w{0}_force[1] c_w{0}_force[2] c_w{0}_force[3]", k,
                    servo_block));
    if (wall.shape != WallShape::plane) continue;
    // The gap to the nearest sphere not yet touching (steps_before_new_contact); a huge number
    // when every sphere touches or is beyond.
    command(
        fmt::format("variable w{0}_gap atom {1:.17g}*x+{2:.17g}*y+{3:.17g}*z-({4:.17g}+v_w{0}_d)-f_radius", k,
                    wall.normal.x, wall.normal.y, wall.normal.z, wall.offset));
    command(fmt::format("variable w{0}_free atom (v_w{0}_gap>0)*v_w{0}_gap+(v_w{0}_gap<=0)*1e30", k));
    command(fmt::format("compute w{0}_gap all reduce min v_w{0}_free", k));
  }
  touching_steps_.assign(s.walls.size(), 0);
  const double g = norm(s.gravity);
  if (g > 0.0)
    command(fmt::format("fix weight all gravity {:.17g} vector {:.17g} {:.17g} {:.17g}", g, s.gravity.x / g,
                        s.gravity.y / g, s.gravity.z / g));
  command("fix integrate all nve/sphere");
  command("thermo_style custom step");
  command("thermo 0");
  // A set-up run of no steps computes the walls' per-atom contacts, so the first block's
  // controllers read their loads from LAMMPS as every later block's do.
  command("run 0 post no");
  ++runs_;
}

std::vector<Wall> LammpsEngine::move_walls(const SpecimenState& s, std::uint64_t steps) {
  const double dt = s.time_step;
  const double step0 = lammps_->step();
  std::vector<Wall> then = s.walls;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    if (!then[k].motion) continue;
    for (std::uint64_t j = 1; j <= steps; ++j)
      then[k].motion->advance(then[k], s.time + static_cast<double>(j) * dt, dt);
    const double d0 = s.walls[k].offset - start_offset_[k], d1 = then[k].offset - start_offset_[k];
    lammps_->command(fmt::format("variable w{}_d equal {:.17g}+{:.17g}*(step-{:.17g})", k, d0,
                                 (d1 - d0) / static_cast<double>(steps), step0));
  }
  return then;
}

// The fields that change as the spheres move; the rest (radii, masses, ids) stays in the specimen.
void release_moving_fields(ParticleStore& p) {
  for (std::vector<Vec3>* field : {&p.position, &p.velocity, &p.angular_velocity, &p.force, &p.torque})
    std::vector<Vec3>().swap(*field);
}

void LammpsEngine::release(SpecimenState& s) const {
  if (s.particles.position.empty()) return;
  particles_stale_ = true;
  release_moving_fields(s.particles);
  s.contacts = {};  // not LAMMPS's: it starts without springs, and finish() builds drpack's lists anew
}

void LammpsEngine::gather(SpecimenState& s) const {
  if (!particles_stale_) return;
  particles_stale_ = false;
  read_wall_loads(s, WallsRead::fixed);
  ParticleStore& p = s.particles;
  const auto read = [&](const char* name, std::vector<Vec3>& into) {
    lammps_->gather(name, 3, buffer_);  // by atom id
    place_by_id(buffer_, into);
  };
  read("x", p.position);
  read("v", p.velocity);
  read("omega", p.angular_velocity);
  read("f", p.force);
  read("torque", p.torque);
  std::vector<double>().swap(buffer_);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.force[i] -= s.gravity * p.mass[i];  // contacts only, as drpack's
}

void LammpsEngine::place_by_id(const std::vector<double>& by_id, std::vector<Vec3>& into) const {
  into.resize(slot_.size());
  for (std::size_t i = 0; i < slot_.size(); ++i) {
    const std::size_t k = slot_[i];
    into[i] = {by_id[3 * k], by_id[3 * k + 1], by_id[3 * k + 2]};
  }
}

// A moving wall must not run far into a sphere it has not touched yet: drpack's engine sees the
// new contact the next step, a block only at its end, so over a long block a platen approaching
// at its top speed would drive into the first sphere it meets (a stress spike of several times
// the target). The block is cut at the step where a new contact would carry a tenth of the load
// the wall's motion holds (the static overlap of that load; none for a prescribed motion).
// Cut at the first touch instead, a platen pushing a sphere ahead of it at its top speed ran
// blocks of one or two steps, too short for two ranks to gain (docs/PERFORMANCE.md, "The LAMMPS
// engine's compaction blocks").
std::uint64_t LammpsEngine::steps_before_new_contact(const SpecimenState& s, std::uint64_t steps) const {
  const double dt = s.time_step;
  std::uint64_t allowed = steps;
  for (const Wall& wall : s.walls) {
    if (!wall.motion || wall.shape != WallShape::plane) continue;
    Wall next = wall;
    next.motion->advance(next, s.time + dt, dt);
    const double travel = std::abs(next.offset - wall.offset);  // per step
    if (travel == 0.0) continue;
    const double overlap =
        wall.law.static_overlap(new_contact_share * wall.motion->held_load(wall), s.particles.max_radius());
    // Slow enough that no sphere goes deeper than that in the whole block: no need for the gap
    // (the servo's steady part; the gap is a per-atom variable in LAMMPS, not cheap).
    if (travel * static_cast<double>(steps) <= overlap) continue;
    const double gap = lammps_->compute_global(fmt::format("w{}_gap", &wall - s.walls.data()), 1)[0];
    allowed = std::min(allowed, static_cast<std::uint64_t>((gap + overlap) / travel) + 1);
  }
  return std::max<std::uint64_t>(1, allowed);
}

// Each wall's contacts, force and response (of one step, as in drpack's engine: the springs over
// a step and the dashpots) from LAMMPS's sums. The LAMMPS engine runs the linear law alone, whose
// stiffness is one constant and whose dashpot is linear in sqrt(m), so the sums are exact.
void LammpsEngine::read_wall_loads(SpecimenState& s, WallsRead which) const {
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    Wall& wall = s.walls[k];
    if ((which == WallsRead::moving && !wall.motion) || (which == WallsRead::fixed && wall.motion)) continue;
    const std::vector<double> c = lammps_->compute_global(fmt::format("w{}_load", k), wall.motion ? 5 : 4);
    wall.contacts = static_cast<int>(std::llround(c[0]));
    wall.force = -Vec3{c[1], c[2], c[3]};
    wall.velocity_response = 0.0;  // what a controller reads: a fixed wall has none
    if (wall.motion)
      wall.velocity_response =
          c[0] * wall.law.normal_stiffness(0.0, 0.0) * s.time_step + wall.law.normal_damping(0.0, c[4], 0.0);
  }
}

void LammpsEngine::controller_loads(SpecimenState& s) const {
  read_wall_loads(s, WallsRead::all);
  read_mean_loads(s);
}

void LammpsEngine::read_mean_loads(SpecimenState& s) const {
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    if (!s.walls[k].motion || touching_steps_[k] < 2 * servo_block) continue;
    const std::string fix = fmt::format("w{}_mean", k);
    s.walls[k].force =
        -Vec3{lammps_->fix_vector(fix, 0), lammps_->fix_vector(fix, 1), lammps_->fix_vector(fix, 2)};
  }
}

void LammpsEngine::run_block(SpecimenState& s, std::uint64_t steps) {
  const bool moving = any_wall_moves(s);
  const std::vector<Wall> then = move_walls(s, steps);
  // Each run writes a few lines: after the set-up (kept in the log), the runs go to a second log
  // that starts afresh every 2 000 runs, so that it holds the last ones and any error, not 20 MB.
  if (runs_ % 2000 == 1) lammps_->command(fmt::format("log {}.runs", log_path_));
  const auto t0 = Clock::now();
  lammps_->command(fmt::format("run {} pre no post no", steps));  // set up by start()'s run 0
  run_seconds_ += seconds_since(t0);
  ++runs_;
  step_ += steps;
  particles_stale_ = true;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    s.walls[k].offset = then[k].offset;
    s.walls[k].velocity = then[k].velocity;
  }
  s.time += static_cast<double>(steps) * s.time_step;
  s.steps += steps;
  // Only a moving wall's loads are read after every block (its controller and the stop rule's
  // running mean of the platen's stress read them); the fixed walls' come with the particles
  // (gather), when the stage reads the state: a sum over every atom for each wall, six walls in
  // a box, every 64 steps.
  read_wall_loads(s, WallsRead::moving);
  for (std::size_t k = 0; k < s.walls.size(); ++k)
    if (s.walls[k].motion) touching_steps_[k] = s.walls[k].contacts > 0 ? touching_steps_[k] + steps : 0;
  if (moving) read_mean_loads(s);
}

// The specimen's history is its lists where it stands, none carried (lammps_engine.hpp).
void history_from_here(SpecimenState& s) {
  s.contacts = {};
  s.contacts.position_at_build = s.particles.position;
  for (const Wall& w : s.walls) s.contacts.wall_offset_at_build.push_back(w.offset);
}

void LammpsEngine::store_history(SpecimenState& s) const {
  gather(s);
  history_from_here(s);
}

// LAMMPS closes before the state comes back to rank 0, so that rank 0 never holds the whole state
// beside its share of LAMMPS (issue #32). The forces are drpack's, computed below.
void LammpsEngine::finish(SpecimenState& s) {
  if (lammps_ && particles_stale_) {
    const auto t0 = Clock::now();
    read_wall_loads(s, WallsRead::fixed);
    ParticleStore& p = s.particles;
    std::vector<Vec3>* into[] = {&p.position, &p.velocity, &p.angular_velocity};
    lammps_->close_and_gather({"x", "v", "omega"}, [&](std::size_t k, const std::vector<double>& by_id) {
      place_by_id(by_id, *into[k]);
    });
    p.force.assign(p.size(), Vec3{});
    p.torque.assign(p.size(), Vec3{});
    particles_stale_ = false;
    advance_seconds_ += seconds_since(t0);
  }
  lammps_.reset();
  history_from_here(s);
  OwnEngine drpack_engine(DashpotTiming::lagged);
  drpack_engine.compute_forces(s);
  drpack_engine.store_history(s);
}

StateMeasures LammpsEngine::measure(const SpecimenState& s, const PackingSumsRequest& request) const {
  if (!particles_stale_) return Engine::measure(s, request);
  if (request.sphere && request.cn_tolerance > s.skin)
    throw InputError("measurement.cn_tolerance_dmin",
                     fmt::format("a contact's gap of {:.3g} mm is more than the neighbour skin ({:.3g} mm), "
                                 "which is as far as the LAMMPS engine's ranks see each other's spheres",
                                 request.cn_tolerance * 1e3, s.skin * 1e3));
  const auto t0 = Clock::now();
  const StateMeasures m = measures_from_sums(lammps_->measure(request, norm(s.gravity)), request);
  advance_seconds_ += seconds_since(t0);
  return m;
}

void LammpsEngine::advance(SpecimenState& s, std::uint64_t steps) {
  advance_walls_only(s, steps);
  const auto t0 = Clock::now();
  gather(s);
  advance_seconds_ += seconds_since(t0);
}

void LammpsEngine::advance_walls_only(SpecimenState& s, std::uint64_t steps) {
  const auto t0 = Clock::now();
  const bool moving = any_wall_moves(s);
  // Each block ends by measuring the loads its successor's controllers read (run_block), and
  // nothing changes the specimen between blocks but the engine: the first block measures them.
  if (!lammps_) {
    start(s);
    if (moving) controller_loads(s);
  }
  release(s);  // after a checkpoint or advance() brought the particles back
  while (steps > 0) {
    std::uint64_t block = steps;
    if (moving) {
      block = std::min(block, servo_block - step_ % servo_block);  // to the step its mean is taken on
      block = steps_before_new_contact(s, block);
    }
    run_block(s, block);
    steps -= block;
  }
  advance_seconds_ += seconds_since(t0);
}

}  // namespace drpack
