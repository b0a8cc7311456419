#pragma once
// Ratio of sand to water flow through a defect, q_s/q_w = 0.18 ln(D/d_p) (Eq. 3.1 = 4.1), fitted
// for 3.1 <= D/d_p <= 53.6, and the jamming criterion D/d_p < 3.1 (Sec. 3.3.3: no sustained
// sand flow under water below it, for every slot position).
#include <cmath>

#include "../core/error.hpp"
#include "../core/units.hpp"
#include "detail/check.hpp"

namespace sinkhole::analytical {

inline constexpr double erosion_ratio_coefficient = 0.18;  // Eq. 3.1
inline constexpr double jamming_ratio = 3.1;               // D/d_p below which the defect jams
inline constexpr double erosion_ratio_fit_max = 53.6;      // largest D/d_p of the fit

enum class Extrapolation { forbid, allow };

struct ErosionRatio {
  double defect_to_grain;  // D/d_p
  double ratio;            // q_s/q_w (0 when jammed)
  bool jammed;             // D/d_p < 3.1
  bool extrapolated;       // D/d_p > 53.6 and Extrapolation::allow
};

/// True when D/d_p < 3.1: an arch forms and no sand flows (Sec. 3.3.3).
inline bool is_jammed(units::length defect_size, units::length grain_diameter) {
  detail::check(defect_size.value() > 0.0, "defect size D must be > 0");
  detail::check(grain_diameter.value() > 0.0, "grain diameter d_p must be > 0");
  return defect_size.value() / grain_diameter.value() < jamming_ratio;
}

/// Eq. 3.1/4.1 with its fit range: below D/d_p = 3.1 the defect is jammed (ratio 0, not an
/// error); above 53.6 it is an error unless extrapolation is allowed.
inline ErosionRatio erosion_ratio(units::length defect_size, units::length grain_diameter,
                                  Extrapolation extrapolation = Extrapolation::forbid) {
  const bool jammed = is_jammed(defect_size, grain_diameter);
  const double x = defect_size.value() / grain_diameter.value();
  if (jammed) return {x, 0.0, true, false};
  const bool beyond = x > erosion_ratio_fit_max;
  detail::check(!beyond || extrapolation == Extrapolation::allow,
                [&] { return "D/d_p = " + detail::number_text(x) + " must be <= 53.6, the fit range of Eq. 3.1"; });
  return {x, erosion_ratio_coefficient * std::log(x), false, beyond};
}

}  // namespace sinkhole::analytical
