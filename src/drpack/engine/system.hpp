#pragma once
// The DEM system: particles + walls + contact laws + contact history, and the time loop's
// single step. step() reads like the algorithm:
//   half-kick and drift -> walls move -> neighbour update if needed -> forces -> half-kick.
// One concern per source file: system.cpp (set-up, the time step, step()), integrator.cpp,
// contact_history.cpp (lists, reordering, the springs' records), force_loop.cpp,
// work_partition.cpp (rows into chunks for the threads) and diagnostics.cpp (energies, errors).
#include <cstdint>
#include <span>
#include <vector>

#include "drpack/core/particles.hpp"
#include "drpack/core/periodic_cell.hpp"
#include "drpack/engine/chunk_queue.hpp"
#include "drpack/neighbor/verlet_list.hpp"
#include "drpack/physics/centred_dashpot.hpp"
#include "drpack/physics/contact_law.hpp"
#include "drpack/physics/rolling_resistance.hpp"
#include "drpack/physics/time_step.hpp"
#include "drpack/physics/wall.hpp"

namespace drpack {

struct SafetyLimits {
  double max_overlap_fraction = 0.25;  // overlap / smaller radius beyond which a run is stopped
};

// Candidate particles for one wall (sorted indices), their tangential springs and rolling moments.
struct WallContacts {
  std::vector<std::uint32_t> candidates;
  std::vector<double> sqrt_mass;  // of each candidate, for the dashpot
  std::vector<Vec3> spring;
  std::vector<Vec3> rolling;
  double offset_at_build = 0.0;
};

// One contact as the specimen's stress sees it: the force on particle i and the branch from i's
// centre, to j's centre for a pair, to the wall's plane for a wall (so that a column between two
// walls sums to its height exactly).
struct ContactForce {
  std::uint32_t i = 0;
  int wall = -1;  // index into System::walls, or -1 for a particle pair
  Vec3 branch;    // m
  Vec3 force;     // N, on particle i
};

class System {
 public:
  ParticleStore particles;
  std::vector<Wall> walls;
  Vec3 gravity{0.0, 0.0, -9.81};
  SafetyLimits limits;

  // Contact law between particles; may be changed while a run goes on (QVC sets mu_c).
  void set_particle_contact(const ContactParams& p) {
    particle_law_ = ContactLaw(p);
    particle_rolling_ = RollingResistance(p);
  }
  const ContactParams& particle_contact() const { return particle_law_.params(); }

  // Periodic in x and y (a laterally periodic cell), or not (the default). Each period must exceed
  // twice the longest interaction, 2 (d_max + skin), so that only the minimum image can touch.
  void set_periodic_cell(const PeriodicCell& cell) {
    periodic_ = cell;
    lists_valid_ = false;
  }
  const PeriodicCell& periodic_cell() const { return periodic_; }

  // Neighbour skin (m). Changing it forces a rebuild.
  void set_skin(double skin);
  double skin() const { return skin_; }

  // When the wall contacts' dashpots act: centred (the default, physics/centred_dashpot.hpp), or
  // lagged as in velocity Verlet (what LAMMPS does, so a System that LAMMPS advances says so).
  void set_wall_dashpot(DashpotTiming timing) { wall_dashpot_ = timing; }

  // The stability limit of one contact, dashpots lagged, for the current particles and laws (see
  // physics/time_step.hpp): what the time step's safety factor is a fraction of.
  double critical_time_step() const;
  // Sets dt; refuses (InputError "time_step") a step above one contact's stability limit as this
  // engine integrates it (centred wall dashpots do not shorten it).
  void set_time_step(double dt);
  // dt = safety x critical_time_step().
  void set_time_step_from_safety(double safety);
  double time_step() const { return dt_; }

  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  void set_clock(double time, std::uint64_t steps) {
    time_ = time;
    steps_ = steps;
  }

  void step();
  void run(std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) step();
  }

  // Translational plus rotational kinetic energy, J.
  double kinetic_energy() const;
  // Translational part only: without friction a sphere's spin can never change, so rest and
  // steady-state criteria must not wait for it.
  double translational_kinetic_energy() const;
  // Gravitational potential energy relative to z = 0, J.
  double potential_energy() const;
  // Elastic energy stored in the normal springs of touching pairs and wall contacts, J.
  double elastic_energy() const;
  // Mean |unbalanced force| / mean |contact force| over particles (a standard rest criterion).
  double unbalanced_force_ratio() const;
  // Every touching contact with its force now, the springs read but not advanced.
  std::vector<ContactForce> contact_forces() const;
  std::size_t neighbor_rebuilds() const { return rebuilds_; }
  std::size_t neighbor_pairs() const { return pairs_.pairs(); }

  // Contact history: the tangential springs and rolling moments of the touching contacts, by
  // particle index. Rebuilds, spatial reordering and restarts all carry it through these records.
  struct PairHistory {
    std::uint32_t i, j;
    Vec3 spring;
    Vec3 rolling;
  };
  struct WallHistory {
    std::uint32_t wall, i;
    Vec3 spring;
    Vec3 rolling;
  };
  std::vector<PairHistory> pair_history() const;
  std::vector<WallHistory> wall_history() const;

  // What a checkpoint needs to continue bitwise: the history and the state at the last list
  // build (the lists are a function of it, and so is the time of the next rebuild).
  struct NeighborState {
    std::vector<PairHistory> pairs;
    std::vector<WallHistory> walls;
    std::vector<Vec3> position_at_build;
    std::vector<double> wall_offset_at_build;
  };
  NeighborState neighbor_state() const;
  void restore_neighbor_state(const NeighborState& state);

