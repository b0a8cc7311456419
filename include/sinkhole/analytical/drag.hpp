#pragma once
// Fluid drag on one grain: pure double-in/double-out closures for the coupling's hot loop
// (light header: no Boost, no allocation, no exceptions in the kernels).
//
// Every closure is written as a drag coefficient c (N s/m) with f = c * u_r, u_r the
// interstitial relative velocity u_f - u_p (Eq. 2.6, u_f = q / n from Darcy) and |u_r| the
// speed. C_d is never evaluated alone (ERRATA E13): the closures use C_d |u_r|, which tends to
// 24 mu / (rho_f d Re-factor) as u_r -> 0, so c is finite there and the force is exactly 0
// at u_r = 0 (no NaN). Arguments: d grain diameter (m), n porosity, speed |u_r| (m/s),
// rho fluid density (kg/m^3), mu dynamic viscosity (Pa s).
//
//  stokes        f = 3 pi mu d u_r                                                 Eq. 2.7
//  white         f = C_d pi rho d^2 |u_r| u_r / 8, C_d = 24/Re + 6/(1 + sqrt(Re)) + 0.4,
//                Re = rho |u_r| d / mu (relative velocity, E10); single grain (no n);
//                valid for Re < 2e5 (Eqs. 2.8, 2.9)
//  ergun_wen_yu  f = n/(1-n) beta V_p u_r (Eq. 5.3) with, for n < 0.8, Ergun
//                beta = 150 mu (1-n)^2/(n^2 d^2) + 1.75 (1-n) rho |u_r| / (n d) (E11: the
//                Eq. 5.4 inertial term has n, not n^2) and, for n >= 0.8, Wen–Yu
//                beta = 3/4 C_d |u_r| rho (1-n) / d n^-2.7 (Eq. 5.5), C_d from Eq. 5.6:
//                24 (1 + 0.15 Re^0.687)/Re for Re < 1000, 0.43 above, Re = n rho |u_r| d / mu
//  gidaspow      Gidaspow (1994): K = 150 (1-n)^2 mu/(n d^2) + 1.75 rho (1-n) |u_r| / d for
//                n < 0.8, K = 3/4 C_d rho n (1-n) |u_r| / d n^-2.65 for n >= 0.8 with
//                C_d = 24 (1 + 0.15 Re^0.687)/Re (Re < 1000), 0.44 above; f = K V_p u_r/(1-n)
//                (E11: Ergun's K/n equals the Eq. 5.4 beta, so the dense branches coincide)
//  di_felice     f = C_d n^2 n^-xi pi rho d^2 |u_r| u_r / 8 (Eqs. 2.14–2.16, E12: the n^2 of
//                Di Felice 1994 is included, i.e. the drag law uses the superficial velocity
//                n u_r), C_d = (0.63 + 4.8/sqrt(Re))^2 (Dallavalle), Re = n rho |u_r| d / mu,
//                xi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)
//
// Switches (documented, tested):
//  - n = 0.8 (Ergun / Wen–Yu, ergun_wen_yu and gidaspow): blended with a C1 smoothstep over
//    [0.8 - w, 0.8 + w], w = blend_half_width (default 0.02): exactly Ergun below, exactly
//    Wen–Yu above, continuous in between. w = 0 gives the sharp switch as printed; its jump is
//    bounded (Wen–Yu/Ergun at n = 0.8: 0.88 in the viscous limit, 0.27 in the inertial limit
//    for Eq. 5.5; see tests).
//  - Re = 1000 (C_d of Eqs. 5.6 and Gidaspow): kept as printed; a bounded jump of
//    |0.4384 - 0.43| / 0.4384 = 1.9% (Eq. 5.6) and 0.4% (Gidaspow, 0.44) in C_d at Re = 1000.
#include <cmath>
#include <string>

#include "../core/error.hpp"

