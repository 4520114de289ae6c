#pragma once
// SI inside drpack; these are the only conversions, used at the edge (config, reports).
namespace drpack::units {

inline constexpr double mm = 1.0e-3;        // metre per millimetre
inline constexpr double cm = 1.0e-2;        // metre per centimetre
inline constexpr double kPa = 1.0e3;        // pascal per kilopascal
inline constexpr double g_per_cm3 = 1.0e3;  // kg/m3 per g/cm3
inline constexpr double pi = 3.14159265358979323846;

}  // namespace drpack::units
