#include "drpack/engine/lammps_link.hpp"

#define LAMMPS_LIB_MPI  // lammps_open() on a communicator
#include <lammps/library.h>
#include <mpi.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <thread>
#include <type_traits>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

namespace {

enum Op : int {
  open_op = 1,
  command_op,
  create_atoms_op,
  scatter_op,
  gather_op,
  compute_global_op,
  measure_op,
  close_op,
  close_and_gather_op,
  groups_op,
  release_op
};

// A process started by mpirun (Open MPI, MPICH, PMIx): MPI is started before any work, so that
// the ranks find out who they are. Otherwise MPI starts with the first LAMMPS instance.
bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

bool mpi_running() {
  int on = 0, off = 0;
  MPI_Initialized(&on);
  MPI_Finalized(&off);
  return on && !off;
}

// The ranks LAMMPS runs on and drpack's calls go to: the world, or this rank's group while the
// groups run (run_in_rank_groups); its rank 0 makes the calls, the others serve them.
MPI_Comm link_comm = MPI_COMM_WORLD;

int of(MPI_Comm comm, int (*what)(MPI_Comm, int*)) {
  if (!mpi_running()) return what == MPI_Comm_rank ? 0 : 1;
  int v = 0;
  what(comm, &v);
  return v;
}
int world_rank() { return of(MPI_COMM_WORLD, MPI_Comm_rank); }
int link_rank() { return of(link_comm, MPI_Comm_rank); }
int link_size() { return of(link_comm, MPI_Comm_size); }

void finalize_at_exit() {
  static const bool registered = [] { return std::atexit(lammps_mpi_finalize) == 0; }();
  (void)registered;
}

// Rank 0 sends, the others receive (no-ops on one rank).
void share(int& v) {
  if (link_size() > 1) MPI_Bcast(&v, 1, MPI_INT, 0, link_comm);
}
void share(std::string& s) {
  int n = static_cast<int>(s.size());
  share(n);
  s.resize(static_cast<std::size_t>(n));
  if (link_size() > 1) MPI_Bcast(s.data(), n, MPI_CHAR, 0, link_comm);
}
template <class T>
void share(std::vector<T>& v) {
  int n = static_cast<int>(v.size());
  share(n);
  v.resize(static_cast<std::size_t>(n));
  if (link_size() > 1) MPI_Bcast(v.data(), static_cast<int>(n * sizeof(T)), MPI_BYTE, 0, link_comm);
}
void announce(int op) { share(op); }

// The calls themselves, the same on every rank.
void* do_open(std::string log_path) {
  share(log_path);
  const char* args[] = {"drpack", "-log", log_path.c_str(), "-screen", "none", "-nocite"};
  if (!mpi_running()) return lammps_open_no_mpi(6, const_cast<char**>(args), nullptr);
  return lammps_open(6, const_cast<char**>(args), link_comm, nullptr);
}
void do_command(void* lmp, std::string line) {
  share(line);
  lammps_command(lmp, line.c_str());
}
void do_create_atoms(void* lmp, std::vector<int> id, std::vector<int> type, std::vector<double> x,
                     std::vector<double> v) {
  share(id), share(type), share(x), share(v);
  lammps_create_atoms(lmp, static_cast<int>(id.size()), id.data(), type.data(), x.data(), v.data(), nullptr,
                      0);
}
void do_scatter(void* lmp, std::string name, int count, std::vector<int> id, std::vector<double> data) {
  share(name), share(count), share(id), share(data);
  lammps_scatter_atoms_subset(lmp, name.data(), 1, count, static_cast<int>(id.size()), id.data(),
                              data.data());
}
// Each rank sends its own atoms' ids and values (`count` per atom) to rank 0 alone, which places
// them by id (lammps_gather_atoms instead sums a whole copy over every rank: N values on each of
// them).
void gather_by_id(const int* id, int nlocal, const double* local, int count, std::size_t natoms,
                  std::vector<double>& data) {
  const int ranks = link_size();
  std::vector<int> counts(static_cast<std::size_t>(ranks)), offsets(counts.size());
  if (ranks > 1)
    MPI_Gather(&nlocal, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, link_comm);
  else
    counts[0] = nlocal;
  std::vector<int> ids;
  std::vector<double> received;
  const bool root = link_rank() == 0;
  if (root) {
    int total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) offsets[r] = total, total += counts[r];
    ids.resize(static_cast<std::size_t>(total));
    received.resize(static_cast<std::size_t>(total) * count);
  }
  if (ranks > 1) {
    MPI_Gatherv(id, nlocal, MPI_INT, ids.data(), counts.data(), offsets.data(), MPI_INT, 0, link_comm);
    for (std::size_t r = 0; r < counts.size(); ++r) counts[r] *= count, offsets[r] *= count;
    MPI_Gatherv(local, nlocal * count, MPI_DOUBLE, received.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                0, link_comm);
  } else {
    ids.assign(id, id + nlocal);
    received.assign(local, local + static_cast<std::size_t>(nlocal) * count);
  }
  if (!root) return;
  if (ids.size() != natoms)
    throw SimulationError(fmt::format("LAMMPS's ranks hold {} of its {} atoms", ids.size(), natoms));
  data.resize(natoms * count);
  for (std::size_t k = 0; k < ids.size(); ++k)
    for (int c = 0; c < count; ++c)
      data[static_cast<std::size_t>(ids[k] - 1) * count + c] = received[k * count + c];
}

