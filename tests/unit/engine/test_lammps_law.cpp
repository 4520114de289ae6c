// drpack's laws in LAMMPS's words: the damping mapping of PEERS.md and the law's text.
#include "drpack/engine/lammps_law.hpp"

#include <gtest/gtest.h>

#include "drpack/core/error.hpp"

namespace drpack {
namespace {

TEST(LammpsLaw, TsujiRestitutionGivesTheDampingRatio) {
  // PEERS.md: e = 0.076939 gives alpha = 1, a damping ratio of 0.5.
  EXPECT_NEAR(tsuji_restitution_for_damping_ratio(0.5), 0.076939, 1e-6);
  EXPECT_EQ(tsuji_restitution_for_damping_ratio(0.0), 1.0);  // the least damping Tsuji gives
  for (double beta : {0.01, 0.1, 0.3, 0.5, 0.6})
    EXPECT_NEAR(tsuji_alpha(tsuji_restitution_for_damping_ratio(beta)), 2.0 * beta, 1e-12);
  EXPECT_THROW(tsuji_restitution_for_damping_ratio(0.7), InputError);
}

TEST(LammpsLaw, NamesTheFieldOfADampingItCannotExpress) {
  ContactParams p;
  p.normal_damping_ratio = 0.9;
  try {
    lammps_granular_law(p, "material.particle.damping_normal");
    FAIL() << "a damping ratio of 0.9 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "material.particle.damping_normal");
  }
}

TEST(LammpsLaw, WritesTheTableOneLaw) {
  const ContactParams p{1.0e6, 4.0e5, 0.8, 0.5, 0.5, false};
  // x_t = 0.5 sqrt(4e5) / (0.5 sqrt(1e6)) = 0.632456 (PEERS.md).
  EXPECT_EQ(lammps_pair_coeff(p),
            "hooke 1000000 0.0769386997 tangential linear_history 400000 0.632455532 0.8 damping tsuji");
}

}  // namespace
}  // namespace drpack
