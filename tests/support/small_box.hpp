#pragma once
// A small U153 specimen in a 25 x 25 x 60 mm box (about 160 spheres placed at porosity 0.75),
// run at one thread: on so few spheres another order of sums is another specimen, so the
// trajectory is only the same on every machine at one thread.
#include <omp.h>

#include "drpack/analysis/grading.hpp"
#include "drpack/analysis/packing.hpp"
#include "drpack/protocol/generate.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack::test {

struct OneThread {
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;
};

inline const Container small_box{0.025, 0.025, 0.06};

// A measurement that fits the small box: a 2 d_max sphere, and a core of several sub-blocks.
inline AnalysisSettings small_box_analysis() {
  AnalysisSettings a;
  a.sphere_centre = {0.0125, 0.0125, 0.01};
  a.sphere_diameter_dmax = 2.0;
  a.core_margin_dmax = 0.5;
  a.block_dmax = 1.0;
  return a;
}

inline SpecimenState small_box_specimen() {
  const Grading g(read_grading_csv(DRPACK_SOURCE_DIR "/data/grading-U153.csv"),
                  GradingInterpolation::log_size);
  PlacementSettings ps;
  ps.initial_porosity = 0.75;
  return make_container_specimen(place_spheres(g, small_box, 2650.0, ps), small_box, Material{},
                                 EngineSettings{});
}

}  // namespace drpack::test
