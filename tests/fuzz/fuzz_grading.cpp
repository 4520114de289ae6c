// The grading CSV (size_mm, percent passing) and the grading built from it.
#include "drpack/analysis/grading.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return drpack::fuzz::run_reader("grading.csv", data, size, [](const std::string& path) {
    drpack::Grading(drpack::read_grading_csv(path), drpack::GradingInterpolation::log_size, "grading");
  });
}