  // Sorts the particles into cell order and rebuilds every list (history kept).
  void rebuild_neighbors();
  // Call after adding, removing or moving walls by hand: the next step rebuilds every list.
  void invalidate_neighbors() { lists_valid_ = false; }

  // Forces and torques for the current state (used by step(); public for tests and restarts).
  void compute_forces();

 private:
  bool needs_rebuild() const;
  void reorder_spatially(std::vector<PairHistory>& pairs, std::vector<WallHistory>& walls);
  void build_lists(std::span<const Vec3> positions, std::span<const double> wall_offsets);
  void check_periods() const;  // SimulationError when a period is too short for the particles
  void inject(const std::vector<PairHistory>& pairs, const std::vector<WallHistory>& walls);
  // A chunk of rows [lo, hi) and how far its pairs reach: partners in [hi, reach) are written to
  // the chunk's spill buffer, so no two chunks write the same particle and a chunk computes the
  // same numbers whichever thread takes it.
  struct RowChunk {
    std::size_t lo = 0, hi = 0, reach = 0;
  };
  double single_contact_limit(DashpotTiming wall_dashpot) const;
  int threads_for_step() const;
  const std::vector<RowChunk>& row_chunks(int threads);
  std::size_t row_at_work_fraction(double fraction) const;
  void kick_and_drift();
  void forces(bool then_kick);
  void chunk_forces(int thread, int chunk);
  template <bool periodic>
  void pair_forces(int thread, int chunk);
  void scatter(const ContactBatch& batch, const RowChunk& rc, Vec3* spill_force, Vec3* spill_torque);
  void add_rolling_resistance(ContactBatch& batch);
  void wall_forces(int thread, int chunk);
  void reduce_and_kick(int chunk, double half_dt, bool& finite);
  void centre_wall_dashpots(int chunk, double half_dt);
  void centre_sphere_dashpots(std::span<const WallDashpot> mine, std::span<const std::uint32_t> entries,
                              std::vector<Vec3>& change, double half_dt);
  bool half_kick(const RowChunk& rc, double half_dt);  // false: a velocity is not finite
  [[noreturn]] void throw_not_finite() const;
  [[noreturn]] void throw_too_deep() const;
  double max_overlap_ratio() const;  // the deepest overlap / smaller radius, for the message
  // The one pair loop and the one wall loop of what the system reports about its contacts (their
  // forces, hence the stress; the elastic energy; the deepest overlap), over the current lists:
  // visit(i, j, k, d, geometry) for each touching listed pair, k its slot in the list and d the
  // separation x_j - x_i (its minimum image), and
  // visit(wall, c, i, geometry) for each touching candidate c of a wall. The force loop keeps
  // its own, batched for SIMD (force_loop.cpp). Defined in diagnostics.cpp, their only user.
  template <class Visit>
  void for_each_pair_contact(Visit&& visit) const;
  template <class Visit>
  void for_each_wall_contact(Visit&& visit) const;

  ContactLaw particle_law_;
  PeriodicCell periodic_;
  RollingResistance particle_rolling_{ContactParams{}};
  double skin_ = 3.0e-4;
  double dt_ = 1.0e-6;
  DashpotTiming wall_dashpot_ = DashpotTiming::centred;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::size_t rebuilds_ = 0;
  bool lists_valid_ = false;

  NeighborList pairs_;
  std::vector<Vec3> pair_spring_;
  std::vector<Vec3> pair_rolling_;      // the rolling moments, beside the springs (when the law has them)
  std::vector<double> pair_sqrt_mass_;  // sqrt(m_i m_j / (m_i + m_j)) per listed pair, for the dashpots
  std::vector<WallContacts> wall_contacts_;
  std::vector<Vec3> position_at_build_;
  double max_displacement2_ = 0.0;

  // The work of a step in chunks of rows, handed out to the threads by queues. A chunk writes
  // only its own particles and its spill buffer (indexed from its hi); after the barrier each
  // chunk adds the spills that reach into it in chunk order. So the step is race-free, and
  // bitwise reproducible for a given thread count however the chunks fall to the threads.
  std::vector<RowChunk> chunks_;
  bool chunks_valid_ = false;
  ChunkQueue drift_queue_, pair_queue_, reduce_queue_;
  std::vector<std::vector<Vec3>> chunk_spill_force_, chunk_spill_torque_;
  struct WallLoad {  // what one chunk's particles put on one wall
    Vec3 force{};
    int contacts = 0;
    double velocity_response = 0.0;
  };
  // One wall's contacts with one chunk's particles (force_loop.cpp), the law as its own type.
  template <class Law>
  WallLoad wall_contacts(const Law& law, std::size_t wall, int chunk, bool& too_deep);
  std::vector<std::vector<WallLoad>> chunk_wall_load_;
  // Each chunk's wall contacts with a dashpot, centred in its reduction (physics/centred_dashpot.hpp).
  std::vector<std::vector<WallDashpot>> chunk_wall_dashpots_;
  // How centring them changes each contact's force; the contacts of spheres on several walls, and
  // one such sphere's (work space, kept between steps); how many walls each particle touches.
  std::vector<std::vector<Vec3>> chunk_dashpot_change_;
  std::vector<std::vector<std::uint32_t>> chunk_shared_dashpots_;
  std::vector<std::vector<WallDashpot>> chunk_dashpot_group_;
  std::vector<std::uint8_t> wall_contact_count_;  // zero between uses
  std::vector<char> thread_too_deep_;             // an overlap beyond limits.max_overlap_fraction
};

}  // namespace drpack
