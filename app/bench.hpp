#pragma once
#include <string>

namespace drpack::cli {

struct BenchOptions {
  std::string packing;
  int threads = 1;
  int steps = 20000;
  double time_step = 1.0e-6;  // s: the peers' step for this case (PEERS.md)
  int tile = 1;               // copies of the packing along x and along y (tile x tile in all)
  bool json = false;
  std::string engine = "drpack";  // or "lammps": the LAMMPS engine, in blocks as a stage runs it
  double platen_stress = 0.0;     // Pa; > 0: a servo platen on the bed at this stress, as QVC's
};

// Times the engine on a settled packing in its box with the paper's Table 1 contacts and gravity,
// and reports whether the bed stayed settled at that step (kinetic energy, unbalanced force).
// `tile` > 1 lays copies of the packing side by side in a box that many times wider and deeper,
// for the cost of larger beds (the seams, where the walls were, settle in the warm-up), and the
// resident memory per sphere is reported with the throughput (under mpirun, rank 0's).
// With a platen stress the lid becomes QVC's servo platen on the bed's top (a compaction's blocks:
// the LAMMPS engine then runs 64-step blocks with the platen's mean force), and the LAMMPS
// engine's runs report drpack's share of their wall time.
void run_bench(const BenchOptions& o);

}  // namespace drpack::cli
