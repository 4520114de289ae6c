#pragma once
// drpack's own engine: velocity Verlet over the specimen, one step per call. A step reads like the
// algorithm:
//   half-kick and drift -> walls move -> neighbour update if needed -> forces -> half-kick.
// It keeps what only it needs: the neighbour lists with the springs they carry, the threads' work
// partition and their buffers. The specimen itself (specimen_state.hpp) is the caller's.
// One concern per source file: own_engine.cpp (binding a specimen, step()), integrator.cpp,
// contact_history.cpp (lists, reordering, the springs' records), force_loop.cpp,
// work_partition.cpp (rows into chunks for the threads) and diagnostics.cpp (reports, errors).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "drpack/engine/chunk_queue.hpp"
#include "drpack/engine/engine.hpp"
#include "drpack/neighbor/verlet_list.hpp"
#include "drpack/physics/centred_dashpot.hpp"
#include "drpack/physics/rolling_resistance.hpp"

namespace drpack {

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
  int wall = -1;  // index into SpecimenState::walls, or -1 for a particle pair
  Vec3 branch;    // m
  Vec3 force;     // N, on particle i
};

// Every touching contact of `specimen` with its force now, its springs as its contact history
// holds them (read, not advanced), and the elastic energy in its normal springs, J: reports on
// a specimen as any engine left it, or as read from a file. The specimen is not changed.
std::vector<ContactForce> contact_forces(const SpecimenState& specimen);
double elastic_energy(const SpecimenState& specimen);

class OwnEngine final : public Engine {
 public:
  // When the wall contacts' dashpots act: centred (the default, physics/centred_dashpot.hpp), or
  // lagged as in velocity Verlet (what LAMMPS does, so the engine that stands in for it says so).
  explicit OwnEngine(DashpotTiming wall_dashpot = DashpotTiming::centred) : wall_dashpot_(wall_dashpot) {}

  void advance(SpecimenState& specimen, std::uint64_t steps) override;
  std::uint64_t max_steps_per_advance(const SpecimenState&) const override { return 1; }
  std::string name() const override { return engine_name(EngineKind::drpack); }
  void store_history(SpecimenState& specimen) const override;

  // Forces and torques for the specimen now, without a step (tests, decks, the LAMMPS engine's end).
  void compute_forces(SpecimenState& specimen);
  // Lists for the specimen from its contact history, or on its positions now when it holds none,
  // without moving or reordering a particle: what the reports below read.
  void load(const SpecimenState& specimen);
  // Sorts the particles into cell order and rebuilds every list (history kept).
  void rebuild_neighbors(SpecimenState& specimen);

  // Reports on the specimen this engine last advanced, computed or loaded (SimulationError for
  // another): its touching contacts as contact_forces() above, its elastic energy, and the history
  // its lists carry now.
  std::vector<ContactForce> contact_forces(const SpecimenState& specimen) const;
  double elastic_energy(const SpecimenState& specimen) const;
  ContactHistory history() const;
  std::size_t neighbor_rebuilds() const { return rebuilds_; }
  std::size_t neighbor_pairs() const { return pairs_.pairs(); }

 private:
  using PairHistory = ContactHistory::Pair;
  using WallHistory = ContactHistory::WallContact;
  // The specimen the lists are for; a new one is loaded from its contact history.
  void bind(SpecimenState& specimen);
  void require_bound(const SpecimenState& specimen) const;
  void restore(const ContactHistory& history);
  void step();
  void rebuild();
  std::vector<PairHistory> pair_history() const;
  std::vector<WallHistory> wall_history() const;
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
  // The one pair loop and the one wall loop of what the engine reports about its contacts (their
  // forces, hence the stress; the elastic energy; the deepest overlap), over the current lists:
  // visit(i, j, k, d, geometry) for each touching listed pair, k its slot in the list and d the
  // separation x_j - x_i (its minimum image), and
  // visit(wall, c, i, geometry) for each touching candidate c of a wall. The force loop keeps
  // its own, batched for SIMD (force_loop.cpp). Defined in diagnostics.cpp, their only user.
  template <class Visit>
  void for_each_pair_contact(Visit&& visit) const;
  template <class Visit>
  void for_each_wall_contact(Visit&& visit) const;

  // Read by every kernel; the reports and load() only read through it.
  SpecimenState* s_ = nullptr;
  RollingResistance particle_rolling_{ContactParams{}};  // of s_'s particle law, at the last bind
  DashpotTiming wall_dashpot_ = DashpotTiming::centred;
  std::size_t rebuilds_ = 0;
  bool lists_valid_ = false;
  double skin_at_build_ = 0.0;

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
