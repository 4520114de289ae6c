#include "bench.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "drpack/analysis/coordination.hpp"
#include "drpack/core/error.hpp"
#include "drpack/engine/own_engine.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/exports.hpp"
#include "drpack/protocol/compact.hpp"
#include "drpack/protocol/specimen.hpp"
#ifdef DRPACK_HAVE_LAMMPS
#include "drpack/engine/lammps_engine.hpp"
#endif

namespace drpack::cli {

namespace {

// The walls enclose the spheres to the whole mm; spheres at a wall overlap it (about a um), so an
// extent just over a whole mm is that mm, not the next one (which would free the bed).
double walled_extent(const std::vector<Vec3>& x, const std::vector<double>& r, double Vec3::*axis) {
  double m = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) m = std::max(m, x[i].*axis + r[i]);
  return std::ceil(m * 1000.0 - 1e-3) / 1000.0;
}

// The packing laid out `tile` x `tile` times side by side in `box`. A state of a periodic cell
// stays one (its copies join across the faces), with each centre wrapped into the cell; any other
// packing gets side walls at its extent.
ParticleStore load(const std::string& path, int tile, Container& box) {
  std::vector<Vec3> x;
  std::vector<double> r;
  PeriodicCell cell;
  if (std::filesystem::path(path).extension() == ".drpk") {
    const Checkpoint c = read_checkpoint(path);
    x = c.specimen.particles.position;
    r = c.specimen.particles.radius;
    cell = c.specimen.cell;
  } else {
    const SpecimenData d = read_specimen(path, ExportFormat::csv);
    x = d.position;
    r = d.radius;
  }
  if (x.empty()) throw InputError(path, "the packing holds no spheres");
  for (Vec3& p : x) p = cell.wrap(p);
  const double lx = cell.periodic(0) ? cell.lx : walled_extent(x, r, &Vec3::x);
  const double ly = cell.periodic(1) ? cell.ly : walled_extent(x, r, &Vec3::y);
  ParticleStore p;
  for (int a = 0; a < tile; ++a)
    for (int b = 0; b < tile; ++b)
      for (std::size_t i = 0; i < x.size(); ++i) p.add(x[i] + Vec3{a * lx, b * ly, 0.0}, r[i], 2650.0);
  box = {tile * lx, tile * ly, 3.0 * lx};
  if (cell.active()) box.shape = &periodic_shape();
  return p;
}

// That what the engine measures where its particles are (on LAMMPS, each rank over its own atoms
// and its ghosts) is what the same state gives once gathered, after one more step (on LAMMPS in a
// new instance, the run having ended as a stage does): the largest
// relative difference over the energies, the unbalanced force, the bed's height and a centred
// sphere's and the core's readings, with the sphere's CN both ways.
nlohmann::json measures_where_they_are(Engine& engine, SpecimenState& s, const Container& box,
                                       GrainSizes sizes) {
  engine.advance_walls_only(s, 1);
  AnalysisSettings centred;
  centred.sphere_centre = {0.5 * box.lx, 0.5 * box.ly, 0.5 * engine.measure(s, {}).bed_height};
  const StateMeasures there = measure_stage(engine, s, centred, box, sizes, true);
  engine.advance(s, 0);  // the particles, back in the specimen with LAMMPS's forces
  const StateMeasures here = measure_stage(engine, s, centred, box, sizes, true);  // over the specimen's
  double worst = 0.0;
  for (const auto& [a, b] : {std::pair{there.kinetic_energy, here.kinetic_energy},
                             {there.translational_kinetic_energy, here.translational_kinetic_energy},
                             {there.unbalanced_force_ratio, here.unbalanced_force_ratio},
                             {there.bed_height, here.bed_height},
                             {there.sphere.porosity, here.sphere.porosity},
                             {there.core.porosity.value, here.core.porosity.value},
                             {there.core.porosity.standard_error, here.core.porosity.standard_error}})
    worst = std::max(worst, std::abs(a - b) / std::max(std::abs(b), 1e-300));
  return {{"max_relative_difference", worst},
          {"sphere_cn", {there.sphere.coordination_number, here.sphere.coordination_number}},
          {"sphere_centres", {there.sphere.particles, here.sphere.particles}},
          {"core_centres", {there.core.particles, here.core.particles}}};
}

}  // namespace

