// Constants and settings the DEM tests share (one definition, so the unity build can merge files).
#pragma once

#include "sinkhole/dem.hpp"

namespace dem_test {
inline constexpr double r = 0.75e-3;  // grain radius: the thesis's 1.5 mm grains (Table 5.1)
inline constexpr double deg = sinkhole::constants::pi / 180.0;

/// One thread, no local damping: contacts alone decide the energy.
inline sinkhole::dem::SystemSettings undamped() {
  sinkhole::dem::SystemSettings s;
  s.threads = 1;
  s.local_damping = 0.0;
  return s;
}
}  // namespace dem_test
