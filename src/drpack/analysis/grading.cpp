#include "drpack/analysis/grading.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"

namespace drpack {

Grading::Grading(std::vector<GradingPoint> points, GradingInterpolation interpolation,
                 const std::string& field)
    : points_(std::move(points)), interpolation_(interpolation) {
  if (points_.size() < 2)
    throw InputError(field, fmt::format("needs at least two (size, passing) points, got {}", points_.size()));
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const auto& p = points_[k];
    const std::string at = fmt::format("{}[{}]", field, k);
    if (!(p.size > 0.0) || !std::isfinite(p.size))
      throw InputError(at, fmt::format("size must be positive, got {} m", p.size));
    if (!(p.percent_passing >= 0.0 && p.percent_passing <= 100.0))
      throw InputError(at, fmt::format("percent passing must be in [0, 100], got {}", p.percent_passing));
    if (k > 0 && !(p.size > points_[k - 1].size))
      throw InputError(at, fmt::format("sizes must increase: {} mm after {} mm", p.size / units::mm,
                                       points_[k - 1].size / units::mm));
    if (k > 0 && p.percent_passing < points_[k - 1].percent_passing)
      throw InputError(at, fmt::format("percent passing must not decrease: {} after {}", p.percent_passing,
                                       points_[k - 1].percent_passing));
  }
  if (points_.front().percent_passing != 0.0)
    throw InputError(field + "[0]", fmt::format("the smallest size must have 0 % passing, got {}",
                                                points_.front().percent_passing));
  if (points_.back().percent_passing != 100.0)
    throw InputError(
        fmt::format("{}[{}]", field, points_.size() - 1),
        fmt::format("the largest size must have 100 % passing, got {}", points_.back().percent_passing));
  cumulative_number_.assign(points_.size() - 1, 0.0);
  double total = 0.0;
  for (std::size_t s = 0; s + 1 < points_.size(); ++s) cumulative_number_[s] = total += number_weight(s);
  for (double& c : cumulative_number_) c /= total;
}

double Grading::percent_passing(double size) const {
  if (size <= min_size()) return 0.0;
  if (size >= max_size()) return 100.0;
  const auto it = std::upper_bound(points_.begin(), points_.end(), size,
                                   [](double s, const GradingPoint& p) { return s < p.size; });
  const GradingPoint& a = *(it - 1);
  const GradingPoint& b = *it;
  const double t = interpolation_ == GradingInterpolation::log_size
                       ? std::log(size / a.size) / std::log(b.size / a.size)
                       : (size - a.size) / (b.size - a.size);
  return a.percent_passing + t * (b.percent_passing - a.percent_passing);
}

double Grading::size_at_percent(double percent) const {
  const auto it = std::lower_bound(points_.begin(), points_.end(), percent,
                                   [](const GradingPoint& p, double q) { return p.percent_passing < q; });
  if (it == points_.begin()) return points_.front().size;
  if (it == points_.end()) return points_.back().size;
  const GradingPoint& a = *(it - 1);
  const GradingPoint& b = *it;
  const double t = (percent - a.percent_passing) / (b.percent_passing - a.percent_passing);
  return interpolation_ == GradingInterpolation::log_size ? a.size * std::pow(b.size / a.size, t)
                                                          : a.size + t * (b.size - a.size);
}

namespace {
GradingStats stats_from(auto&& d_at) {
  GradingStats s;
  s.d10 = d_at(10.0);
  s.d30 = d_at(30.0);
  s.d50 = d_at(50.0);
  s.d60 = d_at(60.0);
  s.cu = s.d60 / s.d10;
  s.cc = s.d30 * s.d30 / (s.d10 * s.d60);
  return s;
}

// Within a segment the mass density is m(d) ~ d^-(q-3), so the number density is ~ d^-q:
// q = 3 for a curve linear in size, q = 4 for one linear in log(size).
double exponent(GradingInterpolation i) { return i == GradingInterpolation::log_size ? 4.0 : 3.0; }
}  // namespace

GradingStats Grading::stats() const {
  return stats_from([this](double p) { return size_at_percent(p); });
}

double Grading::number_weight(std::size_t s) const {
  const GradingPoint& a = points_[s];
  const GradingPoint& b = points_[s + 1];
  const double mass_fraction = (b.percent_passing - a.percent_passing) / 100.0;
  if (mass_fraction == 0.0) return 0.0;
  // number = integral of mass density / d^3; mass density = mass_fraction / span.
  if (interpolation_ == GradingInterpolation::linear)
    return mass_fraction / (b.size - a.size) * 0.5 * (std::pow(a.size, -2) - std::pow(b.size, -2));
  return mass_fraction / std::log(b.size / a.size) / 3.0 * (std::pow(a.size, -3) - std::pow(b.size, -3));
}

double Grading::sample_diameter(Rng& rng) const {
  const double u = rng.uniform();
  std::size_t s =
      std::upper_bound(cumulative_number_.begin(), cumulative_number_.end(), u) - cumulative_number_.begin();
  s = std::min(s, cumulative_number_.size() - 1);
  const double a = points_[s].size, b = points_[s + 1].size;
  // Inverse CDF of d^-q on [a, b].
  const double p = 1.0 - exponent(interpolation_);
  const double v = rng.uniform();
  return std::pow(std::pow(a, p) - v * (std::pow(a, p) - std::pow(b, p)), 1.0 / p);
}

SampleGrading compare_sample(const Grading& curve, std::vector<double> d) {
  std::sort(d.begin(), d.end());
  std::vector<double> cumulative(d.size());
  double total = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) cumulative[i] = total += d[i] * d[i] * d[i];
  SampleGrading out;
  if (d.empty()) return out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double before = (i == 0 ? 0.0 : cumulative[i - 1]) / total * 100.0;
    const double after = cumulative[i] / total * 100.0;
    const double expected = curve.percent_passing(d[i]);
    out.max_gap_percent =
        std::max({out.max_gap_percent, std::fabs(before - expected), std::fabs(after - expected)});
  }
  out.stats = stats_from([&](double p) {
    const double target = p / 100.0 * total;
    const std::size_t i = std::lower_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin();
    return d[std::min(i, d.size() - 1)];
  });
  return out;
}

std::vector<GradingPoint> read_grading_csv(const std::string& path) {
  // A grading has tens of sieves: a folder, a device or an endless stream is refused before reading.
  constexpr std::uintmax_t max_bytes = 1 << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a folder, not a grading CSV file");
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "is not a regular file (a device or a pipe?), not a grading CSV file");
  if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > max_bytes)
    throw InputError(path, "is larger than 1 MiB: a grading curve has tens of sieves, not millions");
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the grading CSV file");
  std::vector<GradingPoint> points;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double size_mm = 0, passing = 0;
    if (!(row >> size_mm >> passing)) {
      if (line_no == 1) continue;  // header
      throw InputError(fmt::format("{}:{}", path, line_no),
                       "expected two numbers: size in mm, percent passing");
    }
    points.push_back({size_mm * units::mm, passing});
  }
  return points;
}

}  // namespace drpack