namespace sinkhole::analytical::drag {

enum class Closure { stokes, white, ergun_wen_yu, gidaspow, di_felice };

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double default_blend_half_width = 0.02;
inline constexpr double switch_porosity = 0.8;

/// Sphere volume pi d^3 / 6.
inline double grain_volume(double d) noexcept { return pi * d * d * d / 6.0; }

/// Stokes (Eq. 2.7): c = 3 pi mu d.
inline double stokes_coefficient(double d, double mu) noexcept { return 3.0 * pi * mu * d; }

/// White (Eqs. 2.8, 2.9): c = (pi/8) rho d^2 C_d |u_r| with C_d |u_r| = 24 mu/(rho d)
/// + (6/(1 + sqrt(Re)) + 0.4) |u_r|. Tends to Stokes as Re -> 0.
inline double white_coefficient(double d, double speed, double rho, double mu) noexcept {
  const double re = rho * speed * d / mu;
  const double cd_speed = 24.0 * mu / (rho * d) + (6.0 / (1.0 + std::sqrt(re)) + 0.4) * speed;
  return pi / 8.0 * rho * d * d * cd_speed;
}

/// C_d |u_r| of Eq. 5.6 (Tsuji, Wen–Yu) with Re = n rho |u_r| d / mu; `cd_high` the constant
/// above Re = 1000 (0.43 in Eq. 5.6, 0.44 in Gidaspow). Finite as |u_r| -> 0 (E13).
inline double wen_yu_cd_speed(double d, double n, double speed, double rho, double mu, double cd_high) noexcept {
  const double re = n * rho * speed * d / mu;
  if (re < 1000.0) return 24.0 * mu / (n * rho * d) * (1.0 + 0.15 * std::pow(re, 0.687));
  return cd_high * speed;
}

/// Blend weight of the dilute (Wen–Yu) branch: 0 below 0.8 - w, 1 above 0.8 + w, C1 smoothstep
/// between; w = 0 is the sharp switch (Wen–Yu for n >= 0.8).
inline double dilute_weight(double n, double w) noexcept {
  if (w <= 0.0) return n >= switch_porosity ? 1.0 : 0.0;
  const double t = (n - (switch_porosity - w)) / (2.0 * w);
  if (t <= 0.0) return 0.0;
  if (t >= 1.0) return 1.0;
  return t * t * (3.0 - 2.0 * t);
}

/// Ergun beta of E11 (= Gidaspow K / n): 150 mu (1-n)^2/(n^2 d^2) + 1.75 (1-n) rho |u_r|/(n d).
inline double ergun_beta(double d, double n, double speed, double rho, double mu) noexcept {
  return 150.0 * mu * (1.0 - n) * (1.0 - n) / (n * n * d * d) + 1.75 * (1.0 - n) * rho * speed / (n * d);
}

/// Eqs. 5.3–5.6 with E11: c = n/(1-n) beta V_p.
inline double ergun_wen_yu_coefficient(double d, double n, double speed, double rho, double mu,
                                       double blend_half_width = default_blend_half_width) noexcept {
  const double w = dilute_weight(n, blend_half_width);
  double beta = 0.0;
  if (w < 1.0) beta += (1.0 - w) * ergun_beta(d, n, speed, rho, mu);
  if (w > 0.0)
    beta += w * 0.75 * wen_yu_cd_speed(d, n, speed, rho, mu, 0.43) * rho * (1.0 - n) / d * std::pow(n, -2.7);
  return n / (1.0 - n) * beta * grain_volume(d);
}

/// Gidaspow (1994): c = K V_p / (1 - n).
inline double gidaspow_coefficient(double d, double n, double speed, double rho, double mu,
                                   double blend_half_width = default_blend_half_width) noexcept {
  const double w = dilute_weight(n, blend_half_width);
  double K = 0.0;
  if (w < 1.0)
    K += (1.0 - w) * (150.0 * (1.0 - n) * (1.0 - n) * mu / (n * d * d) + 1.75 * rho * (1.0 - n) * speed / d);
  if (w > 0.0)
    K += w * 0.75 * wen_yu_cd_speed(d, n, speed, rho, mu, 0.44) * rho * n * (1.0 - n) / d * std::pow(n, -2.65);
  return K * grain_volume(d) / (1.0 - n);
}

/// Di Felice exponent xi (Eq. 2.16); 3.7 in the limit Re -> 0.
inline double di_felice_xi(double re) noexcept {
  if (!(re > 1e-300)) return 3.7;
  const double l = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * l * l);
}