int local_atoms(void* lmp) {
  if (lammps_extract_setting(lmp, "tagint") != 4)
    throw SimulationError("the LAMMPS engine needs a LAMMPS whose atom ids are 32-bit (tagint int)");
  return *static_cast<int*>(lammps_extract_global(lmp, "nlocal"));
}

// A per-atom vector is a double*, an array a double** whose rows are one contiguous block.
const double* local_values(void* lmp, const std::string& name, int count, int nlocal) {
  void* values = lammps_extract_atom(lmp, name.c_str());
  if (!values) throw SimulationError(fmt::format("LAMMPS has no per-atom {}", name));
  return nlocal == 0 ? nullptr : count == 1 ? static_cast<double*>(values) : static_cast<double**>(values)[0];
}

void do_gather(void* lmp, std::string name, int count, std::vector<double>& data) {
  share(name), share(count);
  const int nlocal = local_atoms(lmp);
  const int* id = static_cast<int*>(lammps_extract_atom(lmp, "id"));
  gather_by_id(id, nlocal, local_values(lmp, name, count, nlocal), count,
               static_cast<std::size_t>(lammps_get_natoms(lmp)), data);
}

// Every rank keeps its own atoms' arrays (3 values per atom each) and closes LAMMPS, so that rank
// 0 receives them without LAMMPS's memory beside them; then they come to rank 0 one at a time.
void do_close_and_gather(void* lmp, std::vector<std::string> names, const AtomArrayPlacer& place) {
  int n = static_cast<int>(names.size());
  share(n);
  names.resize(static_cast<std::size_t>(n));
  for (std::string& name : names) share(name);
  const int nlocal = local_atoms(lmp);
  const auto* id_of = static_cast<int*>(lammps_extract_atom(lmp, "id"));
  const std::vector<int> id(id_of, id_of + nlocal);
  std::vector<std::vector<double>> kept;
  for (const std::string& name : names) {
    const double* values = local_values(lmp, name, 3, nlocal);
    kept.emplace_back(values, values + 3 * static_cast<std::size_t>(nlocal));
  }
  const auto natoms = static_cast<std::size_t>(lammps_get_natoms(lmp));
  lammps_close(lmp);
  std::vector<double> data;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    gather_by_id(id.data(), nlocal, kept[k].data(), 3, natoms, data);
    std::vector<double>().swap(kept[k]);
    if (link_rank() == 0) place(k, data);
  }
}

// LAMMPS computes the values on every rank if they are not current; the pointer is LAMMPS's own.
// type: 0 the global scalar, 1 the global vector (LMP_TYPE_SCALAR, LMP_TYPE_VECTOR).
const double* do_compute_global(void* lmp, std::string id, int type) {
  share(id), share(type);
  return static_cast<const double*>(lammps_extract_compute(lmp, id.data(), 0, type));
}

template <class T>
void share(T& value) requires std::is_trivially_copyable_v<T> {
  if (link_size() > 1) MPI_Bcast(&value, sizeof value, MPI_BYTE, 0, link_comm);
}

// LAMMPS's per-atom array of 3 doubles (contiguous rows) for the first n atoms.
std::vector<Vec3> vectors_of(void* lmp, const char* name, int n) {
  auto* rows = static_cast<double**>(lammps_extract_atom(lmp, name));
  std::vector<Vec3> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[i] = {rows[0][3 * i], rows[0][3 * i + 1], rows[0][3 * i + 2]};
  return out;
}

