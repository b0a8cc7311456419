#pragma once
// Physical constants and the thesis's default material values, as SI doubles (light header).
namespace sinkhole::constants {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double gravity = 9.81;                  // m/s^2
inline constexpr double water_density = 1000.0;          // kg/m^3
inline constexpr double water_viscosity = 1.0e-3;        // Pa s
inline constexpr double water_compressibility = 4.4e-10; // 1/Pa, beta_f (Appendix B)
inline constexpr double quartz_density = 2650.0;         // kg/m^3 (Table 5.1)

}  // namespace sinkhole::constants
