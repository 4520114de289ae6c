// What docs/architecture.md's recipe "Add a contact law" asks of every law, checked for each
// model the case file can name: the case file reads it, the batch the pair loop evaluates is the
// scalar law bitwise, the tangential force obeys Coulomb, the time step respects its stability
// limit, and the state file keeps every parameter. A new law joins `models` below; its closed
// forms go in a verification test of its own (as tests/verification/test_hertz_mindlin.cpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "drpack/core/error.hpp"
#include "drpack/core/rng.hpp"
#include "drpack/io/case_config.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/physics/contact_law.hpp"
#include "support/builders.hpp"

namespace drpack::law_contract {
namespace {

struct Model {
  const char* name;      // as material.contact_model names it
  const char* material;  // what else the case file must say for it
};
const Model models[] = {
    {"linear", "particle = { friction = 0.3 }\n"},
    {"hertz_mindlin",
     "particle = { friction = 0.3, youngs_modulus_MPa = 100.0, poisson_ratio = 0.3, restitution = 0.4 }\n"},
};

class LawContract : public ::testing::TestWithParam<Model> {
 protected:
  // The law as the case file gives it: this checks the recipe's case-file step first.
  static ContactParams params() {
    const std::string text = std::string("[grading]\npoints = [[3.0, 0.0], [6.5, 100.0]]\n[material]\n") +
                             "contact_model = \"" + GetParam().name + "\"\n" + GetParam().material;
    return parse_case(text, "law.toml", DRPACK_SOURCE_DIR).material.particle_particle;
  }
};

TEST_P(LawContract, TheCaseFileNamesIt) {
  const ContactParams p = params();
  EXPECT_EQ(p.friction, 0.3);
  EXPECT_EQ(ContactLaw(p).params().model, p.model);
}

// Random touching pairs through the batch and through the scalar law, which the walls and the
// contact reports use: the same force, torques and spring, bit for bit; and |F_t| <= mu F_n.
TEST_P(LawContract, TheBatchIsTheScalarLawAndObeysCoulomb) {
  const ContactParams p = params();
  const ContactLaw law(p);
  Rng rng(5);
  ContactBatch b;
  b.size = ContactBatch::capacity;
  b.worst_excess = 0.0;
  std::vector<Vec3> spring_in;
  for (int c = 0; c < b.size; ++c) {
    b.ri[c] = rng.uniform(1e-3, 3e-3), b.rj[c] = rng.uniform(1e-3, 3e-3);
    Vec3 n{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    n *= 1.0 / norm(n);
    const Vec3 d = n * ((b.ri[c] + b.rj[c]) * rng.uniform(0.995, 0.99999));
    b.dx[c] = d.x, b.dy[c] = d.y, b.dz[c] = d.z, b.d2[c] = norm2(d);
    b.dvx[c] = rng.uniform(-0.1, 0.1), b.dvy[c] = rng.uniform(-0.1, 0.1), b.dvz[c] = rng.uniform(-0.1, 0.1);
    b.wix[c] = rng.uniform(-50, 50), b.wiy[c] = rng.uniform(-50, 50), b.wiz[c] = rng.uniform(-50, 50);
    b.wjx[c] = rng.uniform(-50, 50), b.wjy[c] = rng.uniform(-50, 50), b.wjz[c] = rng.uniform(-50, 50);
    b.sqrt_m_eff[c] = std::sqrt(rng.uniform(1e-5, 1e-4));
    Vec3 s = Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * rng.uniform(0.0, 1e-5);
    s -= n * dot(s, n);
    spring_in.push_back(s);
    b.sx[c] = s.x, b.sy[c] = s.y, b.sz[c] = s.z;
  }
  const ContactBatch in = b;
  law.evaluate(b, 1e-6, 0.25);
  int sliding = 0;
  for (int c = 0; c < b.size; ++c) {
    const ContactGeometry g = sphere_sphere({in.dx[c], in.dy[c], in.dz[c]}, in.d2[c], in.ri[c], in.rj[c]);
    const Vec3 v_rel =
        contact_relative_velocity(g, {in.dvx[c], in.dvy[c], in.dvz[c]}, {in.wix[c], in.wiy[c], in.wiz[c]}, {},
                                  {in.wjx[c], in.wjy[c], in.wjz[c]});
    Vec3 spring = spring_in[c];
    const double r_eff = in.ri[c] * in.rj[c] / (in.ri[c] + in.rj[c]);
    const ContactResult r = law.evaluate(g, v_rel, in.sqrt_m_eff[c], r_eff, spring, 1e-6);
    ASSERT_EQ((Vec3{b.fx[c], b.fy[c], b.fz[c]}), r.force) << c;
    ASSERT_EQ((Vec3{b.sx[c], b.sy[c], b.sz[c]}), spring) << c;
    const Vec3 u = cross(g.normal, r.force);
    ASSERT_EQ((Vec3{b.tix[c], b.tiy[c], b.tiz[c]}), u * g.arm_i) << c;
    const double fn = -dot(r.force, g.normal);
    const double ft = norm(r.force + g.normal * fn);
    EXPECT_LE(ft, p.friction * std::abs(fn) * (1 + 1e-12) + 1e-15) << c;
    sliding += ft > 0.999 * p.friction * std::abs(fn);
  }
  EXPECT_GT(sliding, 0);  // the cap was reached, not only approached
}

// Two touching spheres of the law: the automatic step lies below its stability limit, and a step
// beyond the limit is refused by name.
TEST_P(LawContract, TheTimeStepRespectsItsStabilityLimit) {
  SpecimenState s;
  s.particle_law = ContactLaw(params());
  s.particles.add({0, 0, 0}, 1.5e-3, test::density);
  s.particles.add({0, 0, 2.99e-3}, 1.5e-3, test::density);
  const double limit = critical_time_step(s);
  ASSERT_TRUE(std::isfinite(limit) && limit > 0.0);
  set_time_step_from_safety(s, 0.8, DashpotTiming::centred);
  EXPECT_NEAR(s.time_step, 0.8 * limit, 1e-12 * limit);
  try {
    set_time_step(s, 2.0 * limit, DashpotTiming::centred);
    ADD_FAILURE() << "a step of twice the limit was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "time_step");
  }
}

// The state file keeps the law's every parameter: a resumed run goes on with the same law.
TEST_P(LawContract, TheStateFileKeepsEveryParameter) {
  Checkpoint c;
  ContactParams p = params();
  p.rolling_friction = 0.05;
  p.rolling_damping = 0.3;
  c.specimen.particle_law = ContactLaw(p);
  c.specimen.particles.add({0, 0, 0}, 1.5e-3, test::density);
  const auto path = std::filesystem::temp_directory_path() /
                    ("drpack_law_" + std::string(GetParam().name) + std::to_string(::getpid()) + ".drpk");
  write_checkpoint(path.string(), c);
  const ContactParams q = read_checkpoint(path.string()).specimen.particle_law.params();
  std::filesystem::remove(path);
  EXPECT_TRUE(q == p) << "a parameter of " << GetParam().name << " was lost on the way";
  EXPECT_EQ(q.rolling_damping, 0.3);  // a field beyond the linear law's own
}

INSTANTIATE_TEST_SUITE_P(Models, LawContract, ::testing::ValuesIn(models),
                         [](const ::testing::TestParamInfo<Model>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace drpack::law_contract
