#include "drpack/io/series_csv.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "drpack/io/atomic_file.hpp"

namespace drpack {

void write_series_csv(const std::string& path, const TimeSeries& series) {
  write_atomically(path, [&](std::ostream& out) {
    fmt::print(out, "{}\n", fmt::join(series.columns, ","));
    for (const auto& row : series.rows) fmt::print(out, "{:.10g}\n", fmt::join(row, ","));
  });
}

}  // namespace drpack
