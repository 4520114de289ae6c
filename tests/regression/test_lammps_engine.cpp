// The LAMMPS engine end to end through the CLI (tests/regression/data/lammps_tiny.toml: the paper's
// grading in a 25 x 25 x 60 mm box, about 200 spheres): deposition and QVC at mu_c = 0.3 on one MPI
// rank, then the same compaction from the same loose state on two ranks (mpirun), stopped by a
// SIGTERM once it has checkpointed and run again.
//
// What it checks, and the bands:
// - both stages stop on their rule, and each record names the engine and its ranks;
// - the servo holds the platen at 14 kPa (drpack's servo, moving LAMMPS's region): its mean over
//   the stop rule's window within 1 % (the case's compaction.stress_tolerance, which a converged
//   stage has met), and the last instant within 4 %;
// - QVC made the specimen denser than its loose state;
// - the stopped run resumes from its checkpoint (drpack's state; LAMMPS starts again from it);
// - one and two ranks agree on the core porosity within 2 combined standard errors: the
//   decomposition changes the order of LAMMPS's sums, so the two runs part ways like two
//   repeats of one specimen, by less than the specimen's noise; so do one and three ranks (three
//   oversubscribed on a 2-core machine, run straight through).
// Skipped in a build without LAMMPS; the two-rank half is skipped where mpirun is missing or
// cannot start two processes (`mpirun -np 2 true` fails).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "drpack/analysis/porosity.hpp"
#include "drpack/engine/engine.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/results.hpp"
#include "drpack/protocol/specimen.hpp"
#include "support/tiny_compaction.hpp"

