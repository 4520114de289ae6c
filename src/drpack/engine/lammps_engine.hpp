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
// on the loads it measured at the block's start, and LAMMPS moves the region linearly to where
// the copy ends. A controller holds its command for the block, so the loads it divides by are
// those of the block (springs over the block's steps, dashpots once): it removes its fraction of
// the stress error per block, as it does per step in drpack's engine.
// After each block drpack gathers positions, velocities, spins and forces, and measures each
// wall's load with its own law on them (normal force, contacts, response), so stop criteria,
// samples and analysis read the same SpecimenState either engine leaves.
// Not carried: the tangential springs. LAMMPS starts each stage with none, and the specimen it
// leaves has none, so a resumed or following stage starts from its contacts' normal forces only
// (LAMMPS 29 Sep 2021 crashed reading back its own restarts of pair granular's history: tried and
// taken out, docs/lammps.md).
// Under mpirun only rank 0 runs this; the other ranks serve its LAMMPS calls (lammps_link.hpp).
#include <memory>
#include <string>
#include <vector>

#include "drpack/engine/engine.hpp"
#include "drpack/engine/lammps_link.hpp"

namespace drpack {

class LammpsEngine final : public Engine {
 public:
  explicit LammpsEngine(std::string log_path);
  LammpsEngine(const LammpsEngine&) = delete;
  LammpsEngine& operator=(const LammpsEngine&) = delete;

  void advance(SpecimenState& specimen, std::uint64_t steps) override;
  // 4 steps while a wall moves (its controller's update: docs/lammps.md says why), else 256.
  std::uint64_t max_steps_per_advance(const SpecimenState& specimen) const override;
  // Builds drpack's lists afresh on the state LAMMPS left, without the history they held when the
  // stage began (it is not this state's), and computes its forces (springs at zero).
  void finish(SpecimenState& specimen) override;
  // The springs stay in LAMMPS: the specimen's history is its lists where it stands, none carried.
  void store_history(SpecimenState& specimen) const override;
  // "lammps", with its ranks once started: "lammps, 2 MPI ranks".
  std::string name() const override;

 private:
  void start(const SpecimenState& specimen);
  void create_atoms(const SpecimenState& specimen);
  // Sets each moving wall's region path for the next `steps` and returns where the walls end.
  std::vector<Wall> move_walls(const SpecimenState& specimen, std::uint64_t steps);
  void gather(SpecimenState& specimen);
  std::uint64_t steps_before_new_contact(const SpecimenState& specimen, std::uint64_t steps) const;
  void run_block(SpecimenState& specimen, std::uint64_t steps);

  std::string log_path_;
  std::vector<std::size_t> slot_;  // particle i is LAMMPS's atom slot_[i] + 1 (its stable id)
  std::unique_ptr<LammpsLink> lammps_;
  std::uint64_t runs_ = 0;            // LAMMPS run commands so far: the first sets up, the others continue
  std::vector<double> start_offset_;  // each wall's offset when its region was defined
  std::vector<double> buffer_;
};

}  // namespace drpack