// This rank's sums; rank 0's are returned with every rank's added.
PartSums do_measure(void* lmp, PackingSumsRequest request, double gravity) {
  share(request), share(gravity);
  const int nlocal = *static_cast<int*>(lammps_extract_global(lmp, "nlocal"));
  const int nall = nlocal + *static_cast<int*>(lammps_extract_global(lmp, "nghost"));
  const std::vector<Vec3> x = vectors_of(lmp, "x", nall), v = vectors_of(lmp, "v", nlocal),
                          omega = vectors_of(lmp, "omega", nlocal), f = vectors_of(lmp, "f", nlocal);
  const auto* radius_of = static_cast<double*>(lammps_extract_atom(lmp, "radius"));
  const auto* mass_of = static_cast<double*>(lammps_extract_atom(lmp, "rmass"));
  const std::vector<double> radius(radius_of, radius_of + nall), mass(mass_of, mass_of + nlocal);
  std::vector<double> inv_inertia(static_cast<std::size_t>(nlocal));
  for (int i = 0; i < nlocal; ++i)
    inv_inertia[i] = 1.0 / (0.4 * mass[i] * radius[i] * radius[i]);  // LAMMPS's
  const ParticlePart part{.position = x,
                          .radius = radius,
                          .owned = static_cast<std::size_t>(nlocal),
                          .contact_cell = {},
                          .velocity = v,
                          .angular_velocity = omega,
                          .force = f,
                          .mass = mass,
                          .inv_inertia = inv_inertia,
                          .weight_missing = {},
                          .gravity = gravity};
  PartSums mine = part_sums(part, request);
  if (link_size() == 1) return mine;
  PartSums all;
  all.sums.resize(mine.sums.size());
  const bool root = link_rank() == 0;
  MPI_Reduce(mine.sums.data(), root ? all.sums.data() : nullptr, static_cast<int>(mine.sums.size()),
             MPI_DOUBLE, MPI_SUM, 0, link_comm);
  MPI_Reduce(&mine.top, root ? &all.top : nullptr, 1, MPI_DOUBLE, MPI_MAX, 0, link_comm);
  return all;
}

}  // namespace

LammpsLink::LammpsLink(const std::string& log_path) : log_path_(log_path) {
  announce(open_op);
  lmp_ = do_open(log_path);
  if (!lmp_) throw SimulationError("LAMMPS did not start (lammps_open_no_mpi)");
  finalize_at_exit();
  ranks_ = link_size();
}

LammpsLink::~LammpsLink() {
  if (!lmp_) return;
  announce(close_op);
  lammps_close(lmp_);
}

void LammpsLink::close_and_gather(const std::vector<std::string>& names, const AtomArrayPlacer& place) {
  announce(close_and_gather_op);
  do_close_and_gather(lmp_, names, place);
  lmp_ = nullptr;
}

void LammpsLink::command(const std::string& line) {
  announce(command_op);
  do_command(lmp_, line);
  if (lammps_has_error(lmp_)) {
    char message[1024] = {};
    lammps_get_last_error_message(lmp_, message, sizeof message);
    throw SimulationError(fmt::format("LAMMPS refused '{}': {} (see {})", line, message, log_path_));
  }
}

double LammpsLink::create_atoms(const std::vector<int>& id, const std::vector<int>& type,
                                const std::vector<double>& x, const std::vector<double>& v) {
  announce(create_atoms_op);
  do_create_atoms(lmp_, id, type, x, v);
  return lammps_get_natoms(lmp_);
}

void LammpsLink::scatter(const std::string& name, int count, const std::vector<int>& id,
                         const std::vector<double>& data) {
  announce(scatter_op);
  do_scatter(lmp_, name, count, id, data);
}

void LammpsLink::gather(const std::string& name, int count, std::vector<double>& data) {
  announce(gather_op);
  do_gather(lmp_, name, count, data);
}

PartSums LammpsLink::measure(const PackingSumsRequest& request, double gravity) {
  announce(measure_op);
  return do_measure(lmp_, request, gravity);
}

double LammpsLink::step() const { return lammps_get_thermo(lmp_, const_cast<char*>("step")); }

std::vector<double> LammpsLink::compute_global(const std::string& compute, int n) {
  announce(compute_global_op);
  const double* v = do_compute_global(lmp_, compute, n == 1 ? 0 : 1);
  if (!v) throw SimulationError(fmt::format("LAMMPS has no global values from compute {}", compute));
  return {v, v + n};
}

double LammpsLink::fix_vector(const std::string& fix, int i) const {
  // A global vector's element comes back in memory LAMMPS allocated for it (its library API).
  auto* value = static_cast<double*>(lammps_extract_fix(lmp_, fix.c_str(), 0, 1, i, 0));
  if (!value) throw SimulationError(fmt::format("LAMMPS has no global vector from fix {}", fix));
  const double v = *value;
  lammps_free(value);
  return v;
}

