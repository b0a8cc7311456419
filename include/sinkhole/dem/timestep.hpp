#pragma once
// Time step from stiffness (DESIGN section 5): dt = safety * sqrt(m_min / k_max), safety 0.2.
// sqrt(m / k) is the stability limit of velocity Verlet for a chain of equal grains joined by
// springs k (its highest mode has omega = 2 sqrt(k/m), and Verlet needs omega dt < 2), so the
// guard refuses a step above it and warns above the safety factor (like LIGGGHTS's check).
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "../core/error.hpp"

namespace sinkhole::dem {

inline constexpr double default_time_step_safety = 0.2;

/// The stability limit sqrt(m_min / k_max) (s).
inline double stability_limit(double m_min, double k_max) {
  require(m_min > 0.0 && std::isfinite(m_min), "stability_limit: the smallest grain mass must be positive");
  require(k_max > 0.0 && std::isfinite(k_max),
          "stability_limit: the contact stiffness must be positive (for Hertz, set reference_stiffness)");
  return std::sqrt(m_min / k_max);
}

/// dt = safety * sqrt(m_min / k_max).
inline double critical_time_step(double m_min, double k_max, double safety = default_time_step_safety) {
  return safety * stability_limit(m_min, k_max);
}

enum class TimeStepCheck { ok, above_safety };

/// Refuses dt above the stability limit (sinkhole::Error giving the limit); returns
/// above_safety (and writes a warning to stderr when `warn`) above safety * limit.
inline TimeStepCheck check_time_step(double dt, double m_min, double k_max,
                                     double safety = default_time_step_safety, bool warn = true) {
  require(std::isfinite(dt) && dt > 0.0, "time step must be positive and finite, got " + std::to_string(dt));
  const double limit = stability_limit(m_min, k_max);
  if (dt > limit) {
    std::ostringstream os;
    os << "time step " << dt << " s exceeds the stability limit sqrt(m_min/k_max) = " << limit
       << " s (m_min = " << m_min << " kg, k_max = " << k_max << " N/m); use at most "
       << safety * limit << " s (safety " << safety << ")";
    throw Error(os.str());
  }
  if (dt > safety * limit) {
    if (warn)
      std::cerr << "sinkhole: warning: time step " << dt << " s is " << dt / limit
                << " of the stability limit " << limit << " s, above the safety factor " << safety << "\n";
    return TimeStepCheck::above_safety;
  }
  return TimeStepCheck::ok;
}

}  // namespace sinkhole::dem
