#pragma once
// Who advances a System: drpack's own time loop, or another code (LAMMPS through its library).
// The protocols drive either through this interface and read the state from the System between
// calls (particles, walls and their loads, clock), so they never know which one runs.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "drpack/engine/system.hpp"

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
  // Advances `system` by `steps` time steps; on return its particles, walls (offsets, forces,
  // contacts) and clock are the new state.
  virtual void advance(System& system, std::uint64_t steps) = 0;
  // The most steps one advance() of this system takes: a caller that must see every step (a stop
  // criterion's running mean) sees every this many.
  virtual std::uint64_t max_steps_per_advance(const System& system) const = 0;
  virtual std::string name() const = 0;
  // At a stage's end: leaves `system` as drpack's own engine would, ready for what reads it next
  // (the specimen's stress needs its contact lists and forces).
  virtual void finish(System& system) { (void)system; }
};

// drpack's own engine: System::step(), one step per call.
class OwnEngine final : public Engine {
 public:
  void advance(System& system, std::uint64_t steps) override { system.run(steps); }
  std::uint64_t max_steps_per_advance(const System&) const override { return 1; }
  std::string name() const override { return engine_name(EngineKind::drpack); }
};

// Whether this build has the LAMMPS engine (CMake found liblammps).
bool lammps_engine_available();

// Refuses, by the law's own keys (`key` is "material.particle" or "material.wall"), what the
// kind's engine cannot run: the LAMMPS engine runs the linear law without rolling resistance, and
// a damping that Tsuji's form gives (engine/lammps_law.hpp). The case file's reader and the
// LAMMPS engine (for systems made in code) both ask here.
void check_engine_runs(EngineKind kind, const ContactParams& law, const std::string& key);

// A fresh engine of the given kind for one stage. `log_path`: where LAMMPS writes its log (its
// errors end the process after writing there). A kind is only made by engine_kind(), which
// refuses LAMMPS in a build without it.
std::shared_ptr<Engine> make_engine(EngineKind kind, const std::string& log_path);

}  // namespace drpack
