#pragma once
// Every call drpack makes into LAMMPS, made on every MPI rank. Only rank 0 runs drpack itself
// (the protocols, the analysis, every file and log line); the other ranks wait in
// serve_lammps_ranks() and make each call rank 0 broadcasts to them, so that LAMMPS, whose calls
// are collective, decomposes the domain over all ranks while drpack's logic runs once. What the
// protocols measure between blocks, every rank measures on its own atoms (measure). While the
// ranks run in groups (rank_groups.hpp), each group's first rank is its group's rank 0.
// Built only with the LAMMPS engine.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "drpack/engine/rank_groups.hpp"
#include "drpack/engine/state_measures.hpp"

namespace drpack {

// Receives, on rank 0, the array `k` of close_and_gather's list: 3 values per atom, atom id a's at
// 3 (a - 1).
using AtomArrayPlacer = std::function<void(std::size_t k, const std::vector<double>& by_id)>;

class LammpsLink {
 public:
  // Opens LAMMPS on every rank; `log_path` is LAMMPS's log (written by its rank 0).
  explicit LammpsLink(const std::string& log_path);
  ~LammpsLink();  // closes it on every rank
  LammpsLink(const LammpsLink&) = delete;
  LammpsLink& operator=(const LammpsLink&) = delete;

  // One input line. A LAMMPS built without exceptions (Debian's) ends the process on an error,
  // after writing it to the log; one built with them makes this throw SimulationError.
  void command(const std::string& line);
  // Atoms `id[i]` (from 1) of type `type[i]`; x and v hold 3 values per atom. Every rank receives
  // them all and keeps those in its sub-domain. Returns the number LAMMPS holds afterwards.
  double create_atoms(const std::vector<int>& id, const std::vector<int>& type, const std::vector<double>& x,
                      const std::vector<double>& v);
  // A per-atom property of `count` doubles per atom (atom_modify map array). The scatter sets it
  // for the atoms `id` (data: `count` values for each), sent to every rank, each setting its own;
  // the gather brings every atom's, by id, from each rank's own atoms to rank 0 alone (no rank but
  // 0 holds all of them).
  void scatter(const std::string& name, int count, const std::vector<int>& id,
               const std::vector<double>& data);
  void gather(const std::string& name, int count, std::vector<double>& data);
  // Closes LAMMPS on every rank, each first keeping its own atoms' per-atom arrays `names` (3
  // values per atom each); then they come to rank 0 by atom id, one at a time, each handed to
  // `place` there. Rank 0 thus holds the whole state without LAMMPS's memory beside it. No call
  // but the destructor may follow.
  void close_and_gather(const std::vector<std::string>& names, const AtomArrayPlacer& place);

  // Every rank takes the sums of its own atoms (with its ghosts for their contacts: they reach
  // the neighbour skin beyond a contact, so `request.cn_tolerance` must not exceed it), and rank 0
  // gets them added, and the highest top of all; the other ranks get nothing. LAMMPS's forces
  // hold the weight, and `gravity` is |g|.
  PartSums measure(const PackingSumsRequest& request, double gravity);

  double step() const;  // the current time step number
  // A compute's global values, made current on every rank (a compute reduce sums over the ranks,
  // so all of them take part): its scalar when n is 1 (a reduce of one input gives a scalar),
  // else the first n elements of its vector.
  std::vector<double> compute_global(const std::string& compute, int n);
  // Element i (from 0) of a fix's global vector, as LAMMPS last computed it. Read on this rank
  // alone: the value is already summed over all ranks, so no other rank takes part.
  double fix_vector(const std::string& fix, int i) const;
  int ranks() const { return ranks_; }

 private:
  void* lmp_ = nullptr;
  std::string log_path_;
  int ranks_ = 1;
};

// On an MPI rank other than 0 (a process started by mpirun): serves rank 0's LAMMPS calls until
// rank 0 releases it, then returns true (the process should end); when rank 0 splits the ranks
// into groups (run_in_rank_groups), this rank runs `work` if it is its group's first, else serves
// that one. On rank 0, or without MPI, returns false at once.
bool serve_lammps_ranks(const GroupWork& work);
// On rank 0, once at the end (also after an error): lets the other ranks return.
void release_lammps_ranks();

}  // namespace drpack
