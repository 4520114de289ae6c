// The vibration table's surcharge at the paper's 14 kPa (issue #30), on the small deposited box
// (about 160 spheres, a bed of 3 to 4 layers), the floor shaken at 0.64 mm and 60 Hz (9.3 g).
// The default surcharge, the dead weight riding with the table, holds the mean platen stress
// within 5 % of 14 kPa over every half second (30 cycles) from 0.5 s on. Single cycles scatter
// far more on a bed this thin (a standard deviation of about 47 % of the mean, from the bed's
// impacts on the platen), so a 5 % band on one cycle would be tighter than the bed resolves; on
// 30 cycles the momentum balance of the surcharge, not averaging alone, keeps the mean (the
// naive error of a 30-cycle mean would be 9 %). The test prints both means and the cycles'
// standard deviation. The riding servo, the default before, averaged about 27 kPa here (a one-off
// run of this test with it, not kept): its gain falls as contacts are made.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <vector>

#include "drpack/protocol/deposit.hpp"
#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/vibrate.hpp"
#include "support/small_box.hpp"

namespace drpack {
namespace {

// The platen stress averaged over each period, for `seconds` of vibration.
std::vector<double> cycle_mean_stresses(SpecimenState& s, const Container& box, const VibrationSettings& v,
                                        double seconds) {
  OwnEngine engine;
  Wall* floor = find_wall(s, floor_wall);
  Wall* platen = find_wall(s, platen_wall);
  floor->motion = std::make_shared<SinusoidalMotion>(0.0, v.amplitude, v.frequency, s.time);
  platen->motion = platen_motion(s, box, *floor, v);
  const long per_cycle = std::lround(1.0 / (v.frequency * s.time_step));
  std::vector<double> means;
  for (long cycle = 0; cycle < std::lround(seconds * v.frequency); ++cycle) {
    double sum = 0.0;
    for (long k = 0; k < per_cycle; ++k) {
      engine.advance(s, 1);
      sum += platen->normal_stress();
    }
    means.push_back(sum / static_cast<double>(per_cycle));
  }
  return means;
}

double mean_of(const std::vector<double>& x, std::size_t from, std::size_t to) {
  return std::accumulate(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to), 0.0) /
         static_cast<double>(to - from);
}

TEST(VibrationSurcharge, TheMeanPlatenStressHolds14kPaOverEveryHalfSecond) {
  const test::OneThread one_thread;
  const Container& box = test::small_box;
  SpecimenState s = test::small_box_specimen();
  DepositionSettings ds;
  ds.settled.max_specific_kinetic_energy = 1e-4;
  ds.limits.max_time = 0.6;
  StageState st;
  prepare_deposition(s, ds);
  run_deposition(s, box, ds, test::small_box_analysis(), {}, st);
  place_platen(s, box);
  s.time = 0.0;  // the table starts at its rest position
  s.steps = 0;

  const VibrationSettings v;  // 0.64 mm, 60 Hz, 14 kPa, the riding dead weight
  ASSERT_EQ(v.platen, PlatenKind::riding_dead_load);
  const std::vector<double> means = cycle_mean_stresses(s, box, v, 1.5);
  double var = 0.0;  // the single cycles' scatter from 1 s on, for the record
  for (std::size_t c = 60; c < 90; ++c) var += std::pow(means[c] - mean_of(means, 60, 90), 2) / 29.0;
  std::printf("half-second means %.0f and %.0f Pa; single cycles from 1 s: standard deviation %.0f Pa\n",
              mean_of(means, 30, 60), mean_of(means, 60, 90), std::sqrt(var));
  EXPECT_NEAR(mean_of(means, 30, 60), 14e3, 0.05 * 14e3) << "0.5 to 1 s";
  EXPECT_NEAR(mean_of(means, 60, 90), 14e3, 0.05 * 14e3) << "1 to 1.5 s";
}

}  // namespace
}  // namespace drpack
