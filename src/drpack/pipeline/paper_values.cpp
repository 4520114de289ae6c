#include "drpack/pipeline/paper_values.hpp"

#include <array>
#include <cmath>

#include "drpack/core/units.hpp"

namespace drpack {

namespace {
struct Known {
  PaperCase values;
  double d_min, d_max, cu;  // of the reconstruction, m
};

std::array<Known, 4> known_cases() {
  PaperCase u153;
  u153.grading = "U153";
  u153.loose = PaperState{0.408, 5.35};
  u153.densest = PaperState{0.338, 6.86};
  u153.target = PaperState{0.357, 6.491};
  u153.target_porosity_asked = 0.353;
  u153.vibration = PaperState{0.340, 6.69};
  u153.porosity_fit = {0.4016, 0.0634, 6.008, 0.997};
  const auto fit_only = [](const char* name, PaperFit fit) {
    PaperCase c;
    c.grading = name;
    c.porosity_fit = fit;
    return c;
  };
  const double mm = units::mm;
  return {Known{u153, 3.0 * mm, 6.5 * mm, 1.52},
          Known{fit_only("A", {0.3763, 0.0619, 5.647, 0.996}), 2.0 * mm, 8.0 * mm, 2.14},
          Known{fit_only("B", {0.3658, 0.0620, 5.520, 0.996}), 2.0 * mm, 10.0 * mm, 2.42},
          Known{fit_only("C", {0.3439, 0.0602, 4.879, 0.988}), 1.5 * mm, 12.0 * mm, 3.14}};
}

bool near(double value, double reference, double relative) {
  return std::fabs(value - reference) <= relative * reference;
}
}  // namespace

std::optional<PaperCase> paper_case(const CaseConfig& config) {
  const Container& b = config.box;
  const bool papers_box =
      b.shape == &box_shape() && near(b.lx, 0.1, 1e-6) && near(b.ly, 0.1, 1e-6) && near(b.lz, 0.3, 1e-6);
  if (!papers_box) return std::nullopt;
  const Grading grading = config.grading();
  const double cu = grading.stats().cu;
  for (const Known& k : known_cases())
    if (near(grading.min_size(), k.d_min, 0.01) && near(grading.max_size(), k.d_max, 0.01) &&
        near(cu, k.cu, 0.02))
      return k.values;
  return std::nullopt;
}

}  // namespace drpack
