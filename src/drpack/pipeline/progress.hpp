#pragma once
// Progress of long stages: a one-line bar on a terminal, a periodic log line otherwise.
#include <functional>

#include "drpack/protocol/stage.hpp"

namespace drpack {

std::function<void(const StageProgress&)> progress_printer(const std::string& label);
double progress_interval_seconds();  // 0.5 s on a terminal, 30 s otherwise

}  // namespace drpack