/// Di Felice (Eqs. 2.14–2.16, E12): c = (pi/8) rho d^2 n^2 n^-xi C_d |u_r|, with
/// C_d |u_r| = (0.63 sqrt(|u_r|) + 4.8 sqrt(mu / (n rho d)))^2 (Dallavalle, Re = n rho |u_r| d / mu).
inline double di_felice_coefficient(double d, double n, double speed, double rho, double mu) noexcept {
  const double re = n * rho * speed * d / mu;
  const double root = 0.63 * std::sqrt(speed) + 4.8 * std::sqrt(mu / (n * rho * d));
  return pi / 8.0 * rho * d * d * n * n * std::pow(n, -di_felice_xi(re)) * root * root;
}

/// Compile-time choice (inlined in the hot loop): c such that f = c * u_r.
template <Closure C>
inline double coefficient(double d, double n, double speed, double rho, double mu) noexcept {
  if constexpr (C == Closure::stokes) return stokes_coefficient(d, mu);
  else if constexpr (C == Closure::white) return white_coefficient(d, speed, rho, mu);
  else if constexpr (C == Closure::ergun_wen_yu) return ergun_wen_yu_coefficient(d, n, speed, rho, mu);
  else if constexpr (C == Closure::gidaspow) return gidaspow_coefficient(d, n, speed, rho, mu);
  else return di_felice_coefficient(d, n, speed, rho, mu);
}

/// Run-time choice (one switch per call).
inline double coefficient(Closure c, double d, double n, double speed, double rho, double mu) noexcept {
  switch (c) {
    case Closure::stokes: return coefficient<Closure::stokes>(d, n, speed, rho, mu);
    case Closure::white: return coefficient<Closure::white>(d, n, speed, rho, mu);
    case Closure::ergun_wen_yu: return coefficient<Closure::ergun_wen_yu>(d, n, speed, rho, mu);
    case Closure::gidaspow: return coefficient<Closure::gidaspow>(d, n, speed, rho, mu);
    case Closure::di_felice: return coefficient<Closure::di_felice>(d, n, speed, rho, mu);
  }
  return 0.0;
}

/// Signed force (N) along one axis for a signed relative velocity component u_r (1D use).
inline double force(Closure c, double d, double n, double u_r, double rho, double mu) noexcept {
  return coefficient(c, d, n, std::abs(u_r), rho, mu) * u_r;
}

/// Name of a closure as the CLI spells it.
inline const char* name(Closure c) noexcept {
  switch (c) {
    case Closure::stokes: return "stokes";
    case Closure::white: return "white";
    case Closure::ergun_wen_yu: return "ergun-wenyu";
    case Closure::gidaspow: return "gidaspow";
    case Closure::di_felice: return "difelice";
  }
  return "";
}

/// Checked entry point (not for the hot loop): validates the domain and throws sinkhole::Error
/// naming the violated condition. Returns the force (N) on one grain.
inline double checked_force(Closure c, double d, double n, double u_r, double rho = 1000.0, double mu = 1e-3) {
  require(d > 0.0 && std::isfinite(d), "drag: grain diameter d_p must be > 0");
  require(n > 0.0 && n < 1.0, "drag: porosity must be in (0, 1)");
  require(std::isfinite(u_r), "drag: relative velocity must be finite");
  require(rho > 0.0, "drag: fluid density must be > 0");
  require(mu > 0.0, "drag: viscosity mu must be > 0");
  if (c == Closure::white)
    require(rho * std::abs(u_r) * d / mu < 2e5, "drag: White's C_d (Eq. 2.9) needs Re = rho |u_r| d / mu < 2e5");
  return force(c, d, n, u_r, rho, mu);
}

}  // namespace sinkhole::analytical::drag
