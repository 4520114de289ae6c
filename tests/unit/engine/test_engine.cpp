// The engine seam: a backend's name becomes its kind in one place, which refuses what this build
// or the kind's engine cannot run, and every stage advances through an engine.
#include <gtest/gtest.h>

#include "drpack/core/error.hpp"
#include "drpack/engine/engine.hpp"
#include "drpack/engine/rank_groups.hpp"
#include "drpack/protocol/stage.hpp"

namespace drpack {
namespace {

std::string refused_field(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

// The sweep's groups of MPI ranks are contiguous, as equal as the count allows, none empty.
TEST(RankGroups, RanksSplitIntoContiguousNearlyEqualGroups) {
  const std::vector<int> five_in_three = {0, 1, 1, 2, 2};
  for (int r = 0; r < 5; ++r) EXPECT_EQ(group_of_rank(r, 5, 3), five_in_three[r]) << "rank " << r;
  for (int r = 0; r < 4; ++r) EXPECT_EQ(group_of_rank(r, 4, 4), r);
  for (int r = 0; r < 4; ++r) EXPECT_EQ(group_of_rank(r, 4, 1), 0);
  EXPECT_EQ(world_ranks(), 1);  // outside mpirun
}

TEST(EngineKind, NamesRoundTripAndUnknownOnesAreRefusedByField) {
  EXPECT_EQ(engine_kind("drpack", "engine.backend"), EngineKind::drpack);
  EXPECT_STREQ(engine_name(EngineKind::drpack), "drpack");
  EXPECT_EQ(refused_field([] { engine_kind("pfc", "--engine"); }), "--engine");
  if (lammps_engine_available()) {
    EXPECT_EQ(engine_kind("lammps", "--engine"), EngineKind::lammps);
    EXPECT_STREQ(engine_name(EngineKind::lammps), "lammps");
  } else {
    EXPECT_EQ(refused_field([] { engine_kind("lammps", "--engine"); }), "--engine");
  }
}

TEST(EngineKind, LammpsDashpotsLagAndOwnOnesAreCentred) {
  EXPECT_EQ(wall_dashpot_timing(EngineKind::drpack), DashpotTiming::centred);
  EXPECT_EQ(wall_dashpot_timing(EngineKind::lammps), DashpotTiming::lagged);
}

TEST(EngineKind, OnlyTheLammpsEngineRefusesLawsItCannotRun) {
  ContactParams rolling{1.0e6, 4.0e5, 0.5, 0.3, 0.3, false};
  rolling.rolling_friction = 0.1;
  EXPECT_NO_THROW(check_engine_runs(EngineKind::drpack, rolling, "material.particle"));
  EXPECT_EQ(refused_field([&] { check_engine_runs(EngineKind::lammps, rolling, "material.particle"); }),
            "material.particle.rolling_friction");
  ContactParams overdamped{1.0e6, 4.0e5, 0.5, 0.9, 0.3, false};  // beyond Tsuji's 0.6364
  EXPECT_EQ(refused_field([&] { check_engine_runs(EngineKind::lammps, overdamped, "material.wall"); }),
            "material.wall.damping_normal");
}

TEST(EngineKind, AStageAdvancesThroughItsOwnEngineByDefault) {
  const StageHooks hooks;
  ASSERT_NE(hooks.engine, nullptr);
  EXPECT_EQ(hooks.engine->name(), "drpack");
}

}  // namespace
}  // namespace drpack