namespace {

// Serves the calls of link_comm's rank 0 until it releases this rank.
void serve(const GroupWork& work);

// A rank whose group has finished waits for the slowest group, maybe for minutes: it tests its
// request every millisecond instead of in MPI's spin, leaving its core to the groups still running
// (measured: docs/lammps.md, "The sweep runs side by side in groups of ranks").
void wait_idly(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

// Every rank, once rank 0 has announced the groups: its group's share, then every group's reply
// to rank 0, where they are returned by group (empty elsewhere).
std::vector<std::string> run_share(int groups, std::string payload, const GroupWork& work) {
  share(groups), share(payload);
  const int rank = world_rank(), ranks = world_ranks();
  const int group = group_of_rank(rank, ranks, groups);
  MPI_Comm group_comm = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, group, rank, &group_comm);
  link_comm = group_comm;
  std::string reply;
  if (link_rank() == 0) {
    try {
      reply = work(group, payload);
    } catch (const std::exception& e) {  // broke the contract: the group's reply is lost, not the run
      std::fprintf(stderr, "drpack: rank %d's share of the work failed: %s\n", rank, e.what());
    }
    announce(release_op);
  } else {
    serve(work);
  }
  link_comm = MPI_COMM_WORLD;
  MPI_Comm_free(&group_comm);
  int size = static_cast<int>(reply.size());
  std::vector<int> sizes(static_cast<std::size_t>(ranks)), offsets(sizes.size());
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Igather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
  wait_idly(request);
  std::string all;
  if (rank == 0) {
    long total = 0;
    for (std::size_t r = 0; r < sizes.size(); ++r) offsets[r] = static_cast<int>(total), total += sizes[r];
    if (total > std::numeric_limits<int>::max())
      throw SimulationError("the groups' replies exceed what one MPI message carries (2 GB)");
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Igatherv(reply.data(), size, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0,
               MPI_COMM_WORLD, &request);
  wait_idly(request);
  std::vector<std::string> replies;
  if (rank != 0) return replies;
  for (int g = 0; g < groups; ++g) {
    const auto leader = static_cast<std::size_t>(first_rank_of_group(g, ranks, groups));
    replies.push_back(
        all.substr(static_cast<std::size_t>(offsets[leader]), static_cast<std::size_t>(sizes[leader])));
  }
  return replies;
}

void serve(const GroupWork& work) {
  void* lmp = nullptr;
  std::vector<double> scratch;
  for (;;) {
    int op = 0;
    share(op);
    switch (op) {
      case open_op:
        lmp = do_open({});
        break;
      case command_op:
        do_command(lmp, {});
        break;
      case create_atoms_op:
        do_create_atoms(lmp, {}, {}, {}, {});
        break;
      case scatter_op:
        do_scatter(lmp, {}, 0, {}, {});
        break;
      case gather_op:
        do_gather(lmp, {}, 0, scratch);
        break;
      case compute_global_op:
        do_compute_global(lmp, {}, 0);
        break;
      case measure_op:
        do_measure(lmp, {}, 0.0);
        break;
      case close_op:
        lammps_close(lmp), lmp = nullptr;
        break;
      case close_and_gather_op:
        do_close_and_gather(lmp, {}, {}), lmp = nullptr;
        break;
      case groups_op:
        run_share(0, {}, work);
        break;
      default:
        return;  // released
    }
  }
}

}  // namespace

int world_ranks() { return of(MPI_COMM_WORLD, MPI_Comm_size); }

std::vector<std::string> run_in_rank_groups(int groups, const std::string& payload, const GroupWork& work) {
  if (groups < 1 || groups > world_ranks() || link_comm != MPI_COMM_WORLD)
    throw SimulationError(fmt::format("{} groups of {} ranks cannot be made here", groups, world_ranks()));
  if (world_ranks() == 1) return {work(0, payload)};
  announce(groups_op);
  return run_share(groups, payload, work);
}

bool serve_lammps_ranks(const GroupWork& work) {
  if (!mpi_running() && launched_by_mpirun()) {
    lammps_mpi_init();
    finalize_at_exit();
  }
  if (world_rank() == 0) return false;
  // mpirun passes a stop request to every rank; rank 0 alone acts on it (it checkpoints, then
  // releases these ranks), so the others must not end before it. A group's first rank running
  // its share takes the request as `work` says.
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  serve(work);
  return true;
}

void release_lammps_ranks() {
  if (world_rank() == 0 && world_ranks() > 1) announce(release_op);
}

}  // namespace drpack