void run_bench(const BenchOptions& o) {
  if (o.threads < 1) throw InputError("--threads", "must be at least 1");
  if (o.steps < 1) throw InputError("--steps", "must be at least 1");
  if (!(o.time_step > 0.0 && o.time_step < 1.0)) throw InputError("--time-step", "must be in (0, 1) s");
  if (o.tile < 1 || o.tile > 64) throw InputError("--tile", "must be in [1, 64]");
  if (!(o.platen_stress >= 0.0 && o.platen_stress < 1e9))
    throw InputError("--platen-kpa", "must be at least 0 (0: no platen) and below 10^6 kPa");
  omp_set_num_threads(o.threads);
  Container box;
  ParticleStore p = load(o.packing, o.tile, box);
  EngineSettings engine;
  engine.time_step = o.time_step;
  SpecimenState s = make_container_specimen(std::move(p), box, Material{}, engine);
  if (o.platen_stress > 0.0) {
    place_platen(s, box);
    ServoSettings servo;
    servo.target_stress = o.platen_stress;
    find_wall(s, platen_wall)->motion = make_servo(s, servo);
  }
  const EngineKind kind = engine_kind(o.engine, "--engine");
  const std::shared_ptr<Engine> runner =
      make_engine(kind, (std::filesystem::temp_directory_path() / "drpack-bench-lammps.log").string());
  // As a stage runs it: in blocks, the walls read back after each, the core's porosity measured
  // every 2 048 steps (a stage's checks, 2 ms apart, at about this bed's step); the measured run
  // ends as a stage does (finish: the particles back in the specimen).
  const GrainSizes sizes = grain_sizes(s.particles.radius);
  const auto run = [&](std::uint64_t steps) {
    for (std::uint64_t done = 0; done < steps;) {
      const std::uint64_t n = std::min(steps - done, runner->max_steps_per_advance(s));
      done += n;
      runner->advance_walls_only(s, n);
      if (done % 2048 < n) measure_stage(*runner, s, AnalysisSettings{}, box, sizes, false);
    }
  };
  run(2000);  // rebuild the contact history the file does not carry
  // drpack's own engine reports its lists; another engine keeps its own.
  const auto* own = dynamic_cast<const OwnEngine*>(runner.get());
  const std::size_t rebuilds0 = own ? own->neighbor_rebuilds() : 0;
#ifdef DRPACK_HAVE_LAMMPS
  const auto* lammps = dynamic_cast<const LammpsEngine*>(runner.get());
  const double advance0 = lammps ? lammps->advance_seconds() : 0.0,
               run0 = lammps ? lammps->lammps_run_seconds() : 0.0;
#endif
  const auto t0 = std::chrono::steady_clock::now();
  run(static_cast<std::uint64_t>(o.steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  runner->finish(s);  // outside the rate, as the rates before it were taken; inside drpack's share
  // The peak resident set of the run itself, before the checks below count the contacts anew.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);  // in KiB on Linux
  const double rate = static_cast<double>(s.particles.size()) * o.steps / wall;
  nlohmann::json j = {{"particles", s.particles.size()},
                      {"steps", o.steps},
                      {"threads", o.threads},
                      {"engine", runner->name()},
                      {"wall_seconds", wall},
                      {"particle_steps_per_second", rate},
                      {"time_step_s", s.time_step},
                      {"box_m", {box.lx, box.ly, box.lz}},  // what a peer must use too
                      {"periodic", box.periodic_cell().active()}};
#ifdef DRPACK_HAVE_LAMMPS
  if (lammps) {
    const double advance = lammps->advance_seconds() - advance0,
                 in_runs = lammps->lammps_run_seconds() - run0;
    j["drpack_share_of_advance"] = (advance - in_runs) / advance;  // drpack's work between LAMMPS's runs
  }
#endif
  // The platen as the measured run left it (the check below starts LAMMPS again, without springs).
  if (const Wall* platen = o.platen_stress > 0.0 ? find_wall(s, platen_wall) : nullptr) {
    j["platen_stress_pa"] = platen->normal_stress();
    j["platen_height_m"] = -platen->offset;
    j["bed_height_m"] = bed_height(s.particles.position, s.particles.radius);
  }
  j["measures_where_the_particles_are"] = measures_where_they_are(*runner, s, box, sizes);  // after the share
  if (own) {
    j["neighbor_pairs"] = own->neighbor_pairs();
    j["neighbor_rebuilds"] = own->neighbor_rebuilds() - rebuilds0;
  }
  // That the bed stayed settled: its contacts held and it did not move.
  const auto cn = contact_counts(s.particles.position, s.particles.radius, 0.0, s.cell);
  j["coordination_number"] = coordination_stats(cn).mean;
  j["kinetic_energy_j"] = kinetic_energy(s);
  j["peak_resident_bytes_per_sphere"] = 1024.0 * static_cast<double>(usage.ru_maxrss) / s.particles.size();
  j["unbalanced_force_ratio"] = unbalanced_force_ratio(s);
  j["critical_time_step_s"] = critical_time_step(s);
  if (o.json)
    std::cout << j.dump() << "\n";
  else
    spdlog::info("{} particles, {} steps, {} threads: {:.3f} s, {:.3e} particle-steps/s", s.particles.size(),
                 o.steps, o.threads, wall, rate);
}

}  // namespace drpack::cli
