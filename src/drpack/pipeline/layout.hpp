#pragma once
// Where each stage writes under the output folder: the pipeline writes there and the report
// reads from there, so the names are written once, here.
#include <string>

#include <fmt/format.h>

namespace drpack::layout {

inline constexpr const char* loose = "loose";
inline std::string compaction(double mu) { return fmt::format("compact/mu_{:.6f}", mu); }
inline std::string densest() { return compaction(0.0); }  // QVC at mu_c = 0
inline constexpr const char* compactions = "compact";
inline constexpr const char* target = "target";
inline constexpr const char* reequilibrated = "target/reequilibrated";
inline constexpr const char* vibration = "vibration";
inline constexpr const char* densest_smooth_walls =
    "densest/qvc_smooth_walls";                                              // QVC, walls frictionless too
inline constexpr const char* densest_shaken = "densest/qvc_then_vibration";  // QVC's state on the table

}  // namespace drpack::layout
