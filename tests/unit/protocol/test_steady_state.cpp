// The stop rule: a bed whose core porosity holds still is resolved once the window has passed; a
// trend that the elapsed time makes larger than a fraction of the core's error, or motion, is not.
#include <gtest/gtest.h>

#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/steady_state.hpp"
#include "support/builders.hpp"
#include "support/small_box.hpp"

namespace drpack {
namespace {

struct Bed {
  SpecimenState specimen = test::small_box_specimen();
  AnalysisSettings analysis = test::small_box_analysis();
  SteadyStateSettings settings;
  OwnEngine engine;
  Bed() { settings.window = 0.01; }
  SteadyStateCriterion criterion() const {
    return {settings, test::small_box, std::nullopt, specimen.particles, analysis};
  }
  // Checks every millisecond from t0 for `span`; `squeeze` shortens the bed by that fraction per
  // second (so its porosity falls at a steady rate). True if any check held.
  bool held(SteadyStateCriterion& c, double t0, double span, double squeeze = 0.0) {
    const std::vector<Vec3> start = specimen.particles.position;
    bool any = false;
    for (double t = t0; t <= t0 + span + 1e-12; t += 1e-3) {
      for (std::size_t i = 0; i < start.size(); ++i)
        specimen.particles.position[i].z = start[i].z * (1.0 - squeeze * (t - t0));
      specimen.time = t;
      specimen.steps = 0;
      c.on_step(specimen);
      any = c.check(specimen, engine) || any;
    }
    return any;
  }
};

TEST(SteadyState, AStillBedIsResolvedOnlyOnceTheWindowHasPassed) {
  Bed bed;
  SteadyStateCriterion c = bed.criterion();
  EXPECT_FALSE(bed.held(c, 0.1, 0.008));  // 9 checks, less than the 10 ms window
  EXPECT_TRUE(bed.held(c, 0.109, 0.003));
}

TEST(SteadyState, ATrendLargerThanTheErrorKeepsTheStageGoing) {
  Bed bed;
  SteadyStateCriterion fast = bed.criterion();
  // Squeezing the bed by s per second moves its porosity by about (1 - n) s = 0.25 s per second
  // (placed at n = 0.75), so trend x t is about 0.04 s by t = 0.15 s.
  const CoreMeasurement core =
      measure_core_porosity(bed.specimen.particles.position, bed.specimen.particles.radius, bed.analysis,
                            {test::small_box, std::nullopt});
  ASSERT_GT(core.porosity.standard_error, 0.0);
  const double squeeze = 40.0 * core.porosity.standard_error;  // trend x t about 1.5 errors
  EXPECT_FALSE(bed.held(fast, 0.1, 0.05, squeeze));
  SteadyStateCriterion slow = bed.criterion();
  EXPECT_TRUE(bed.held(slow, 0.1, 0.05, squeeze * 1e-3));
}

TEST(SteadyState, MotionKeepsTheStageGoing) {
  Bed bed;
  for (auto& v : bed.specimen.particles.velocity) v = {0.0, 0.0, 0.01};  // 5e-5 J/kg, above 1e-5
  SteadyStateCriterion c = bed.criterion();
  EXPECT_FALSE(bed.held(c, 0.1, 0.05));
}

// Under a platen the rule also asks the platen's mean stress over the window to be within
// stress_tolerance of the target: 1.5 % off is refused at 1 % and accepted at 2 %, 0.5 % off
// accepted at 1 %.
TEST(SteadyState, TheMeanPlatenStressMustBeWithinTheTolerance) {
  const auto stops = [](double off, double tolerance) -> bool {
    Bed bed;
    bed.settings.stress_tolerance = tolerance;
    Wall platen =
        test::plane(platen_wall, {0, 0, -1}, -test::small_box.lz, test::contact(1e7, 4e6, 0.5, 0.5));
    platen.area = test::small_box.cross_section();
    platen.force = {0.0, 0.0, 14e3 * (1.0 + off) * platen.area};
    EXPECT_NEAR(platen.normal_stress(), 14e3 * (1.0 + off), 1e-9);
    bed.specimen.walls.push_back(platen);
    SteadyStateCriterion c{bed.settings, test::small_box, 14e3, bed.specimen.particles, bed.analysis};
    return bed.held(c, 0.1, 0.02);
  };
  EXPECT_FALSE(stops(-0.015, 0.01));
  EXPECT_FALSE(stops(0.015, 0.01));
  EXPECT_TRUE(stops(-0.015, 0.02));
  EXPECT_TRUE(stops(0.005, 0.01));
}

TEST(SteadyState, ItsMemorySurvivesACheckpoint) {
  Bed bed;
  SteadyStateCriterion first = bed.criterion();
  EXPECT_FALSE(bed.held(first, 0.1, 0.006));
  SteadyStateCriterion resumed = bed.criterion();
  resumed.restore(first.state());
  EXPECT_TRUE(bed.held(resumed, 0.107, 0.005));  // the window is complete only with the memory
  SteadyStateCriterion fresh = bed.criterion();
  EXPECT_FALSE(bed.held(fresh, 0.107, 0.005));
}

}  // namespace
}  // namespace drpack
