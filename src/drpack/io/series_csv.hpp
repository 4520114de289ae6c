#pragma once
#include <string>

#include "drpack/protocol/stage.hpp"

namespace drpack {

// A stage's time series as CSV (header from the column names), written atomically.
void write_series_csv(const std::string& path, const TimeSeries& series);

}  // namespace drpack
