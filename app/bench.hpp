#pragma once
#include <string>

namespace drpack::cli {

struct BenchOptions {
  std::string packing;
  int threads = 1;
  int steps = 20000;
  bool json = false;
};

// Times the engine on a settled packing in its box with the paper's Table 1 contacts, dt 1e-6 s.
void run_bench(const BenchOptions& o);

}  // namespace drpack::cli
