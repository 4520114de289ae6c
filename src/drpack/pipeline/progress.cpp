#include "drpack/pipeline/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace drpack {

namespace {
bool interactive() { return ::isatty(STDERR_FILENO) == 1; }
}  // namespace

double progress_interval_seconds() { return interactive() ? 0.5 : 30.0; }

std::function<void(const StageProgress&)> progress_printer(const std::string& label) {
  return [label](const StageProgress& p) {
    const double frac = p.max_time > 0 ? std::min(1.0, p.time / p.max_time) : 0.0;
    std::string text = fmt::format("{:<22} t {:7.4f}/{:.2f} s  n {:.4f}  KE {:9.3e} J  wall {:6.0f} s  ",
                                   label, p.time, p.max_time, p.porosity, p.kinetic_energy, p.wall_seconds);
    if (p.time < p.expected_high)
      text +=
          fmt::format("ETA {:.0f}-{:.0f} s (stop expected at {:.2f}-{:.2f} s), < {:.0f} s", p.eta_low_seconds,
                      p.eta_high_seconds, p.expected_low, p.expected_high, p.eta_seconds);
    else
      text += fmt::format("ETA < {:.0f} s", p.eta_seconds);
    if (interactive()) {
      const int filled = static_cast<int>(frac * 20);
      std::fprintf(stderr, "\r[%s%s] %s", std::string(filled, '#').c_str(),
                   std::string(20 - filled, '.').c_str(), text.c_str());
      std::fflush(stderr);
    } else {
      spdlog::info("{}", text);
    }
  };
}

}  // namespace drpack
