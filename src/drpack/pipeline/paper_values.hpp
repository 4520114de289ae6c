#pragma once
// The paper's numbers for its own cases (Huang et al. 2015), for the report to set beside a run's:
// grading U153 in its 10 x 10 x 30 cm box (the deposition, QVC, the target and the vibration
// table: ../shared/reference/README.md), and gradings A, B and C in the same box (section 3.5,
// whose only numbers are the fits of Fig. 15).
#include <optional>
#include <string>

#include "drpack/io/case_config.hpp"
#include "drpack/protocol/calibrate.hpp"

namespace drpack {

// A porosity and a CN of one state, as the paper reports them (its measurement sphere).
struct PaperState {
  double porosity = 0.0;
  double cn = 0.0;
};

struct PaperCase {
  const char* grading = "";  // "U153", "A", "B" or "C"
  std::optional<PaperState> loose, densest, target, vibration;
  std::optional<double> target_porosity_asked;  // eq. (9) on the paper's limits
  PaperFit porosity_fit;                        // n = a - b exp(-c mu_c), and its R2
};

// The paper's case this one is: the paper's box and one of its gradings (d_min and d_max within
// 1 %, Cu within 2 % of the reconstructions in data/grading-*.csv); nullopt for any other case,
// whose report says that no paper value applies.
std::optional<PaperCase> paper_case(const CaseConfig& config);

}  // namespace drpack