namespace drpack::test_lammps_engine {
namespace {

namespace fs = std::filesystem;

// One instant of the platen's stress on 200 spheres, within the window the rule averages: in a
// failed run (the case had the default 2 % then) the samples reached 13.55 kPa (3.2 % low) and it
// ended at 13.68 kPa; in two passing runs they scattered by 0.2 % and 0.7 % (standard deviation).
constexpr double instant_tolerance = 0.04;

double platen_stress(const test::TinyCompaction& run) {
  const Checkpoint c = read_checkpoint(run.state());
  for (const Wall& w : c.specimen.walls)
    if (w.name == platen_wall) return w.normal_stress();
  ADD_FAILURE() << "no platen in " << run.state();
  return 0.0;
}

bool contains(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return all.find(text) != std::string::npos;
}

// The launcher, or none where mpirun is missing or cannot start `ranks` processes at all here.
std::string mpirun(int ranks) {
  // Open MPI refuses root (CI's containers) without --allow-run-as-root.
  const std::string launcher = std::string("mpirun") + (::geteuid() == 0 ? " --allow-run-as-root" : "") +
                               " --oversubscribe -np " + std::to_string(ranks);
  if (std::system((launcher + " true > /dev/null 2>&1").c_str()) != 0) return {};
  return launcher;
}

TEST(LammpsEngineCase, CompactsUnderTheServoOnOneTwoAndThreeRanks) {
  if (!lammps_engine_available()) GTEST_SKIP() << "built without LAMMPS";
  const test::TinyCompaction one = test::compact_tiny_case("lammps_tiny", "drpack-lammps-1", /*fresh=*/true);
  ASSERT_EQ(one.status, 0) << "see " << one.out << ".log";
  const StageRecord loose = read_stage_record(one.result("loose"));
  const StageRecord dense = read_stage_record(one.result("compact/mu_0.300000"));
  EXPECT_TRUE(loose.converged);
  EXPECT_TRUE(dense.converged);
  EXPECT_EQ(loose.engine, "lammps, 1 MPI rank");
  EXPECT_EQ(dense.engine, "lammps, 1 MPI rank");
  EXPECT_NEAR(platen_stress(one), 14.0e3, instant_tolerance * 14.0e3);
  const PorosityEstimate n1 = dense.porosity_for_dr;
  EXPECT_LT(n1.value, loose.porosity_for_dr.value);
  EXPECT_GT(n1.standard_error, 0.0);

  const std::string launcher = mpirun(2);
  if (launcher.empty()) GTEST_SKIP() << "no working mpirun: the two-rank half is not run";
  const fs::path two_dir = fs::temp_directory_path() / "drpack-lammps-2";
  fs::remove_all(two_dir);
  fs::create_directories(two_dir);
  fs::copy(one.out + "/loose", two_dir / "loose", fs::copy_options::recursive);  // the same loose state
  // Stopped by SIGTERM to mpirun once its first checkpoint is written (every 2 s here), then run
  // again: it resumes from drpack's checkpoint.
  const std::string stage = (two_dir / "compact/mu_0.300000").string();
  const std::string stop = "sh -c '" + launcher +
                           " " DRPACK_BINARY " compact " DRPACK_SOURCE_DIR
                           "/tests/regression/data/lammps_tiny.toml --mu 0.3 --threads 1 -o " +
                           two_dir.string() + " > " + two_dir.string() +
                           ".log 2>&1 & pid=$!; while kill -0 $pid 2> /dev/null && [ ! -f " + stage +
                           "/checkpoint.drpk ]; do sleep 0.2; done; sleep 1; kill -TERM $pid; wait $pid'";
  EXPECT_NE(std::system(stop.c_str()), 0) << "the run was not stopped";
  ASSERT_TRUE(fs::exists(stage + "/checkpoint.drpk"));
  const test::TinyCompaction two = test::compact_tiny_case("lammps_tiny", "drpack-lammps-2", false, launcher);
  ASSERT_EQ(two.status, 0) << "see " << two.out << ".log";
  EXPECT_TRUE(contains(two.out + ".log", "resuming from the checkpoint"));
  EXPECT_FALSE(fs::exists(stage + "/checkpoint.drpk"));  // gone with the finished stage
  const StageRecord dense2 = read_stage_record(two.result("compact/mu_0.300000"));
  EXPECT_TRUE(dense2.converged);
  EXPECT_EQ(dense2.engine, "lammps, 2 MPI ranks");
  EXPECT_EQ(read_stage_record(two.result("loose")).engine, "lammps, 1 MPI rank");  // reused, not rerun
  EXPECT_NEAR(platen_stress(two), 14.0e3, instant_tolerance * 14.0e3);
  const PorosityEstimate n2 = dense2.porosity_for_dr;
  EXPECT_LT(std::abs(n1.value - n2.value), 2.0 * std::hypot(n1.standard_error, n2.standard_error))
      << n1.value << " +- " << n1.standard_error << " on one rank, " << n2.value << " +- "
      << n2.standard_error << " on two";

  // Three ranks on this machine's two cores (oversubscribed): the same compaction from the same
  // loose state, run straight through, agrees with one rank as two ranks do.
  const std::string launcher3 = mpirun(3);
  if (launcher3.empty())
    GTEST_SKIP() << "mpirun cannot start three processes: the three-rank part is not run";
  const fs::path three_dir = fs::temp_directory_path() / "drpack-lammps-3";
  fs::remove_all(three_dir);
  fs::create_directories(three_dir);
  fs::copy(one.out + "/loose", three_dir / "loose", fs::copy_options::recursive);
  const test::TinyCompaction three =
      test::compact_tiny_case("lammps_tiny", "drpack-lammps-3", false, launcher3);
  ASSERT_EQ(three.status, 0) << "see " << three.out << ".log";
  const StageRecord dense3 = read_stage_record(three.result("compact/mu_0.300000"));
  EXPECT_TRUE(dense3.converged);
  EXPECT_EQ(dense3.engine, "lammps, 3 MPI ranks");
  EXPECT_NEAR(platen_stress(three), 14.0e3, instant_tolerance * 14.0e3);
  const PorosityEstimate n3 = dense3.porosity_for_dr;
  EXPECT_LT(std::abs(n1.value - n3.value), 2.0 * std::hypot(n1.standard_error, n3.standard_error))
      << n1.value << " +- " << n1.standard_error << " on one rank, " << n3.value << " +- "
      << n3.standard_error << " on three";
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The sweep under mpirun in groups of ranks (issue #32): calibration.parallel_runs 2 on 3 ranks
// splits them into rank 0 alone and a group of two. mu_c = 0 (always in the sweep), the longest,
// runs on the two while rank 0 runs 0.3 and 0.5 (plan_sweep_groups). The loose state is
// deposited on one rank first: three ranks oversubscribed on two cores deposit it slowly. The
// sweep (`drpack calibrate`) is stopped by a SIGTERM to mpirun once a compaction has checkpointed,
// and the whole run (`drpack run`, with a target) resumes it and runs the sweep in groups once;
// each record and the summary's sweep rows name the ranks that ran them; and rank 0's mu_c = 0.3
// agrees with the same compaction run alone from the same loose state, within 2 combined errors
// as in the test above.
TEST(LammpsEngineCase, TheSweepRunsInGroupsOfRanksSideBySideAndResumes) {
  if (!lammps_engine_available()) GTEST_SKIP() << "built without LAMMPS";
  const std::string launcher = mpirun(3);
  if (launcher.empty()) GTEST_SKIP() << "mpirun cannot start three processes: the groups are not run";
  const fs::path dir = fs::temp_directory_path() / "drpack-lammps-groups";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // lammps_tiny.toml with a three-point sweep, its grading's path made absolute.
  std::string text = text_of(DRPACK_SOURCE_DIR "/tests/regression/data/lammps_tiny.toml");
  const std::string relative = "../../../data/";
  text.replace(text.find(relative), relative.size(), DRPACK_SOURCE_DIR "/data/");
  const std::string case_file = (dir / "case.toml").string();
  std::ofstream(case_file) << text << "\n[calibration]\nfrictions = [0.3, 0.5]\nparallel_runs = 2\n"
                           << "\n[target]\ndr = 0.5\ntolerance = 0.3\nmax_iterations = 1\n";
  const std::string out = (dir / "run").string(), log = out + ".log";
  ASSERT_EQ(
      std::system(
          (DRPACK_BINARY " deposit " + case_file + " --threads 1 -o " + out + " > " + log + " 2>&1").c_str()),
      0)
      << "see " << log;
  const std::string calibrate =
      launcher + " " DRPACK_BINARY " calibrate " + case_file + " --threads 1 -o " + out;
  const std::string stop = "sh -c '" + calibrate + " >> " + log +
                           " 2>&1 & pid=$!; while kill -0 $pid 2> /dev/null && [ -z \"$(ls " + out +
                           "/compact/*/checkpoint.drpk 2> /dev/null)\" ]; do sleep 0.2; done; sleep 1; "
                           "kill -TERM $pid; wait $pid'";
  EXPECT_NE(std::system(stop.c_str()), 0) << "the run was not stopped";
  // The whole run resumes it: the sweep in groups once (the target asks for the sweep again and
  // has it from memory), then the target's compaction on all three ranks (one: the tiny case
  // resolves Dr to about 0.2, so the loop would only chase noise).
  const std::string run_log = out + ".run.log";
  ASSERT_EQ(std::system((launcher + " " DRPACK_BINARY " run " + case_file + " --threads 1 -o " + out + " > " +
                         run_log + " 2>&1")
                            .c_str()),
            0)
      << "see " << run_log;
  const std::string text_of_run = text_of(run_log);
  const std::string groups_line = "3 compactions in 2 groups of the 3 MPI ranks side by side";
  EXPECT_NE(text_of_run.find(groups_line), std::string::npos);
  EXPECT_EQ(text_of_run.find(groups_line), text_of_run.rfind(groups_line)) << "the sweep ran twice";
  EXPECT_TRUE(contains(run_log, "resuming from the checkpoint"));
  const RunSummary summary = read_summary(out + "/summary.json");
  ASSERT_EQ(summary.sweep.size(), 3u);
  EXPECT_EQ(summary.sweep[0].engine, "lammps, 2 MPI ranks");  // mu_c = 0
  EXPECT_EQ(summary.sweep[1].engine, "lammps, 1 MPI rank");
  EXPECT_EQ(summary.engine, "lammps, 1 MPI rank");  // the loose state, deposited on one rank
  ASSERT_TRUE(summary.target.has_value());
  EXPECT_FALSE(summary.target->iterations.empty());
  const auto record = [&](const char* mu) {
    return read_stage_record(out + "/compact/mu_" + mu + "/result.json");
  };
  const StageRecord zero = record("0.000000"), group = record("0.300000");
  EXPECT_EQ(zero.engine, "lammps, 2 MPI ranks");
  EXPECT_EQ(group.engine, "lammps, 1 MPI rank");
  EXPECT_EQ(record("0.500000").engine, "lammps, 1 MPI rank");
  EXPECT_TRUE(zero.converged && group.converged);
  for (const char* mu : {"0.000000", "0.300000", "0.500000"})
    EXPECT_FALSE(fs::exists(out + "/compact/mu_" + mu + "/checkpoint.drpk")) << mu;

  const std::string one = (dir / "one").string();
  fs::create_directories(one);
  fs::copy(out + "/loose", one + "/loose", fs::copy_options::recursive);
  ASSERT_EQ(std::system((DRPACK_BINARY " compact " + case_file + " --mu 0.3 --threads 1 -o " + one + " > " +
                         one + ".log 2>&1")
                            .c_str()),
            0)
      << "see " << one << ".log";
  const PorosityEstimate n1 = read_stage_record(one + "/compact/mu_0.300000/result.json").porosity_for_dr,
                         ng = group.porosity_for_dr;
  EXPECT_LT(std::abs(n1.value - ng.value), 2.0 * std::hypot(n1.standard_error, ng.standard_error))
      << n1.value << " +- " << n1.standard_error << " alone, " << ng.value << " +- " << ng.standard_error
      << " in the sweep's group";
}

// `drpack bench --platen-kpa` runs a compaction's blocks on the LAMMPS engine (the servo platen on
// the bed, 64-step blocks with its mean force) and reports drpack's share of their wall time,
// which issue #32's benchmark reads (scripts/bench/bench_lammps_engine.sh compaction).
TEST(LammpsEngineCase, TheBenchRunsACompactionsBlocksAndReportsDrpacksShare) {
  if (!lammps_engine_available()) GTEST_SKIP() << "built without LAMMPS";
  const test::TinyCompaction one = test::compact_tiny_case("lammps_tiny", "drpack-lammps-1", /*fresh=*/false);
  ASSERT_EQ(one.status, 0) << "see " << one.out << ".log";
  const std::string out = one.out + "-bench.json";
  const std::string cmd = std::string(DRPACK_BINARY) + " bench --packing " + one.out +
                          "/loose/state.drpk --steps 8000 --platen-kpa 14 --engine lammps --json > " + out +
                          " 2> " + out + ".log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["engine"].get<std::string>(), "lammps, 1 MPI rank");
  const double share = j["drpack_share_of_advance"].get<double>();
  EXPECT_GT(share, 0.0);
  EXPECT_LT(share, 1.0);
  // The platen went down with the slumping bed and rests on it (the stress on this loose bed of
  // 200 spheres comes and goes as its top sphere gives way).
  const Checkpoint loose = read_checkpoint(one.out + "/loose/state.drpk");
  const double platen = j["platen_height_m"].get<double>();
  EXPECT_LT(platen, bed_height(loose.specimen.particles.position, loose.specimen.particles.radius) - 1e-4);
  EXPECT_NEAR(platen, j["bed_height_m"].get<double>(), 1e-5);
}

// Between blocks each rank measures its own atoms (with its ghosts for their contacts), and rank 0
// adds the sums (issue #32): what a stage's samples and checks read equals what the gathered state
// gives, to rounding, and the sphere's CN exactly, on 1, 2 and 3 ranks (3 oversubscribed), in the
// walled box and in the periodic cell (whose images cross the ranks). `drpack bench` makes both
// readings of one state (measures_where_the_particles_are).
TEST(LammpsEngineCase, EachRankMeasuresItsOwnAtomsAsTheGatheredStateIsMeasured) {
  if (!lammps_engine_available()) GTEST_SKIP() << "built without LAMMPS";
  for (const auto& [name, folder] :
       {std::pair{"lammps_tiny", "drpack-lammps-1"}, {"periodic_tiny", "drpack-periodic"}}) {
    const test::TinyCompaction bed = test::compact_tiny_case(name, folder, /*fresh=*/false);
    ASSERT_EQ(bed.status, 0) << "see " << bed.out << ".log";
    for (int ranks = 1; ranks <= 3; ++ranks) {
      const std::string launcher = ranks == 1 ? "" : mpirun(ranks);
      if (ranks > 1 && launcher.empty()) continue;
      const std::string out = bed.out + "-measures-" + std::to_string(ranks) + ".json";
      const std::string cmd = launcher + (launcher.empty() ? "" : " ") + DRPACK_BINARY + " bench --packing " +
                              bed.out +
                              "/loose/state.drpk --steps 500 --platen-kpa 14 --engine lammps --json > " +
                              out + " 2> " + out + ".log";
      ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
      std::ifstream in(out);
      const nlohmann::json m = nlohmann::json::parse(in)["measures_where_the_particles_are"];
      const std::string where = std::string(name) + " on " + std::to_string(ranks) + " rank(s)";
      EXPECT_LT(m["max_relative_difference"].get<double>(), 1e-9) << where;
      EXPECT_EQ(m["sphere_cn"][0].get<double>(), m["sphere_cn"][1].get<double>()) << where;
      EXPECT_GT(m["sphere_cn"][1].get<double>(), 2.0) << where;  // the sphere holds a packing
      EXPECT_EQ(m["sphere_centres"][0], m["sphere_centres"][1]) << where;
      EXPECT_EQ(m["core_centres"][0], m["core_centres"][1]) << where;
    }
  }
}

}  // namespace
}  // namespace drpack::test_lammps_engine
