#pragma once
// The principal branch W0 of the Lambert W function (w e^w = x, w >= -1) on doubles, written
// here (no library dependency): Halley iteration (Newton on w + ln w = ln x for large x) from
// initial guesses that are good everywhere: the branch-point series near x = -1/e, a Pade form
// near 0 and the asymptotic log series for large x. Used by the exact Stokes discharge time
// t0 (Eq. 7.8 corrected, ERRATA E20).
#include <cmath>
#include <limits>
#include <string>

#include "../core/error.hpp"

namespace sinkhole::analytical {

namespace lambert_detail {
inline constexpr double e = 2.71828182845904523536;
inline constexpr double inv_e = 0.36787944117144232160;  // 1/e, W0(-1/e) = -1
// Branch-point series W0 = sum_k mu_k p^k, p = sqrt(2 (1 + e x)) (Corless et al. 1996, Eq. 4.22;
// the coefficients follow their recurrence for mu_k, checked against it in the tests).
inline constexpr double mu[13] = {-1.0,
                                  1.0,
                                  -1.0 / 3.0,
                                  11.0 / 72.0,
                                  -43.0 / 540.0,
                                  769.0 / 17280.0,
                                  -221.0 / 8505.0,
                                  680863.0 / 43545600.0,
                                  -1963.0 / 204120.0,
                                  226287557.0 / 37623398400.0,
                                  -0.003811298034892,
                                  0.002440877991143983,
                                  -0.001576930344686784};
}  // namespace lambert_detail

/// Sum of the first `terms` terms (k = 1 .. terms) of the branch-point series of 1 + W0 in
/// p = sqrt(2 (1 + e x)). Converges for p < sqrt(2); terms <= 12.
inline double lambert_w0_branch_series_plus_one(double p, int terms = 12) {
  require(terms >= 1 && terms <= 12, "lambert_w0_branch_series: terms must be in [1, 12]");
  double sum = 0.0, pk = p;
  for (int k = 1; k <= terms; ++k, pk *= p) sum += lambert_detail::mu[k] * pk;
  return sum;
}

namespace lambert_detail {
/// Halley iteration for w e^w = x from the guess w (x <= e, where e^w stays small).
inline double halley(double x, double w) {
  for (int it = 0; it < 30; ++it) {
    const double ew = std::exp(w);
    const double f = w * ew - x;
    const double wp1 = w + 1.0;
    if (wp1 <= 0.0) return -1.0;  // at the branch point (f' = 0)
    const double denom = ew * wp1 - (w + 2.0) * f / (2.0 * wp1);
    const double dw = f / denom;
    w -= dw;
    if (std::abs(dw) <= 4.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(w))) break;
  }
  return w;
}
/// Newton on g(w) = w + ln w - ln x (x > e, w > 1): no overflow for any finite x.
inline double newton_log(double x, double w) {
  const double lx = std::log(x);
  for (int it = 0; it < 30; ++it) {
    const double dw = (w + std::log(w) - lx) / (1.0 + 1.0 / w);
    w -= dw;
    if (std::abs(dw) <= 4.0 * std::numeric_limits<double>::epsilon() * w) break;
  }
  return w;
}
}  // namespace lambert_detail

/// W0(x), the principal branch (W0 >= -1), for x >= -1/e. Values of x below -1/e by no more
/// than a few rounding units are taken as the branch point (W0 = -1). Throws sinkhole::Error
/// for x < -1/e or x not finite.
inline double lambert_w0(double x) {
  using namespace lambert_detail;
  require(std::isfinite(x), "lambert_w0: x must be finite");
  const double q = 1.0 + e * x;  // distance from the branch point, scaled
  require(q >= -8.0 * std::numeric_limits<double>::epsilon(),
          "lambert_w0: x = " + std::to_string(x) + " must be >= -1/e (principal branch domain)");
  if (q <= 0.0) return -1.0;
  if (x == 0.0) return 0.0;
  const double p = std::sqrt(2.0 * q);
  if (p < 1e-2) return -1.0 + lambert_w0_branch_series_plus_one(p, 12);  // truncation < 1e-27
  double w;
  if (p < 1.0) w = -1.0 + lambert_w0_branch_series_plus_one(p, 6);
  else if (x < 3.0) w = x * (1.0 + 4.0 / 3.0 * x) / (1.0 + x * (7.0 / 3.0 + 5.0 / 6.0 * x));  // Pade at 0
  else {
    const double l1 = std::log(x), l2 = std::log(l1);
    w = l1 - l2 + l2 / l1;  // asymptotic series
  }
  return x > e ? newton_log(x, w) : halley(x, w);
}

/// 1 + W0(x) for x = (q - 1)/e, taking q = 1 + e x >= 0 directly so that the result keeps full
/// relative precision near the branch point (where 1 + W0 ~ sqrt(2 q)). Throws for q < 0.
/// Method: the 12-term branch series for p = sqrt(2q) < 0.1 (truncation < 1e-15 relative);
/// for 0.1 <= p < 1, Halley iteration on u = 1 + W0 itself, F(u) = (1 - u) e^u - 1 + q
/// = expm1(u) - u - u expm1(u) + q (no cancellation of O(1) terms), from the series start;
/// for p >= 1, 1 + lambert_w0(x) (1 + W0 >= 0.6 there, no cancellation).
inline double lambert_w0_plus_one(double q) {
  require(std::isfinite(q) && q >= 0.0, "lambert_w0_plus_one: q = 1 + e x must be finite and >= 0");
  const double p = std::sqrt(2.0 * q);
  if (p < 0.1) return lambert_w0_branch_series_plus_one(p, 12);
  if (p < 1.0) {
    double u = lambert_w0_branch_series_plus_one(p, 6);
    for (int it = 0; it < 20; ++it) {
      const double em1 = std::expm1(u), eu = em1 + 1.0;
      const double F = em1 - u - u * em1 + q;
      const double dF = -u * eu, d2F = -(1.0 + u) * eu;
      const double step = (F / dF) / (1.0 - F * d2F / (2.0 * dF * dF));
      u -= step;
      if (std::abs(step) <= 2.0 * std::numeric_limits<double>::epsilon() * u) break;
    }
    return u;
  }
  return 1.0 + lambert_w0((q - 1.0) * lambert_detail::inv_e);
}

}  // namespace sinkhole::analytical
