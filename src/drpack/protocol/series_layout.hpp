#pragma once
// A stage's time series as typed samples. Each column's name in series.csv, the sample's member
// that holds it, its unit and meaning are listed once: the sampler fills a struct by member, the
// row follows the list, a reader (the report's figures) finds a column by its member, and
// docs/results.md lists the columns from the same list.
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "drpack/protocol/stage.hpp"

namespace drpack {

template <class Sample>
struct SeriesColumn {
  const char* name;  // series.csv's header
  double Sample::*member;
  const char* meaning;  // with its unit
};

template <class Sample>
class SeriesLayout {
 public:
  SeriesLayout(const char* stage, std::initializer_list<SeriesColumn<Sample>> columns)
      : stage_(stage), columns_(columns) {}

  const char* stage() const { return stage_; }
  const std::vector<SeriesColumn<Sample>>& columns() const { return columns_; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& c : columns_) out.emplace_back(c.name);
    return out;
  }
  std::vector<double> row(const Sample& s) const {
    std::vector<double> out;
    out.reserve(columns_.size());
    for (const auto& c : columns_) out.push_back(s.*(c.member));
    return out;
  }
  // The column of `member`, counted from 1 (as gnuplot's `using` counts).
  int column(double Sample::*member) const {
    for (std::size_t k = 0; k < columns_.size(); ++k)
      if (columns_[k].member == member) return static_cast<int>(k) + 1;
    throw std::logic_error("a time-series member without a column");
  }
  // run_stage's sampler from a typed one.
  std::function<std::vector<double>(const SpecimenState&)> sampler(
      std::function<Sample(const SpecimenState&)> f) const {
    return [this, f = std::move(f)](const SpecimenState& s) { return row(f(s)); };
  }

 private:
  const char* stage_;
  std::vector<SeriesColumn<Sample>> columns_;
};

}  // namespace drpack
