#pragma once
// Who advances a specimen: drpack's own time loop (own_engine.hpp), or another code (LAMMPS
// through its library). The protocols drive either through this interface and read the
// SpecimenState between calls (walls and their loads, clock) and the particles' measures
// (measure()), so they never know which one runs. Each engine keeps what only it needs (lists, the contacts'
// springs, the threads' work) and hands the contact history back into the state when asked.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "drpack/engine/specimen_state.hpp"
#include "drpack/engine/state_measures.hpp"

namespace drpack {

enum class EngineKind : std::uint8_t { drpack, lammps };

// The one place a backend's name becomes its kind (engine.backend, --engine, the benchmark's
// --engine): throws InputError(field) for an unknown name, and for "lammps" in a build without it.
EngineKind engine_kind(std::string_view name, const std::string& field);
const char* engine_name(EngineKind kind);

// How an engine integrates the wall contacts' dashpots: LAMMPS at the half-step velocity (lagged),
// drpack's own engine at the full-step one (physics/centred_dashpot.hpp). The automatic time
// step's safety factor follows from it.
DashpotTiming wall_dashpot_timing(EngineKind kind);

class Engine {
 public:
  virtual ~Engine() = default;
  // Advances `specimen` by `steps` time steps; on return its particles, walls (offsets, forces,
  // contacts) and clock are the new state. The first call for a specimen starts from the contact
  // history it holds.
  virtual void advance(SpecimenState& specimen, std::uint64_t steps) = 0;
  // The same, for a caller that reads only the moving walls (their loads, offsets), the clock and
  // measure() until its next advance(): an engine whose particles live elsewhere (LAMMPS's ranks)
  // may leave the specimen's particles and its fixed walls' loads as they were until then, or
  // until store_history() or finish(), or leave the particles' moving fields (positions,
  // velocities, spins, forces, torques) and the contact history empty, keeping the radii, masses
  // and ids. The stage loop advances so.
  virtual void advance_walls_only(SpecimenState& specimen, std::uint64_t steps) { advance(specimen, steps); }
  // The particles' energies, unbalanced force, bed height and the request's packing sums, where
  // the particles are: by default over the specimen's own.
  virtual StateMeasures measure(const SpecimenState& specimen, const PackingSumsRequest& request) const {
    return measure_particles(specimen, request);
  }
  // The most steps one advance() of this specimen takes: a caller that must see every step (a stop
  // criterion's running mean) sees every this many.
  virtual std::uint64_t max_steps_per_advance(const SpecimenState& specimen) const = 0;
  virtual std::string name() const = 0;
  // Writes the contact history this engine carries into specimen.contacts, for a checkpoint.
  virtual void store_history(SpecimenState& specimen) const = 0;
  // At a stage's end: leaves `specimen` as drpack's own engine would, ready for what reads it next
  // (its history stored, the forces in its particles).
  virtual void finish(SpecimenState& specimen) { store_history(specimen); }
};

// Whether this build has the LAMMPS engine (CMake found liblammps).
bool lammps_engine_available();

// Refuses, by the law's own keys (`key` is "material.particle" or "material.wall"), what the
// kind's engine cannot run: the LAMMPS engine runs the linear law without rolling resistance, and
// a damping that Tsuji's form gives (engine/lammps_law.hpp). The case file's reader and the
// LAMMPS engine (for specimens made in code) both ask here.
void check_engine_runs(EngineKind kind, const ContactParams& law, const std::string& key);

// A fresh engine of the given kind for one stage (drpack's own: OwnEngine, own_engine.hpp). `log_path`: where
// LAMMPS writes its log (its errors end the process after writing there). A kind is only made by
// engine_kind(), which refuses LAMMPS in a build without it.
std::shared_ptr<Engine> make_engine(EngineKind kind, const std::string& log_path);

}  // namespace drpack
