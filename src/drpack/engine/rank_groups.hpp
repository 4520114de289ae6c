#pragma once
// The sweep's compactions side by side under mpirun (issue #32): the ranks split into groups,
// each group's first rank runs a share of the work with its LAMMPS engines on its group alone
// (the group's other ranks serve it as all of them serve rank 0 otherwise: lammps_link.hpp), and
// rank 0 collects what each group made. Without the LAMMPS engine, or outside mpirun, there is
// one rank, and so one group.
#include <functional>
#include <string>
#include <vector>

namespace drpack {

// The processes mpirun started: 1 outside mpirun, or in a drpack built without LAMMPS.
int world_ranks();

// A group's share of the work, run on its first rank: `payload` is what rank 0 sent every rank,
// and the reply goes back to rank 0. It must not throw (the reply carries an error), since the
// other groups go on and every rank must reach the collection.
using GroupWork = std::function<std::string(int group, const std::string& payload)>;

// On rank 0, while the other ranks serve it: splits the ranks into `groups` (1 to world_ranks())
// contiguous groups, as equal as the count allows, runs `work` on each group's first rank (rank 0
// runs group 0's) and returns every group's reply, by group. The other ranks run their share
// with the work they were handed when they began to serve (serve_lammps_ranks).
std::vector<std::string> run_in_rank_groups(int groups, const std::string& payload, const GroupWork& work);

// When `ranks` split into `groups` contiguous groups: group g holds ranks first_rank_of_group(g)
// to first_rank_of_group(g + 1) - 1, and each rank is in group_of_rank.
int first_rank_of_group(int group, int ranks, int groups);
int group_of_rank(int rank, int ranks, int groups);

}  // namespace drpack
