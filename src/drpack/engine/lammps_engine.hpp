#pragma once
// The LAMMPS engine: one LAMMPS instance (liblammps, its GRANULAR package) advances a stage, and
// drpack reads the state back between blocks of steps. Built only where CMake finds liblammps.
//
// What LAMMPS is given, from the specimen at the first advance():
// - the spheres (positions, velocities, spins, radii, masses) as atoms of atom_style sphere;
// - the particle law as pair granular (hooke + linear_history + Tsuji damping, mapped as
//   ../shared/reference/PEERS.md states), and each wall's law on its wall/gran fix;
// - each plane wall as a region plane under fix wall/gran/region, a cylinder as a region
//   cylinder; x and y periodic where the specimen's cell is, the other sides shrink-wrapped;
// - gravity, the time step and the neighbour skin.
// A wall with a motion (the servo platen, the vibration table's floor) moves as drpack's own
// WallMotion says: before each block drpack advances a copy of the wall through the block's steps
// on the loads it measured at the block's start, and LAMMPS moves the region linearly to where the
// copy ends, and a block is cut where a new contact would carry a tenth of the load the wall's
// motion holds (steps_before_new_contact). While a wall moves the blocks are 64 steps, ending on
// LAMMPS's multiples of 64, and the force a moving wall reads is its mean over the last 64 steps,
// which LAMMPS sums over its ranks (fix wall/gran/region's contacts, compute reduce, fix
// ave/time): a contact rings with a period of a few steps, and an instant read once per block
// would catch it at a random phase. Within 128 steps of a wall's first contact the mean still
// holds the steps before it, and the wall reads its force now. A controller's gain is the one it
// has in drpack's engine (the response of one step), and its command is held for the block
// (docs/lammps.md: a gain for the whole block made the platen 3 times slower to reach its stress).
// After each block drpack reads each moving wall's load (contacts, force, response) as LAMMPS's
// sums over its ranks (read_wall_loads). A stage's samples, checks and progress lines read the
// particles' sums (measure: each rank over its own atoms, added on rank 0), so nothing is gathered
// during a stage. While LAMMPS holds the particles, the specimen keeps their radii, masses and ids
// alone (release): rank 0 never holds the whole state beside its share of LAMMPS. Positions,
// velocities, spins and forces, and the fixed walls' loads, come back to rank 0 for a checkpoint
// and on advance() (store_history, gather), and at the stage's end after LAMMPS has closed
// (finish), so that analysis reads the same SpecimenState either engine leaves.
// Not carried: the tangential springs. LAMMPS starts each stage with none, and the specimen it
// leaves has none, so a resumed or following stage starts from its contacts' normal forces only
// (LAMMPS 29 Sep 2021 crashed reading back its own restarts of pair granular's history: tried and
// taken out, docs/lammps.md).
// Under mpirun only rank 0 runs this; the other ranks serve its LAMMPS calls, and measure their own
// atoms for it (lammps_link.hpp).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "drpack/engine/engine.hpp"
#include "drpack/engine/lammps_link.hpp"

namespace drpack {

class LammpsEngine final : public Engine {
 public:
  // `atoms_per_chunk`: how many spheres LAMMPS receives at a time at a stage's start (create_atoms).
  explicit LammpsEngine(std::string log_path, std::size_t atoms_per_chunk = std::size_t{1} << 16);
  LammpsEngine(const LammpsEngine&) = delete;
  LammpsEngine& operator=(const LammpsEngine&) = delete;

  void advance(SpecimenState& specimen, std::uint64_t steps) override;
  // Leaves the particles where LAMMPS has them (no gather, the costly part of a block on several
  // ranks) until the next advance(), store_history() or finish() brings them back.
  void advance_walls_only(SpecimenState& specimen, std::uint64_t steps) override;
  // Each rank measures its own atoms and rank 0 adds their sums (LammpsLink::measure): no gather.
  StateMeasures measure(const SpecimenState& specimen, const PackingSumsRequest& request) const override;
  // 64 steps while a wall moves (its controller's update: docs/lammps.md says why), else 256.
  std::uint64_t max_steps_per_advance(const SpecimenState& specimen) const override;
  // Builds drpack's lists afresh on the state LAMMPS left, without the history they held when the
  // stage began (it is not this state's), and computes its forces (springs at zero).
  void finish(SpecimenState& specimen) override;
  // The springs stay in LAMMPS: the specimen's history is its lists where it stands, none carried.
  void store_history(SpecimenState& specimen) const override;
  // "lammps", with its ranks once started: "lammps, 2 MPI ranks".
  std::string name() const override;
  // Wall seconds in advance() and measure() so far, and of those inside LAMMPS's run commands: the
  // rest is drpack's own share of a block (the walls' loads and paths, the measures, a gather)
  // (issue #32 asks it to stay at most 5 %).
  double advance_seconds() const { return advance_seconds_; }
  double lammps_run_seconds() const { return run_seconds_; }

 private:
  void start(SpecimenState& specimen);
  void create_atoms(const SpecimenState& specimen);
  // Sets each moving wall's region path for the next `steps` and returns where the walls end.
  std::vector<Wall> move_walls(const SpecimenState& specimen, std::uint64_t steps);
  // While LAMMPS holds the particles, the specimen keeps their radii, masses and ids alone (and
  // no contact history): rank 0 does not hold the whole state beside its share of LAMMPS.
  void release(SpecimenState& specimen) const;
  // Brings the particles back from LAMMPS when a block has run since the last time.
  void gather(SpecimenState& specimen) const;
  // `by_id`'s 3 values per atom, in the specimen's order.
  void place_by_id(const std::vector<double>& by_id, std::vector<Vec3>& into) const;
  std::uint64_t steps_before_new_contact(const SpecimenState& specimen, std::uint64_t steps) const;
  void run_block(SpecimenState& specimen, std::uint64_t steps);

  std::string log_path_;
  std::size_t atoms_per_chunk_;
  std::vector<std::size_t> slot_;       // particle i is LAMMPS's atom slot_[i] + 1 (its stable id)
  std::unique_ptr<LammpsLink> lammps_;  // from the first advance() to finish()
  int ranks_ = 0;                       // LAMMPS's, once started
  std::uint64_t runs_ = 0;              // LAMMPS run commands so far: the first (start()'s run 0) sets up
  std::vector<double> start_offset_;    // each wall's offset when its region was defined
  std::uint64_t step_ = 0;              // LAMMPS's step count (it starts each stage at 0)
  std::vector<std::uint64_t> touching_steps_;  // of each wall: steps since its contacts began
  // Each moving wall's loads for its controller (the force as the class comment says), and
  // that force alone.
  void controller_loads(SpecimenState& s) const;
  enum class WallsRead { moving, fixed, all };
  void read_wall_loads(SpecimenState& s, WallsRead which) const;
  void read_mean_loads(SpecimenState& s) const;
  mutable std::vector<double> buffer_;
  mutable bool particles_stale_ = false;
  mutable double advance_seconds_ = 0.0;
  double run_seconds_ = 0.0;
};

}  // namespace drpack
